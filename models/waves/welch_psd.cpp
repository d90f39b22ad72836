#include "models/waves/welch_psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "models/common/fft.hpp"

namespace floatdyn {

PowerSpectrum welch_psd(const std::vector<double>& x, double dt, std::size_t segment_length) {
  const std::size_t l = segment_length;
  if (!(dt > 0.0)) throw std::invalid_argument("welch_psd: dt must be > 0");
  if (l < 2) throw std::invalid_argument("welch_psd: the segment length must be >= 2");
  if (x.size() < l) throw std::invalid_argument("welch_psd: the series is shorter than one segment");
  std::vector<double> window(l);
  double window_power = 0.0;  // sum w_n^2
  for (std::size_t n = 0; n < l; ++n) {
    const double s = std::sin(std::numbers::pi * static_cast<double>(n) / static_cast<double>(l));
    window[n] = s * s;
    window_power += window[n] * window[n];
  }
  const double fs = 1.0 / dt;
  const std::size_t step = l / 2;
  const std::size_t bins = l / 2 + 1;
  PowerSpectrum out;
  out.frequency.resize(bins);
  out.density.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) out.frequency[k] = static_cast<double>(k) * fs / static_cast<double>(l);
  std::vector<std::complex<double>> segment(l);
  for (std::size_t start = 0; start + l <= x.size(); start += step) {
    double mean = 0.0;
    for (std::size_t n = 0; n < l; ++n) mean += x[start + n];
    mean /= static_cast<double>(l);
    for (std::size_t n = 0; n < l; ++n) segment[n] = window[n] * (x[start + n] - mean);
    const std::vector<std::complex<double>> spectrum = dft(segment);
    for (std::size_t k = 0; k < bins; ++k) {
      const bool single = k == 0 || 2 * k == l;
      out.density[k] += (single ? 1.0 : 2.0) * std::norm(spectrum[k]) / (fs * window_power);
    }
    ++out.segments;
  }
  for (double& p : out.density) p /= static_cast<double>(out.segments);
  return out;
}

}  // namespace floatdyn
