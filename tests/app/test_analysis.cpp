// Analysis functions on synthetic signals with known period, damping, amplitude and phase.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/analysis/decay_analysis.hpp"
#include "src/analysis/harmonic_fit.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// The free decay of q'' = acc(q, q') from (q0, 0) over [0, duration] by classical RK4 with h = 1 ms, sampled
// every `every` steps.
template <class Acceleration>
std::pair<std::vector<double>, std::vector<double>> free_decay(Acceleration acc, double q0, double duration, int every) {
  std::vector<double> t, x;
  double q = q0, v = 0.0;
  const double h = 1e-3;
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int i = 0; i <= steps; ++i) {
    if (i % every == 0) {
      t.push_back(i * h);
      x.push_back(q);
    }
    const double k1q = v, k1v = acc(q, v);
    const double k2q = v + h / 2 * k1v, k2v = acc(q + h / 2 * k1q, v + h / 2 * k1v);
    const double k3q = v + h / 2 * k2v, k3v = acc(q + h / 2 * k2q, v + h / 2 * k2v);
    const double k4q = v + h * k3v, k4v = acc(q + h * k3q, v + h * k3v);
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {t, x};
}

// x(t) = x_eq + A e^{-zeta w_n t} cos(w_d t), the free decay of a linear oscillator.
TEST(DecayAnalysis, LinearOscillatorPeriodAndDampingRatio) {
  const double Tn = 17.3, zeta = 0.04, A = 1.2, x_eq = -0.3;
  const double wn = 2 * pi / Tn, wd = wn * std::sqrt(1 - zeta * zeta);
  std::vector<double> t, x;
  for (double s = 0.0; s <= 200.0; s += 0.05) {
    t.push_back(s);
    x.push_back(x_eq + A * std::exp(-zeta * wn * s) * std::cos(wd * s));
  }
  const DecayAnalysis d = analyse_decay(t, x, x_eq);
  EXPECT_NEAR(d.period, 2 * pi / wd, 1e-4);
  // The log decrement of e^{-zeta wn t} over a damped period is 2 pi zeta / sqrt(1 - zeta^2), which the
  // formula zeta = delta / sqrt(4 pi^2 + delta^2) inverts exactly.
  EXPECT_NEAR(d.damping_ratio, zeta, 2e-5);
  EXPECT_NEAR(d.linear_damping_ratio, zeta, 2e-5);
  EXPECT_NEAR(d.quadratic_coefficient, 0.0, 1e-4);
}

// Linear plus quadratic damping, x'' + 2 z1 w x' + b |x'| x' + w^2 x = 0 integrated by RK4: the fit recovers
// z1 and c_2 = 4 b / (3 pi) (equivalent linearisation over a cycle of amplitude A: b |v| v ~ (8/(3 pi)) b w A v,
// so zeta_eq = z1 + (4/(3 pi)) b A).
TEST(DecayAnalysis, LinearPlusQuadraticDamping) {
  const double w = 2 * pi / 20.0, z1 = 0.02, b = 0.05;
  const auto acc = [&](double q, double v) { return -2 * z1 * w * v - b * std::abs(v) * v - w * w * q; };
  const auto [t, x] = free_decay(acc, 2.0, 400.0, 20);
  const DecayAnalysis d = analyse_decay(t, x, 0.0);
  EXPECT_NEAR(d.linear_damping_ratio, z1, 2e-3);
  EXPECT_NEAR(d.quadratic_coefficient, 4 * b / (3 * pi), 0.1 * 4 * b / (3 * pi));
  EXPECT_GT(d.damping_ratio, z1);  // the first, large cycles feel the quadratic drag
}

// Cubic damping x'' + b x'^3 + w^2 x = 0: the equivalent ratio grows like A^2, so a straight line through
// (A_i, zeta_i) crosses zero at a negative intercept; the fit keeps zeta_1 >= 0 and puts it all in the
// quadratic term (the best non-negative fit).
TEST(DecayAnalysis, LinearPlusQuadraticFitStaysNonNegative) {
  const double w = 2 * pi / 5.0, b = 2.0;
  const auto acc = [&](double q, double v) { return -b * v * v * v - w * w * q; };
  const auto [t, x] = free_decay(acc, 1.0, 60.0, 10);
  const DecayAnalysis d = analyse_decay(t, x, 0.0);
  EXPECT_EQ(d.linear_damping_ratio, 0.0);
  EXPECT_GT(d.quadratic_coefficient, 0.0);
}

TEST(DecayAnalysis, RejectsRecordsWithoutCycles) {
  std::vector<double> t, x;
  for (int i = 0; i < 100; ++i) {
    t.push_back(i);
    x.push_back(1.0 + i);
  }
  EXPECT_THROW(analyse_decay(t, x, 0.0), std::invalid_argument);
}

TEST(HarmonicFit, AmplitudesAndPhasesOfASignalWithHarmonics) {
  const double w = 2 * pi / 14.1;
  std::vector<double> t, x;
  for (double s = 0.0; s <= 600.0; s += 0.25) {
    t.push_back(s);
    const double transient = s < 100 ? 3.0 * std::exp(-s / 10.0) * std::sin(0.3 * s) : 0.0;
    x.push_back(0.7 + 1.3 * std::cos(w * s - 0.4) + 0.2 * std::cos(2 * w * s + 2.1) + transient);
  }
  const HarmonicFit f = fit_harmonics(t, x, w, 600.0 - 20 * 14.1, 2);
  EXPECT_NEAR(f.mean, 0.7, 1e-10);
  EXPECT_NEAR(f.amplitudes[0], 1.3, 1e-10);
  EXPECT_NEAR(f.phases[0], -0.4, 1e-10);
  EXPECT_NEAR(f.amplitudes[1], 0.2, 1e-10);
  EXPECT_NEAR(f.phases[1], 2.1, 1e-10);
  EXPECT_LT(f.residual_rms, 1e-10);
}

}  // namespace
}  // namespace floatdyn

#include "src/analysis/spectral_summary.hpp"

namespace floatdyn {
namespace {

// A sine of amplitude A at f0 on a bin: variance A^2 / 2, the peak at f0, Tm01 = 1 / f0.
TEST(SpectralSummary, SineHasItsVarianceAndPeak) {
  const double A = 1.5, f0 = 0.1, dt = 0.25;
  std::vector<double> x;
  for (int k = 0; k < 8192; ++k) x.push_back(A * std::sin(2 * pi * f0 * k * dt + 0.3));
  const SpectralSummary s = summarise(welch_psd(x, dt, 1024));
  EXPECT_NEAR(s.m0 / (A * A / 2), 1.0, 1e-2);
  EXPECT_NEAR(s.peak_frequency, f0, 1.0 / (1024 * dt) / 2);
  EXPECT_NEAR(s.mean_period, 1.0 / f0, 2e-2 / f0);
  EXPECT_NEAR(s.significant, 4 * std::sqrt(s.m0), 1e-12);
}

}  // namespace
}  // namespace floatdyn
