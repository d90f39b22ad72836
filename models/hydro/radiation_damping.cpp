#include "models/hydro/radiation_damping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatdyn {

double band_average(const std::vector<double>& f, const std::vector<double>& B, double f1, double f2) {
  if (f.size() != B.size()) throw std::invalid_argument("band_average: f and B differ in length");
  if (f.size() < 2) throw std::invalid_argument("band_average: the table needs at least two points");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i]) || !std::isfinite(B[i]))
      throw std::invalid_argument("band_average: point " + std::to_string(i) + " is not finite");
    if (i > 0 && !(f[i] > f[i - 1]))
      throw std::invalid_argument("band_average: frequencies must be strictly ascending (point " + std::to_string(i) + ")");
  }
  if (!(f2 > f1)) throw std::invalid_argument("band_average: needs f1 < f2");
  if (!(f1 >= f.front()) || !(f2 <= f.back()))
    throw std::invalid_argument("band_average: the band [" + std::to_string(f1) + ", " + std::to_string(f2) +
                                "] Hz is not inside the table's [" + std::to_string(f.front()) + ", " +
                                std::to_string(f.back()) + "] Hz");
  const auto value = [&](std::size_t i, double x) {  // B interpolated on interval [f_i, f_{i+1}]
    return B[i] + (B[i + 1] - B[i]) * (x - f[i]) / (f[i + 1] - f[i]);
  };
  double integral = 0.0;  // integral_{f1}^{f2} B df, units of B times Hz
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    const double a = std::max(f1, f[i]), b = std::min(f2, f[i + 1]);
    if (b > a) integral += 0.5 * (b - a) * (value(i, a) + value(i, b));
  }
  return integral / (f2 - f1);
}

}  // namespace floatdyn
