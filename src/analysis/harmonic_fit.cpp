#include "src/analysis/harmonic_fit.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace floatdyn {

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& x, double omega, double t_start,
                          int harmonics) {
  if (t.size() != x.size()) throw std::invalid_argument("harmonic fit: t and x differ in length");
  if (harmonics < 1 || !(omega > 0.0)) throw std::invalid_argument("harmonic fit: expected omega > 0 and a harmonic");
  std::vector<size_t> rows;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_start) rows.push_back(i);
  const int columns = 1 + 2 * harmonics;
  if (static_cast<int>(rows.size()) < 2 * columns)
    throw std::invalid_argument("harmonic fit: too few samples after t_start");
  // Basis [1, cos(n w t), sin(n w t)]: x = c_0 + sum a_n cos + b_n sin, A_n cos(n w t + phi_n) with
  // a_n = A_n cos(phi_n), b_n = -A_n sin(phi_n).
  Eigen::MatrixXd B(rows.size(), columns);
  Eigen::VectorXd y(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const double tt = t[rows[r]];
    B(static_cast<Eigen::Index>(r), 0) = 1.0;
    for (int n = 1; n <= harmonics; ++n) {
      B(static_cast<Eigen::Index>(r), 2 * n - 1) = std::cos(n * omega * tt);
      B(static_cast<Eigen::Index>(r), 2 * n) = std::sin(n * omega * tt);
    }
    y[static_cast<Eigen::Index>(r)] = x[rows[r]];
  }
  const Eigen::VectorXd c = B.colPivHouseholderQr().solve(y);
  HarmonicFit fit;
  fit.mean = c[0];
  for (int n = 1; n <= harmonics; ++n) {
    const double a = c[2 * n - 1], b = c[2 * n];
    fit.amplitudes.push_back(std::hypot(a, b));
    fit.phases.push_back(std::atan2(-b, a));
  }
  fit.residual_rms = std::sqrt((B * c - y).squaredNorm() / static_cast<double>(rows.size()));
  fit.samples = static_cast<int>(rows.size());
  return fit;
}

}  // namespace floatdyn
