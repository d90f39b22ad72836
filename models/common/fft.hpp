// Discrete Fourier transform of any length, O(N log N):
//     X_k = sum_{n=0}^{N-1} x_n exp(-2 pi i k n / N),   k = 0..N-1   (inverse: exp(+...), no 1/N factor).
// Powers of two: iterative radix-2 Cooley-Tukey with directly evaluated twiddle factors. Other lengths:
// Bluestein's chirp-z identity k n = (k^2 + n^2 - (k - n)^2) / 2, which turns the transform into a
// convolution computed by zero-padded radix-2 transforms of length M >= 2N - 1; the chirp
// exp(-i pi n^2 / N) is evaluated with n^2 reduced modulo 2N so that its phase stays exact for large n.
// Rounding: about eps log2(N) relative to sqrt(sum |x_n|^2) per coefficient.
#pragma once

#include <complex>
#include <vector>

namespace floatdyn {

std::vector<std::complex<double>> dft(std::vector<std::complex<double>> x, bool inverse = false);

// In place, x.size() a power of two (std::invalid_argument otherwise).
void fft_radix2(std::vector<std::complex<double>>& x, bool inverse = false);

// The defining O(N^2) sum, for small N and as a reference.
std::vector<std::complex<double>> dft_direct(const std::vector<std::complex<double>>& x, bool inverse = false);

}  // namespace floatdyn
