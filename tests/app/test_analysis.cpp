// Analysis functions on synthetic signals with known period, damping, amplitude and phase.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/analysis/band_pass.hpp"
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

// Released from rest, the offset x_0 is an extremum of the decay, so the release cycle of a linear oscillator
// has the same decrement as every other: its ratio is zeta. With quadratic drag it is the largest, and the
// per-cycle ratios fall with the amplitude along the fit zeta_1 + c_2 A.
TEST(DecayAnalysis, ReleaseCycleIsReportedOnItsOwn) {
  const double w = 2 * pi / 10.0, zeta = 0.05;
  const auto [t, x] = free_decay([&](double q, double v) { return -2 * zeta * w * v - w * w * q; }, 0.8, 120.0, 10);
  const DecayAnalysis d = analyse_decay(t, x, 0.0);
  EXPECT_NEAR(d.release_damping_ratio, zeta, 2e-4);
  EXPECT_NEAR(d.damping_ratio, zeta, 2e-4);

  const double z1 = 0.02, b = 0.05, wq = 2 * pi / 20.0;
  const auto [tq, xq] = free_decay([&](double q, double v) { return -2 * z1 * wq * v - b * std::abs(v) * v - wq * wq * q; },
                                   2.0, 400.0, 20);
  const DecayAnalysis dq = analyse_decay(tq, xq, 0.0);
  ASSERT_GE(dq.cycle_damping_ratios.size(), 5u);
  const double release_amplitude = 0.5 * (2.0 + dq.peak_amplitudes[0]);
  EXPECT_GT(dq.release_damping_ratio, dq.cycle_damping_ratios[0]);
  EXPECT_NEAR(dq.release_damping_ratio, dq.linear_damping_ratio + dq.quadratic_coefficient * release_amplitude,
              0.05 * dq.release_damping_ratio);
  for (size_t i = 1; i < dq.cycle_damping_ratios.size(); ++i) {
    EXPECT_LT(dq.cycle_amplitudes[i], dq.cycle_amplitudes[i - 1]);
    EXPECT_LT(dq.cycle_damping_ratios[i], dq.cycle_damping_ratios[i - 1] + 1e-4);
  }
}

// A release to the negative side is analysed on that side: the same numbers as the mirrored record.
TEST(DecayAnalysis, NegativeReleaseMirrorsThePositiveOne) {
  const double w = 2 * pi / 8.0, z1 = 0.03, b = 0.2;
  const auto acc = [&](double q, double v) { return -2 * z1 * w * v - b * std::abs(v) * v - w * w * q; };
  const auto [t, x] = free_decay(acc, 1.0, 100.0, 10);
  const auto [tn, xn] = free_decay(acc, -1.0, 100.0, 10);
  const DecayAnalysis p = analyse_decay(t, x, 0.0), n = analyse_decay(tn, xn, 0.0);
  EXPECT_NEAR(n.release_damping_ratio, p.release_damping_ratio, 1e-12);
  EXPECT_NEAR(n.damping_ratio, p.damping_ratio, 1e-12);
  EXPECT_NEAR(n.quadratic_coefficient, p.quadratic_coefficient, 1e-9);
}

// The filter passes a sinusoid in its flat band unchanged and removes one two octaves away (zero phase, so the
// passed one is not shifted), away from the last periods where the record is tapered.
TEST(BandPass, PassesTheBandAndRemovesTheRest) {
  std::vector<double> t, in_band, out_band;
  for (int i = 0; i < 4000; ++i) {
    t.push_back(0.05 * i);
    in_band.push_back(std::cos(2 * pi * 0.11 * t.back()));
    out_band.push_back(std::cos(2 * pi * 0.4 * t.back()));
  }
  const FilteredRecord a = band_pass_record(t, in_band, BandPass{0.1, 0.35});
  const FilteredRecord b = band_pass_record(t, out_band, BandPass{0.1, 0.35});
  double pass = 0.0, stop = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] > a.trusted_until - 40.0) continue;  // four periods before the end of the trusted part
    pass = std::max(pass, std::abs(a.y[i] - in_band[i]));
    stop = std::max(stop, std::abs(b.y[i]));
  }
  EXPECT_LT(pass, 2e-3);
  EXPECT_LT(stop, 2e-3);
  EXPECT_NEAR(a.low, 0.1 * std::exp2(-0.35), 1e-12);
  std::vector<double> uneven = t;
  uneven[7] += 0.01;
  EXPECT_THROW(band_pass_record(uneven, in_band, BandPass{0.1, 0.35}), std::invalid_argument);
  EXPECT_THROW(band_pass_record(t, in_band, BandPass{9.0, 0.6}), std::invalid_argument);  // beyond Nyquist
}

// A decay that carries a second mode, as a sway decay of the tank deck carries roll (6.5 s and 3.8 s, 0.77
// octave apart), and a slow one (20 s): the raw peaks are biased by them; band-passed, the released mode's
// ratio comes back, cycle by cycle while the released mode is at least 5 % of its release.
TEST(DecayAnalysis, BandPassRemovesCoupledModes) {
  const double Tn = 6.5, zeta = 0.04;
  const auto mode = [](double T, double z, double s) {
    const double w = 2 * pi / T;
    return std::exp(-z * w * s) * std::cos(w * std::sqrt(1 - z * z) * s);
  };
  std::vector<double> t, x;
  for (double s = 0.0; s <= 130.0; s += 0.02) {
    t.push_back(s);
    x.push_back(mode(Tn, zeta, s) + 0.4 * mode(3.8, 0.03, s) + 0.3 * mode(20.0, 0.01, s));
  }
  const DecayAnalysis raw = analyse_decay(t, x, 0.0);
  const BandPassedDecay filtered = analyse_decay_band_passed(t, x, 0.0);
  EXPECT_GT(std::abs(raw.damping_ratio - zeta), 0.1 * zeta);  // what the coupled modes do to the raw peaks
  EXPECT_NEAR(filtered.analysis.damping_ratio, zeta, 0.05 * zeta);
  EXPECT_NEAR(filtered.analysis.linear_damping_ratio, zeta, 0.05 * zeta);
  EXPECT_NEAR(filtered.analysis.quadratic_coefficient, 0.0, 0.05 * zeta);
  EXPECT_NEAR(filtered.analysis.period, Tn, 0.01 * Tn);
  ASSERT_GE(filtered.analysis.cycle_damping_ratios.size(), 8u);
  EXPECT_EQ(filtered.analysis.release_damping_ratio, 0.0);  // the raw record's to report
  for (size_t i = 0; i < filtered.analysis.cycle_damping_ratios.size(); ++i)
    if (filtered.analysis.cycle_amplitudes[i] >= 0.05) {  // below, the 20 s mode is over 4 times the released one
      EXPECT_NEAR(filtered.analysis.cycle_damping_ratios[i], zeta, 0.05 * zeta) << "cycle " << i;
    }
  EXPECT_NEAR(filtered.low, 1.0 / Tn * std::exp2(-0.35), 0.02 / Tn);
  std::vector<double> from_rest(x.size());  // the same motion started at the equilibrium: no release to scale by
  for (size_t i = 0; i < x.size(); ++i) from_rest[i] = std::sin(2 * pi * t[i] / Tn) * std::exp(-0.1 * t[i]);
  EXPECT_THROW(analyse_decay_band_passed(t, from_rest, 0.0), std::invalid_argument);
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

// Two sines, a strong one at 0.1 Hz and a weak one at 0.4 Hz: the whole spectrum peaks at 0.1 Hz, the band
// 0.3-0.5 Hz at 0.4 Hz with the weak sine's variance alone; a band with fewer than two bins gives zeros.
TEST(SpectralSummary, ABandHasItsOwnPeakAndVariance) {
  const double A = 1.5, B = 0.3, fa = 0.1, fb = 0.4, dt = 0.25;
  std::vector<double> x;
  for (int k = 0; k < 8192; ++k) x.push_back(A * std::sin(2 * pi * fa * k * dt) + B * std::sin(2 * pi * fb * k * dt + 1.0));
  const PowerSpectrum p = welch_psd(x, dt, 1024);
  const double bin = 1.0 / (1024 * dt);
  EXPECT_NEAR(summarise(p).peak_frequency, fa, bin / 2);
  const SpectralSummary band = summarise(p, 0.3, 0.5);
  EXPECT_NEAR(band.peak_frequency, fb, bin / 2);
  EXPECT_NEAR(band.m0 / (B * B / 2), 1.0, 1e-2);
  EXPECT_EQ(band.peak_density, p.density[band.peak_bin]);
  EXPECT_NEAR(p.frequency[band.peak_bin], fb, bin);
  EXPECT_EQ(summarise(p, 0.3001, 0.3002).m0, 0.0);
}

// A band on a nearly straight falling flank (S = 1 - f + f^2 / 100): the largest bin inside is the band's lower
// edge, where the parabola through the edge and its neighbours would put the vertex far outside; the peak is
// that bin.
TEST(SpectralSummary, ABandOnAFlankPeaksAtItsEdge) {
  PowerSpectrum p;
  for (int k = 0; k <= 100; ++k) {
    const double f = 0.01 * k;
    p.frequency.push_back(f);
    p.density.push_back(1.0 - f + f * f / 100);
  }
  const SpectralSummary flank = summarise(p, 0.5, 0.9);
  EXPECT_EQ(flank.peak_bin, 50u);
  EXPECT_DOUBLE_EQ(flank.peak_frequency, 0.5);
  EXPECT_DOUBLE_EQ(flank.peak_density, p.density[50]);
}

}  // namespace
}  // namespace floatdyn
