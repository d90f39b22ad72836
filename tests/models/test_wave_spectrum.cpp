// Wave spectra: JONSWAP / Pierson-Moskowitz normalisation and moments, tables, energy quantiles.
//
// Independent values: MODEL §7 (Tm01, Tm02 for gamma 3.3 and 1); the Pierson-Moskowitz closed forms
// (gamma = 1, hm0 normalisation: S = 5/16 Hs^2 Tp^-4 f^-5 exp(-1.25 (Tp f)^-4), whose cumulative is
// Hs^2/16 exp(-1.25 (Tp f)^-4) and whose moments are m_n = Hs^2/16 fp^n Gamma(1 - n/4) 1.25^(n/4));
// composite Simpson integrals computed separately (Python, 20000 intervals per piece, tail mapped to
// u = 1/f) for gamma = 3.3 and 7; triangles for tables.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "models/waves/wave_spectrum.hpp"

namespace floatdyn {
namespace {

constexpr double hs = 2.5;  // m
constexpr double tp = 9.0;  // s

double pm_moment(int n) {  // Hs^2/16 fp^n Gamma(1 - n/4) 1.25^(n/4)
  return hs * hs / 16.0 * std::pow(1.0 / tp, n) * std::tgamma(1.0 - n / 4.0) * std::pow(1.25, n / 4.0);
}
double pm_cumulative(double f) { return hs * hs / 16.0 * std::exp(-1.25 / std::pow(tp * f, 4)); }

}  // namespace

TEST(WaveSpectrum, JonswapPeriodsMatchModelSection7) {
  const WaveSpectrum j33 = WaveSpectrum::jonswap(hs, tp, 3.3);
  const WaveSpectrum j1 = WaveSpectrum::jonswap(hs, tp, 1.0);
  EXPECT_NEAR(j33.tm01() / tp, 0.8343, 0.01 * 0.8343);
  EXPECT_NEAR(j33.tm02() / tp, 0.7776, 0.01 * 0.7776);
  EXPECT_NEAR(j1.tm01() / tp, 0.7718, 0.01 * 0.7718);
  EXPECT_NEAR(j1.tm02() / tp, 0.7105, 0.01 * 0.7105);
  // Tighter, against the separate Simpson integration (MODEL's Tm02 figures are 2-3e-4 high, as a
  // truncated m2 integral would be).
  EXPECT_NEAR(j33.tm01() / tp, 0.83432796, 1e-7);
  EXPECT_NEAR(j33.tm02() / tp, 0.77739921, 1e-7);
  const WaveSpectrum j7 = WaveSpectrum::jonswap(hs, tp, 7.0);
  EXPECT_NEAR(j7.tm01() / tp, 0.87747496, 1e-7);
  EXPECT_NEAR(j7.tm02() / tp, 0.82849766, 1e-7);
}

namespace {

// Composite Simpson of x^(n-5) exp(-1.25 x^-4) gamma^exp(-(x - 1)^2 / (2 sigma^2)) over x = Tp f in (0, inf):
// pieces [0.05, 1] and [1, 3], the tail mapped to u = 1/x. Proportional to Tp^(n-4) m_n.
double simpson_shape_moment(int n, double gamma) {
  const auto g = [&](double x) {
    const double sigma = x <= 1.0 ? 0.07 : 0.09;
    return std::pow(x, n - 5) * std::exp(-1.25 / std::pow(x, 4)) *
           std::pow(gamma, std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma)));
  };
  const auto simpson = [](const auto& h, double a, double b, int intervals) {
    const double dx = (b - a) / intervals;
    double sum = h(a) + h(b);
    for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * h(a + i * dx);
    return sum * dx / 3.0;
  };
  const auto tail = [&](double u) { return u > 0.0 ? g(1.0 / u) / (u * u) : 0.0; };
  return simpson(g, 0.05, 1.0, 200000) + simpson(g, 1.0, 3.0, 200000) + simpson(tail, 0.0, 1.0 / 3.0, 20000);
}

}  // namespace

// A very peaked JONSWAP (gamma 1000 and 1e6, far past any sea: the reader allows 1 to 20) once sent the adaptive
// quadrature into a 2^40-interval recursion for minutes. Its work is bounded now, and its periods are right.
TEST(WaveSpectrum, PeakedJonswapIsIntegratedInBoundedWork) {
  for (const double gamma : {20.0, 1000.0, 1e6}) {
    const auto start = std::chrono::steady_clock::now();
    const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, gamma);
    const double tm01 = j.tm01(), tm02 = j.tm02();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.0) << "gamma " << gamma;
    const double i0 = simpson_shape_moment(0, gamma), i1 = simpson_shape_moment(1, gamma),
                 i2 = simpson_shape_moment(2, gamma);
    EXPECT_NEAR(tm01 / tp, i0 / i1, 1e-8) << "gamma " << gamma;
    EXPECT_NEAR(tm02 / tp, std::sqrt(i0 / i2), 1e-8) << "gamma " << gamma;
    EXPECT_NEAR(j.hm0(), hs, 1e-9 * hs);
  }
}

TEST(WaveSpectrum, PiersonMoskowitzMomentsAreTheClosedForms) {
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  EXPECT_NEAR(pm.beta(), 5.0 / 16.0, 1e-12);
  for (int n = 0; n <= 3; ++n) EXPECT_NEAR(pm.moment(n) / pm_moment(n), 1.0, 1e-11) << "n = " << n;
  EXPECT_NEAR(pm.tm01() / tp, 1.0 / (std::tgamma(0.75) * std::pow(1.25, 0.25)), 1e-11);
  EXPECT_NEAR(pm.tm02() / tp, std::pow(1.25 * std::numbers::pi, -0.25), 1e-11);
  EXPECT_NEAR(pm.hm0(), hs, 1e-11 * hs);
  // Partial moments against the closed-form cumulative.
  for (double f1 : {0.0, 0.05, 0.1, 0.4})
    for (double f2 : {0.11, 0.2, 1.0}) {
      if (f2 <= f1) continue;
      EXPECT_NEAR(pm.moment(0, f1, f2), pm_cumulative(f2) - pm_cumulative(f1), 1e-13 * hs * hs);
    }
  EXPECT_EQ(pm.density(0.0), 0.0);
  EXPECT_EQ(pm.density(-1.0), 0.0);
  EXPECT_NEAR(pm.density(0.1), 5.0 / 16.0 * hs * hs * std::pow(tp, -4) * std::pow(0.1, -5) *
                                   std::exp(-1.25 * std::pow(tp * 0.1, -4)), 1e-15);
}

// MODEL §3 asks for m0 = Hs^2/16 within 1 %: Eq. 8 without Goda's factor meets it (0.9994, 0.9974,
// 0.9998 for gamma 1, 3.3, 7); with the factor, as written, m0 is 9.3 %, 6.8 %, 5.7 % larger.
TEST(WaveSpectrum, NormalisationOfEquation8) {
  for (double gamma : {1.0, 3.3, 7.0}) {
    const WaveSpectrum hm0 = WaveSpectrum::jonswap(hs, tp, gamma);
    const WaveSpectrum goda = WaveSpectrum::jonswap(hs, tp, gamma, JonswapNormalisation::goda);
    EXPECT_NEAR(hm0.moment(0), hs * hs / 16.0, 1e-12 * hs * hs) << gamma;
    const double without_factor = 0.0624 / (0.230 + 0.0336 * gamma - 0.185 / (1.9 + gamma));
    EXPECT_NEAR(without_factor / hm0.beta(), 1.0, 0.01) << gamma;
    EXPECT_NEAR(goda.beta(), without_factor * (1.094 - 0.01915 * std::log(gamma)), 1e-15);
    EXPECT_NEAR(goda.tm01(), hm0.tm01(), 1e-12 * tp);  // same shape
  }
  // 16 m0 / Hs^2 with Goda's factor, from the separate Simpson integration.
  EXPECT_NEAR(16.0 * WaveSpectrum::jonswap(hs, tp, 1.0, JonswapNormalisation::goda).moment(0) / (hs * hs),
              1.09330521, 1e-7);
  EXPECT_NEAR(16.0 * WaveSpectrum::jonswap(hs, tp, 3.3, JonswapNormalisation::goda).moment(0) / (hs * hs),
              1.06832494, 1e-7);
  EXPECT_NEAR(16.0 * WaveSpectrum::jonswap(hs, tp, 7.0, JonswapNormalisation::goda).moment(0) / (hs * hs),
              1.05651780, 1e-7);
  // Pierson-Moskowitz: m0 = beta Hs^2 / 5 exactly.
  const WaveSpectrum goda1 = WaveSpectrum::pierson_moskowitz(hs, tp, JonswapNormalisation::goda);
  EXPECT_NEAR(goda1.moment(0), goda1.beta() * hs * hs / 5.0, 1e-13 * hs * hs);
}

TEST(WaveSpectrum, PeakAndSigma) {
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  EXPECT_EQ(j.peak_frequency(), 1.0 / tp);
  // At the peak the enhancement is gamma; either side the width is sigma = 0.07 below, 0.09 above.
  const double pm_shape_peak = std::exp(-1.25) * std::pow(tp, 5);
  EXPECT_NEAR(j.density(1.0 / tp) / (j.beta() * hs * hs * std::pow(tp, -4) * pm_shape_peak), 3.3, 1e-12);
  for (double x : {0.93, 1.09}) {
    const double sigma = x < 1.0 ? 0.07 : 0.09;
    const double f = x / tp;
    const double pm = std::pow(f, -5) * std::exp(-1.25 * std::pow(x, -4));
    const double enhancement = std::pow(3.3, std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma)));
    EXPECT_NEAR(j.density(f), j.beta() * hs * hs * std::pow(tp, -4) * pm * enhancement, 1e-13 * j.density(f));
  }
  for (double f = 0.02; f < 0.5; f += 0.001) EXPECT_LE(j.density(f), j.density(1.0 / tp));
}

TEST(WaveSpectrum, TableInterpolatesAndIntegratesExactly) {
  // A triangle from 0.1 to 0.3 Hz with its apex 2 m^2/Hz at 0.15 Hz, then zero to 0.4 Hz.
  const WaveSpectrum t = WaveSpectrum::table({0.1, 0.15, 0.3, 0.4}, {0.0, 2.0, 0.0, 0.0});
  EXPECT_EQ(t.density(0.05), 0.0);
  EXPECT_EQ(t.density(0.45), 0.0);
  EXPECT_NEAR(t.density(0.125), 1.0, 1e-15);
  EXPECT_NEAR(t.density(0.2), 2.0 * (0.3 - 0.2) / 0.15, 1e-15);
  EXPECT_EQ(t.peak_frequency(), 0.15);
  const double m0 = 0.5 * 0.2 * 2.0;
  EXPECT_NEAR(t.moment(0), m0, 1e-15);
  EXPECT_NEAR(t.moment(1) / m0, (0.1 + 0.15 + 0.3) / 3.0, 1e-14);  // centroid of the triangle
  // Second moment about 0: m0 (centroid^2 + (a^2 + b^2 + c^2 - ab - bc - ca) / 18).
  const double a = 0.1, b = 0.3, c = 0.15, centroid = (a + b + c) / 3.0;
  EXPECT_NEAR(t.moment(2) / m0, centroid * centroid + (a * a + b * b + c * c - a * b - b * c - c * a) / 18.0, 1e-14);
  // A band edge inside an interval: integral_{0.1}^{0.125} of the rising edge = 0.025 * 1 / 2.
  EXPECT_NEAR(t.moment(0, 0.0, 0.125), 0.0125, 1e-15);
  EXPECT_NEAR(t.frequency_at_energy(0.0, 0.0125), 0.125, 1e-13);
  EXPECT_NEAR(t.energy_quantile(0.5), 0.3 - std::sqrt(0.5 * m0 * 0.15), 1e-13);  // falling edge: S = 2 (0.3 - f) / 0.15

  // A fine table of a JONSWAP spectrum has its moments.
  const WaveSpectrum j = WaveSpectrum::jonswap(hs, tp, 3.3);
  std::vector<double> f, s;
  for (int i = 0; i <= 20000; ++i) {
    f.push_back(0.04 + 0.46 * i / 20000.0);
    s.push_back(j.density(f.back()));
  }
  const WaveSpectrum jt = WaveSpectrum::table(f, s);
  EXPECT_NEAR(jt.moment(0), j.moment(0, 0.04, 0.5), 1e-7 * j.moment(0));
  EXPECT_NEAR(jt.moment(1), j.moment(1, 0.04, 0.5), 1e-7 * j.moment(1));
}

TEST(WaveSpectrum, EnergyQuantilesOfPiersonMoskowitz) {
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  for (double q : {0.001, 0.1, 0.5, 0.9, 0.995}) {
    const double f = std::pow(1.25 / -std::log(q), 0.25) / tp;  // from the closed-form cumulative
    EXPECT_NEAR(pm.energy_quantile(q), f, 1e-12 * f) << q;
  }
  const double from = 0.12, energy = 0.2 * hs * hs / 16.0;
  const double f = pm.frequency_at_energy(from, energy);
  EXPECT_NEAR(pm_cumulative(f) - pm_cumulative(from), energy, 1e-13 * energy);
  EXPECT_THROW(pm.frequency_at_energy(from, hs * hs / 16.0), std::invalid_argument);
}

TEST(WaveSpectrum, RejectsBadInput) {
  EXPECT_THROW(WaveSpectrum::jonswap(0.0, tp), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::jonswap(hs, -1.0), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::jonswap(hs, tp, 0.5), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::table({0.1}, {1.0}), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::table({0.1, 0.1}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::table({0.1, 0.2}, {1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum::table({0.1, 0.2}, {1.0}), std::invalid_argument);
  const WaveSpectrum pm = WaveSpectrum::pierson_moskowitz(hs, tp);
  EXPECT_THROW(pm.moment(4), std::invalid_argument);
  EXPECT_THROW(pm.moment(0, 0.2, 0.1), std::invalid_argument);
  EXPECT_THROW(pm.energy_quantile(1.0), std::invalid_argument);
}

}  // namespace floatdyn
