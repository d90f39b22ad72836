// Radiation memory of the OC4 DeepCwind semi from its WAMIT .1 file (validation/data/oc4-wamit).
//
// Independent values: B(w) itself, which the kernel must give back by the inverse transform
// B(w) = int_0^inf K(t) cos(w t) dt; the PER = 0 row of the file (A_inf from WAMIT), which Ogilvie's
// relation must reproduce from A(w) and B(w); and the kernel, which the state-space fit must follow.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "models/hydro/radiation_memory.hpp"
#include "models/hydro/retardation_kernel.hpp"
#include "src/io/wamit_radiation_file.hpp"

namespace floatdyn {
namespace {

const RadiationCoefficients& oc4() {
  static const RadiationCoefficients c =
      read_radiation_coefficients(std::string(FLOATDYN_SOURCE_DIR) + "/validation/data/oc4-wamit/marin_semi.1", 1025.0, 1.0);
  return c;
}

// The state-space fit with the default settings (ERA on K at 0.25 s over 100 s, orders up to 30,
// tolerance 0.5 % of max |K|), made once for the tests that use it.
const RadiationStateSpace& oc4_state_space() {
  static const RadiationStateSpace ss = fit_radiation_state_space(oc4());
  return ss;
}

std::vector<double> series(const std::vector<Matrix6>& m, int i, int j) {
  std::vector<double> out;
  for (const Matrix6& x : m) out.push_back(x(i, j));
  return out;
}

constexpr const char* dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

}  // namespace

TEST(Oc4RadiationMemory, KernelTransformsBackToTheDampingWithinOnePercent) {
  // K on t = 0 .. 100 s by 0.1 s, B back by the trapezoid of K(t) cos(w t), at the table frequencies of
  // 0.1 to 4 rad/s (the waves' band and beyond), against max |B| of the pair.
  const RadiationCoefficients& c = oc4();
  const double dt = 0.1;
  const int count = 1001;
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{0, 0}, {2, 2}, {4, 4}, {5, 5}, {0, 4}}) {
    const std::vector<double> B = series(c.damping, i, j);
    const std::vector<double> K = retardation_kernel_samples(c.omega, B, dt, count);
    double peak = 0.0, worst = 0.0;
    for (double b : B) peak = std::max(peak, std::abs(b));
    for (std::size_t k = 0; k < c.omega.size(); k += 3) {
      const double w = c.omega[k];
      if (w < 0.1 || w > 4.0) continue;
      double back = 0.5 * K[0];
      for (int n = 1; n < count; ++n) back += (n == count - 1 ? 0.5 : 1.0) * K[static_cast<std::size_t>(n)] * std::cos(w * n * dt);
      worst = std::max(worst, std::abs(back * dt - B[k]));
    }
    std::printf("OC4 B_%d%d back from K(t): max error %.3f %% of max |B|\n", i + 1, j + 1, 100.0 * worst / peak);
    EXPECT_LT(worst, 0.01 * peak) << i << j;
  }
}

TEST(Oc4RadiationMemory, OgilviesRelationReproducesTheInfiniteFrequencyRow) {
  // A_inf extrapolated (frequencies >= 0.2 rad/s, K to 100 s) against WAMIT's PER = 0 row.
  const RadiationCoefficients& c = oc4();
  ASSERT_TRUE(c.added_mass_infinite_frequency);
  for (int i = 0; i < 6; ++i) {
    const double read = (*c.added_mass_infinite_frequency)(i, i);
    const double extrapolated = extrapolated_infinite_frequency_added_mass(c.omega, series(c.added_mass, i, i), series(c.damping, i, i));
    std::printf("OC4 A_inf %-5s read %.5g, extrapolated %.5g (%+.3f %%)\n", dof_names[i], read, extrapolated,
                100.0 * (extrapolated / read - 1.0));
    EXPECT_NEAR(extrapolated, read, 0.01 * read) << dof_names[i];
  }
}

TEST(Oc4RadiationMemory, StateSpaceFitFollowsTheKernelAndTheDamping) {
  const RadiationCoefficients& c = oc4();
  const RadiationStateSpace& ss = oc4_state_space();
  ASSERT_GE(ss.pairs().size(), 8u);  // the 6 diagonal terms and surge-pitch, sway-roll at least
  const RealizationSettings settings;
  for (const RadiationMemoryPair& p : ss.pairs()) {
    // The fit's own error (samples and midpoints), and B(w) of the fit, Re C (i w - A)^{-1} B, in the
    // band 0.2 - 2 rad/s against the table, of max |B|.
    const std::vector<double> B = series(c.damping, p.i, p.j);
    double peak = 0.0, worst = 0.0;
    for (double b : B) peak = std::max(peak, std::abs(b));
    const int n = p.fit.order();
    for (std::size_t k = 0; k < c.omega.size(); k += 5) {
      const double w = c.omega[k];
      if (w < 0.2 || w > 2.0) continue;
      const Eigen::MatrixXcd M = std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - p.fit.A.cast<std::complex<double>>();
      const std::complex<double> h = (p.fit.C.cast<std::complex<double>>() * M.partialPivLu().solve(p.fit.B.cast<std::complex<double>>()))(0);
      worst = std::max(worst, std::abs(h.real() - B[k]));
    }
    std::printf("OC4 K_%d%d state-space fit: order %2d, K error %.2f %% of max |K|, B(w) error %.2f %% of max |B|\n",
                p.i + 1, p.j + 1, n, 100.0 * p.fit.error, 100.0 * worst / peak);
    EXPECT_LE(p.fit.error, settings.tolerance) << p.i << p.j;
    EXPECT_LT(worst, 0.05 * peak) << p.i << p.j;
  }
}

// The transfer function velocity -> memory load of the table, H_ij(w) = B_ij(w) + i w (A_ij(w) - A_inf,ij)
// (linear between table points), and of a fitted pair, C (i w - A)^{-1} B.
std::complex<double> table_transfer(const RadiationCoefficients& c, int i, int j, double w) {
  std::size_t k = 1;
  while (k + 1 < c.omega.size() && c.omega[k] < w) ++k;
  const double s = (w - c.omega[k - 1]) / (c.omega[k] - c.omega[k - 1]);
  const double b = (1 - s) * c.damping[k - 1](i, j) + s * c.damping[k](i, j);
  const double a = (1 - s) * c.added_mass[k - 1](i, j) + s * c.added_mass[k](i, j);
  return {b, w * (a - (*c.added_mass_infinite_frequency)(i, j))};
}

std::complex<double> fitted_transfer(const KernelRealization& fit, double w) {
  std::complex<double> h = 0.0;
  for (Eigen::Index n = 0; n < fit.poles.size(); ++n) h += fit.residues[n] / (std::complex<double>(0.0, w) - fit.poles[n]);
  return h;
}

TEST(Oc4RadiationMemory, StateSpaceAndConvolutionDifferByTheFitsTransferError) {
  // The two selectable evaluations on one velocity history (surge, heave and pitch, sums of sines started
  // smoothly over 20 s), RK4 for the states at 0.02 s, the convolution committed at the same instants,
  // compared over 40 - 60 s. In steady state they differ by the fit's transfer error at the motion's
  // frequencies, |dF_i| <= sum_j sum_k |H_fit,ij(w_k) - H_ij(w_k)| |v_jk|: that bound (plus 1 % of the peak
  // load for the start-up and the convolution's own interpolation) is what is asserted. Printed: both.
  // Only the surge-heave-pitch pairs (the others are not excited here): a copy without sway, roll, yaw.
  RadiationCoefficients c = oc4();
  for (Matrix6& b : c.damping)
    for (int k : {1, 3, 5}) {
      b.row(k).setZero();
      b.col(k).setZero();
    }
  const RadiationStateSpace ss = fit_radiation_state_space(c);
  RadiationConvolution conv = radiation_convolution(c, 0.05);
  struct Sine {
    int dof;
    double amplitude, omega;
  };
  const std::vector<Sine> sines = {{2, 0.5, 0.36}, {2, 0.2, 0.9}, {4, 0.02, 0.23}, {4, 0.01, 0.7}, {0, 0.3, 0.23}};
  const auto velocity = [&](double t) {
    const double ramp = t < 20.0 ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / 20.0)) : 1.0;
    Vector6 v = Vector6::Zero();
    for (const Sine& s : sines) v[s.dof] += ramp * s.amplitude * std::sin(s.omega * t);
    return v;
  };
  Vector6 bound = Vector6::Zero();
  for (const RadiationMemoryPair& p : ss.pairs())
    for (const Sine& s : sines)
      if (s.dof == p.j) bound[p.i] += std::abs(fitted_transfer(p.fit, s.omega) - table_transfer(c, p.i, p.j, s.omega)) * s.amplitude;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(ss.state_count());
  const double h = 0.02;
  Vector6 worst = Vector6::Zero(), peak = Vector6::Zero();
  for (int n = 0; n < 3000; ++n) {
    const double t = n * h;
    conv.commit(t, velocity(t));
    const Eigen::VectorXd k1 = ss.state_rate(z, velocity(t)), k2 = ss.state_rate(z + 0.5 * h * k1, velocity(t + 0.5 * h)),
                          k3 = ss.state_rate(z + 0.5 * h * k2, velocity(t + 0.5 * h)), k4 = ss.state_rate(z + h * k3, velocity(t + h));
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (t + h < 40.0 || n % 5) continue;
    const Vector6 a = ss.force(z), b = conv.force(t + h, velocity(t + h));
    worst = worst.cwiseMax((a - b).cwiseAbs());
    peak = peak.cwiseMax(b.cwiseAbs());
  }
  for (int i : {0, 2, 4}) {
    std::printf("OC4 memory load, %-5s: state space - convolution %.2f %% of the peak %.4g; the fit's transfer error "
                "allows %.2f %%\n", dof_names[i], 100.0 * worst[i] / peak[i], peak[i], 100.0 * bound[i] / peak[i]);
    EXPECT_LT(worst[i], bound[i] + 0.01 * peak[i]) << dof_names[i];
  }
}

}  // namespace floatdyn
