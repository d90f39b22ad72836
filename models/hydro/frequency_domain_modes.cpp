#include "models/hydro/frequency_domain_modes.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace floatdyn {

namespace {

Matrix6 table_at(const std::vector<double>& omega, const std::vector<Matrix6>& rows, double w) {
  if (w <= omega.front()) return rows.front();
  if (w >= omega.back()) return rows.back();
  std::size_t k = 1;
  while (omega[k] < w) ++k;
  const double s = (w - omega[k - 1]) / (omega[k] - omega[k - 1]);
  return (1.0 - s) * rows[k - 1] + s * rows[k];
}

}  // namespace

Matrix6 added_mass_at(const RadiationCoefficients& c, double omega) {
  if (omega < c.omega.front() && c.added_mass_zero_frequency) {
    const double s = omega / c.omega.front();
    return (1.0 - s) * *c.added_mass_zero_frequency + s * c.added_mass.front();
  }
  if (omega > c.omega.back() && c.added_mass_infinite_frequency) return *c.added_mass_infinite_frequency;
  return table_at(c.omega, c.added_mass, omega);
}

Matrix6 damping_at(const RadiationCoefficients& c, double omega) { return table_at(c.omega, c.damping, omega); }

FrequencyDomainMode frequency_domain_mode(const Matrix6& M, const Matrix6& K, const RadiationCoefficients& c, int dof) {
  if (dof < 0 || dof > 5) throw std::invalid_argument("frequency_domain_mode: dof outside 0-5");
  Matrix6 A = c.added_mass_infinite_frequency ? *c.added_mass_infinite_frequency : c.added_mass.back();
  double w = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Matrix6 mass = M + A;
    Eigen::EigenSolver<Matrix6> eig(mass.partialPivLu().solve(K));
    int best = -1;
    double best_share = -1.0;
    Vector6 best_shape = Vector6::Zero();
    double best_lambda = 0.0;
    for (int m = 0; m < 6; ++m) {
      const std::complex<double> lambda = eig.eigenvalues()[m];
      if (!(lambda.real() > 0.0) || std::abs(lambda.imag()) > 1e-9 * std::abs(lambda)) continue;
      Vector6 phi = eig.eigenvectors().col(m).real();
      const Vector6 energy = phi.cwiseProduct(mass * phi).cwiseAbs();
      Eigen::Index dominant = 0;
      energy.maxCoeff(&dominant);
      if (dominant != dof) continue;
      const double share = energy[dof] / energy.sum();
      if (share > best_share) {
        best = m;
        best_share = share;
        best_shape = phi / phi[dof];
        best_lambda = lambda.real();
      }
    }
    if (best < 0) throw std::runtime_error("frequency_domain_mode: no mode with positive stiffness dominated by DOF " + std::to_string(dof));
    const double next = std::sqrt(best_lambda);
    const bool settled = std::abs(next - w) <= 1e-10 * next;
    w = next;
    A = added_mass_at(c, w);
    if (settled) {
      FrequencyDomainMode out;
      out.dof = dof;
      out.omega = w;
      out.period = 2.0 * std::numbers::pi / w;
      out.shape = best_shape;
      const Matrix6 B = damping_at(c, w);
      out.damping_ratio = best_shape.dot(B * best_shape) / (2.0 * w * best_shape.dot((M + A) * best_shape));
      return out;
    }
  }
  throw std::runtime_error("frequency_domain_mode: the frequency did not settle in 200 iterations");
}

}  // namespace floatdyn
