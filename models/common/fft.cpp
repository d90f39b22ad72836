#include "models/common/fft.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace floatdyn {
namespace {

using Complex = std::complex<double>;

bool power_of_two(std::size_t n) { return n > 0 && (n & (n - 1)) == 0; }

// exp(sign 2 pi i j / n), the angle reduced to [0, 2 pi) exactly through the integer j mod n.
Complex unit_root(std::uint64_t j, std::uint64_t n, double sign) {
  const double angle = 2.0 * std::numbers::pi * static_cast<double>(j % n) / static_cast<double>(n);
  return {std::cos(angle), sign * std::sin(angle)};
}

}  // namespace

void fft_radix2(std::vector<Complex>& x, bool inverse) {
  const std::size_t n = x.size();
  if (!power_of_two(n)) throw std::invalid_argument("fft_radix2: the length must be a power of two");
  // Bit-reversal permutation.
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<Complex> twiddle(n / 2);  // exp(sign 2 pi i j / n)
  for (std::size_t j = 0; j < n / 2; ++j) twiddle[j] = unit_root(j, n, sign);
  // Butterflies of length len combine two transforms of length len / 2.
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t stride = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        const Complex t = twiddle[k * stride] * x[start + k + len / 2];
        x[start + k + len / 2] = x[start + k] - t;
        x[start + k] += t;
      }
    }
  }
}

std::vector<Complex> dft(std::vector<Complex> x, bool inverse) {
  const std::size_t n = x.size();
  if (n <= 1) return x;
  if (power_of_two(n)) {
    fft_radix2(x, inverse);
    return x;
  }
  // Bluestein: X_k = c_k sum_n (x_n c_n) conj(c_{k-n}), c_n = exp(sign i pi n^2 / N).
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<Complex> chirp(n);
  for (std::uint64_t j = 0; j < n; ++j) chirp[j] = unit_root(j * j, 2 * n, sign);  // exp(sign i pi j^2 / n)
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  std::vector<Complex> a(m, Complex(0.0)), b(m, Complex(0.0));
  for (std::size_t j = 0; j < n; ++j) a[j] = x[j] * chirp[j];
  b[0] = std::conj(chirp[0]);
  for (std::size_t j = 1; j < n; ++j) b[j] = b[m - j] = std::conj(chirp[j]);
  fft_radix2(a);
  fft_radix2(b);
  for (std::size_t j = 0; j < m; ++j) a[j] *= b[j];
  fft_radix2(a, true);
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) x[k] = chirp[k] * a[k] * scale;
  return x;
}

std::vector<Complex> dft_direct(const std::vector<Complex>& x, bool inverse) {
  const std::size_t n = x.size();
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<Complex> out(n, Complex(0.0));
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j) out[k] += x[j] * unit_root(static_cast<std::uint64_t>(k) * j, n, sign);
  return out;
}

}  // namespace floatdyn
