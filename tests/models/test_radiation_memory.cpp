// Radiation memory: the retardation kernel, its state-space realization, and the history convolution.
//
// Independent values: the cosine transform of B(w) = c w^2 e^{-w}, K(t) = (2/pi) 2 c (1 - 3 t^2) / (1 + t^2)^3;
// a kernel that is exactly two damped oscillations, whose poles and convolutions have closed forms
// (int_0^t e^{q (t - s)} e^{r s} ds = (e^{r t} - e^{q t}) / (r - q)); central finite differences for the
// Jacobians; and the bound of the linear interpolants for the convolution.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "models/hydro/kernel_realization.hpp"
#include "models/hydro/radiation_memory.hpp"
#include "models/hydro/retardation_kernel.hpp"
#include "tests/support/finite_difference.hpp"

namespace floatdyn {
namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

// K(t) = sum over the two modes of Re(g e^{p t}).
const cd p1(-0.3, 1.2), p2(-0.1, 0.4);
const cd g1(1.0, 0.0), g2(0.0, -0.5);  // Re(g2 e^{p2 t}) = 0.5 e^{-0.1 t} sin(0.4 t)
double two_mode_kernel(double t) { return (g1 * std::exp(p1 * t) + g2 * std::exp(p2 * t)).real(); }

// int_0^t K(t - s) sin(w s) ds in closed form.
double two_mode_convolution(double t, double w) {
  const auto I = [t](cd q, cd r) { return (std::exp(r * t) - std::exp(q * t)) / (r - q); };
  cd sum = 0.0;
  for (const auto& [g, p] : {std::pair{g1, p1}, std::pair{g2, p2}}) {
    // Re(g e^{p tau}) = (g e^{p tau} + conj(g) e^{conj(p) tau}) / 2, sin(w s) = (e^{i w s} - e^{-i w s}) / 2i
    for (const auto& [gg, q] : {std::pair{g, p}, std::pair{std::conj(g), std::conj(p)}})
      sum += 0.5 * gg * (I(q, cd(0.0, w)) - I(q, cd(0.0, -w))) / cd(0.0, 2.0);
  }
  return sum.real();
}

}  // namespace

TEST(RetardationKernel, CosineTransformOfASmoothDamping) {
  // B(w) = c w^2 e^{-w} on 0.01 .. 40 rad/s, step 0.01: the interpolant's transform against the analytic
  // one, within the interpolation error (h^2 max|B''| / 8 ~ 2.5e-5 c, times 2/pi and the band ~ 1e-4 K(0)).
  const double c = 3.0e5;
  std::vector<double> w, b;
  for (int k = 1; k <= 4000; ++k) {
    w.push_back(0.01 * k);
    b.push_back(c * w.back() * w.back() * std::exp(-w.back()));
  }
  const auto exact = [c](double t) { return 2.0 / pi * 2.0 * c * (1.0 - 3.0 * t * t) / std::pow(1.0 + t * t, 3); };
  for (double t : {0.0, 0.1, 0.37, 1.0, 2.5, 7.0, 20.0})
    EXPECT_NEAR(retardation_kernel(w, b, t), exact(t), 1e-4 * exact(0.0)) << "t = " << t;
  EXPECT_EQ(retardation_kernel(w, b, -2.5), retardation_kernel(w, b, 2.5));
  const std::vector<double> samples = retardation_kernel_samples(w, b, 0.5, 5);
  EXPECT_EQ(samples[3], retardation_kernel(w, b, 1.5));
  EXPECT_THROW(retardation_kernel({1.0}, {1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(retardation_kernel({1.0, 1.0}, {1.0, 2.0}, 0.0), std::invalid_argument);
}

TEST(KernelRealization, RecoversTheModesOfAnExactTwoModeKernel) {
  RealizationSettings s;
  s.dt = 0.2;
  s.duration = 60.0;
  s.tolerance = 1e-6;
  const KernelRealization fit = fit_kernel(two_mode_kernel, s);
  EXPECT_EQ(fit.order(), 4);
  EXPECT_LT(fit.error, 1e-6);
  std::vector<cd> poles(fit.poles.data(), fit.poles.data() + fit.order());
  for (cd expected : {p1, std::conj(p1), p2, std::conj(p2)}) {
    double nearest = 1e9;
    for (cd p : poles) nearest = std::min(nearest, std::abs(p - expected));
    EXPECT_LT(nearest, 1e-6) << expected;
  }
  // C e^{A t} B from the real matrices (by a fine Taylor-free route: the rate equation integrated by RK4)
  // equals K: z' = A z, z(0) = B, K(t) = C z(t).
  Eigen::VectorXd z = fit.B;
  const double h = 0.005;
  for (int n = 0; n < 1000; ++n) {  // to t = 5 s
    const Eigen::VectorXd k1 = fit.A * z, k2 = fit.A * (z + 0.5 * h * k1), k3 = fit.A * (z + 0.5 * h * k2),
                          k4 = fit.A * (z + h * k3);
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_NEAR(fit.C.dot(z), two_mode_kernel(5.0), 1e-8);
}

TEST(RadiationStateSpace, ConvolutionOfASineMatchesTheClosedForm) {
  RealizationSettings s;
  s.dt = 0.2;
  s.duration = 60.0;
  s.tolerance = 1e-6;
  const RadiationStateSpace ss({{2, 2, fit_kernel(two_mode_kernel, s)}});
  const double w = 0.8, h = 0.005;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(ss.state_count());
  const auto velocity = [w](double t) {
    Vector6 v = Vector6::Zero();
    v[2] = std::sin(w * t);
    return v;
  };
  double t = 0.0;
  for (int n = 0; n < 4000; ++n, t += h) {  // RK4 to t = 20 s
    const Eigen::VectorXd k1 = ss.state_rate(z, velocity(t)), k2 = ss.state_rate(z + 0.5 * h * k1, velocity(t + 0.5 * h)),
                          k3 = ss.state_rate(z + 0.5 * h * k2, velocity(t + 0.5 * h)), k4 = ss.state_rate(z + h * k3, velocity(t + h));
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_NEAR(ss.force(z)[2], -two_mode_convolution(20.0, w), 1e-7);
  EXPECT_EQ(ss.force(z)[0], 0.0);
}

TEST(RadiationStateSpace, JacobiansMatchCentralDifferences) {
  RealizationSettings s;
  s.dt = 0.2;
  s.duration = 60.0;
  s.tolerance = 1e-6;
  const KernelRealization fit = fit_kernel(two_mode_kernel, s);
  const RadiationStateSpace ss({{2, 2, fit}, {0, 4, fit}, {4, 0, fit}});
  const int n = ss.state_count();
  Eigen::VectorXd x(n + 6);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = u(random);
  const auto rate = [&](const Eigen::VectorXd& y) { return ss.state_rate(y.head(n), y.tail<6>()); };
  const auto force = [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(ss.force(y.head(n))); };
  Eigen::MatrixXd exact_rate(n, n + 6), exact_force = Eigen::MatrixXd::Zero(6, n + 6);
  exact_rate << ss.rate_state_jacobian(), ss.rate_velocity_jacobian();
  exact_force.leftCols(n) = ss.force_state_jacobian();
  EXPECT_LT(testing::relative_difference(exact_rate, testing::central_difference(rate, x)), 1e-8);
  EXPECT_LT(testing::relative_difference(exact_force, testing::central_difference(force, x)), 1e-8);
}

TEST(RadiationConvolution, VariableStepsWithRejectedTrialsMatchTheClosedForm) {
  // The kernel sampled at 0.01 s over 60 s; steps of 0.005 to 0.03 s; after every commit a trial at a
  // later time with a velocity that is not the solution (a rejected step): it must leave no trace.
  const double dt = 0.01, w = 0.8;
  std::vector<double> samples;
  for (int k = 0; k <= 6000; ++k) samples.push_back(two_mode_kernel(k * dt));
  RadiationConvolution with_trials({{2, 2, samples}}, dt), plain({{2, 2, samples}}, dt);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> step(0.005, 0.03);
  const auto velocity = [w](double t) {
    Vector6 v = Vector6::Zero();
    v[2] = std::sin(w * t);
    return v;
  };
  double t = 0.0, worst = 0.0;
  while (t < 20.0) {
    with_trials.commit(t, velocity(t));
    plain.commit(t, velocity(t));
    const double h = step(random);
    Vector6 wrong = velocity(t + 2.0 * h);
    wrong[2] += 5.0;
    (void)with_trials.force(t + 2.0 * h, wrong);  // a rejected trial
    t += h;
    const double f = with_trials.force(t, velocity(t))[2];
    EXPECT_EQ(f, plain.force(t, velocity(t))[2]);
    if (t > 1.0) worst = std::max(worst, std::abs(f + two_mode_convolution(t, w)));
  }
  // Linear interpolants: v'' <= w^2 with steps <= 0.03 s, K'' <= |p|^2 max over modes ~ 1.6 with dt = 0.01:
  // (0.03^2 0.64 + 0.01^2 1.6) / 8 times int |K| ds (< 6) is 5e-4.
  EXPECT_LT(worst, 5e-4);
}

TEST(RadiationConvolution, RecommitDropsLaterNodesAndJacobianMatchesDifferences) {
  const double dt = 0.05;
  std::vector<double> samples;
  for (int k = 0; k <= 400; ++k) samples.push_back(two_mode_kernel(k * dt));
  RadiationConvolution a({{2, 2, samples}, {0, 4, samples}}, dt), b({{2, 2, samples}, {0, 4, samples}}, dt);
  Vector6 v = Vector6::Zero();
  for (int k = 0; k < 50; ++k) {
    v[2] = std::cos(0.3 * k);
    v[4] = std::sin(0.2 * k);
    a.commit(0.1 * k, v);
    b.commit(0.1 * k, v);
  }
  Vector6 other = v;
  other[2] = 9.0;
  a.commit(5.2, other);  // later nodes, then a restart from 4.95 s drops them
  a.commit(5.3, other);
  a.commit(4.95, v);
  b.commit(4.95, v);
  EXPECT_EQ(a.history_size(), b.history_size());
  Vector6 trial = v;
  trial[2] = 0.7;
  trial[4] = -0.4;
  EXPECT_EQ(a.force(5.02, trial), b.force(5.02, trial));
  // dF/dv for the trial velocity at 5.02 s.
  const auto f = [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(a.force(5.02, Vector6(x))); };
  const Eigen::MatrixXd numeric = testing::central_difference(f, Eigen::VectorXd(trial));
  EXPECT_LT(testing::relative_difference(Eigen::MatrixXd(a.velocity_jacobian(5.02)), numeric), 1e-8);
  EXPECT_NE(a.velocity_jacobian(5.02)(2, 2), 0.0);
}

}  // namespace floatdyn
