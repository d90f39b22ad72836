#include "models/hydro/kernel_realization.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace floatdyn {

double KernelRealization::kernel(double t) const {
  std::complex<double> sum = 0.0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) sum += residues[i] * std::exp(poles[i] * t);
  return sum.real();
}

namespace {

// The Hankel matrices of the samples and the SVD of H0, shared by every order.
struct HankelFactors {
  Eigen::MatrixXd H1, U, V;
  Eigen::VectorXd s;
};

HankelFactors hankel_factors(const std::vector<double>& samples) {
  const int r = (static_cast<int>(samples.size()) - 1) / 2;
  Eigen::MatrixXd H0(r, r);
  HankelFactors f;
  f.H1.resize(r, r);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) {
      H0(i, j) = samples[static_cast<std::size_t>(i + j)];
      f.H1(i, j) = samples[static_cast<std::size_t>(i + j + 1)];
    }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(H0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  f.U = svd.matrixU();
  f.V = svd.matrixV();
  f.s = svd.singularValues();
  return f;
}

KernelRealization realize(const HankelFactors& f, double dt, int order) {
  if (order < 1 || order > f.s.size() || !(f.s[order - 1] > 1e-14 * f.s[0]))
    throw std::invalid_argument("realize_kernel: the Hankel matrix has rank below the order");
  const Eigen::MatrixXd U = f.U.leftCols(order), V = f.V.leftCols(order);
  const Eigen::VectorXd root = f.s.head(order).cwiseSqrt(), inverse_root = root.cwiseInverse();
  const Eigen::MatrixXd Ad = inverse_root.asDiagonal() * (U.transpose() * f.H1 * V) * inverse_root.asDiagonal();
  KernelRealization out;
  out.B = root.cwiseProduct(V.row(0).transpose());
  out.C = U.row(0).cwiseProduct(root.transpose());
  // A = ln(A_d) / dt on the eigenvalues.
  Eigen::EigenSolver<Eigen::MatrixXd> eig(Ad);
  const Eigen::MatrixXcd W = eig.eigenvectors();
  Eigen::VectorXcd mu(order);
  for (int i = 0; i < order; ++i) {
    std::complex<double> lambda = eig.eigenvalues()[i];
    if (std::abs(lambda) >= 1.0) lambda = 1.0 / std::conj(lambda);  // mirror an unstable mode
    if (lambda.imag() == 0.0 && lambda.real() <= 0.0) lambda = std::numeric_limits<double>::min();  // drop
    mu[i] = std::log(lambda) / dt;
  }
  const Eigen::MatrixXcd W_inverse = W.inverse();
  out.A = (W * mu.asDiagonal() * W_inverse).real();
  out.poles = mu;
  out.residues = (out.C.cast<std::complex<double>>() * W).transpose().cwiseProduct(W_inverse * out.B.cast<std::complex<double>>());
  return out;
}

}  // namespace

KernelRealization realize_kernel(const std::vector<double>& samples, double dt, int order) {
  const int r = (static_cast<int>(samples.size()) - 1) / 2;
  if (order < 1 || r < order || !(dt > 0.0))
    throw std::invalid_argument("realize_kernel: expected 1 <= order <= (samples - 1) / 2 and dt > 0");
  return realize(hankel_factors(samples), dt, order);
}

KernelRealization fit_kernel(const std::function<double(double)>& kernel, const RealizationSettings& settings) {
  const int count = static_cast<int>(std::round(settings.duration / settings.dt)) + 1;
  if (count < 5 || !(settings.dt > 0.0)) throw std::invalid_argument("fit_kernel: expected at least 5 samples");
  std::vector<double> samples(static_cast<std::size_t>(count)), midpoints(static_cast<std::size_t>(count - 1));
  double peak = 0.0;
  for (int k = 0; k < count; ++k) {
    samples[static_cast<std::size_t>(k)] = kernel(k * settings.dt);
    peak = std::max(peak, std::abs(samples[static_cast<std::size_t>(k)]));
  }
  for (int k = 0; k + 1 < count; ++k) midpoints[static_cast<std::size_t>(k)] = kernel((k + 0.5) * settings.dt);
  if (!(peak > 0.0)) throw std::invalid_argument("fit_kernel: the kernel is 0");
  const int max_order = std::min(settings.max_order, (count - 1) / 2);
  const HankelFactors factors = hankel_factors(samples);
  KernelRealization best;
  best.error = std::numeric_limits<double>::infinity();
  for (int n = 1; n <= max_order; ++n) {
    KernelRealization fit;
    try {
      fit = realize(factors, settings.dt, n);
    } catch (const std::invalid_argument&) {
      break;  // rank exhausted: higher orders add nothing
    }
    double error = 0.0;
    for (int k = 0; k < count; ++k) error = std::max(error, std::abs(fit.kernel(k * settings.dt) - samples[static_cast<std::size_t>(k)]));
    for (int k = 0; k + 1 < count; ++k)
      error = std::max(error, std::abs(fit.kernel((k + 0.5) * settings.dt) - midpoints[static_cast<std::size_t>(k)]));
    fit.error = error / peak;
    const bool stable = (fit.poles.real().array() < 0.0).all();
    if (stable && fit.error < best.error) best = fit;
    if (stable && fit.error <= settings.tolerance) break;
  }
  if (!std::isfinite(best.error)) throw std::invalid_argument("fit_kernel: no stable realization");
  return best;
}

}  // namespace floatdyn
