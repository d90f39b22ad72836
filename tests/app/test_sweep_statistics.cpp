// The sweep's channel statistics against closed forms: rainflow counting on the ASTM E1049-85 example
// sequence, the damage-equivalent load of a sine (2A at N_eq = its cycle count), and Davenport's expected maximum of a Gaussian process against the mean
// largest value of many independent records of it (Monte Carlo) with Rice's up-crossing rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <vector>

#include "src/analysis/expected_maximum.hpp"
#include "src/analysis/rainflow.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// ASTM E1049-85 (2017) Fig. 6 / Table 4: the sequence -2, 1, -3, 5, -1, 3, -4, 4, -2 counts ranges
// 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 cycles.
TEST(Rainflow, AstmE1049ExampleSequence) {
  const std::vector<double> x = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
  std::map<double, double> counted;
  for (const RainflowCycle& c : rainflow_cycles(x)) counted[c.range] += c.count;
  const std::map<double, double> astm = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(counted, astm);
}

// Samples between the turning points, plateaus and a monotone run do not change the count.
TEST(Rainflow, ReversalsIgnoreIntermediateSamplesAndPlateaus) {
  const std::vector<double> dense = {-2, -1, 0, 1, 1, 1, -3, 0, 5, 5, 2, -1, 3, -4, 0, 4, 1, -2};
  EXPECT_EQ(reversals(dense), (std::vector<double>{-2, 1, -3, 5, -1, 3, -4, 4, -2}));
}

// A pure sine of amplitude A over N whole periods: N cycles of range 2A (the start and end residue are half
// cycles that add up to whole ones), so DEL(m, N_eq = N) = 2A for any slope m.
TEST(Rainflow, SineDamageEquivalentLoadIsTwiceTheAmplitude) {
  const double amplitude = 3.7, mean = 10.0;
  const int periods = 25, per_period = 40;
  std::vector<double> x;
  for (int i = 0; i <= periods * per_period; ++i)
    x.push_back(mean + amplitude * std::sin(2 * pi * (i + 0.25 * per_period) / per_period));  // starts at a peak
  const std::vector<RainflowCycle> cycles = rainflow_cycles(x);
  double total = 0.0;
  for (const RainflowCycle& c : cycles) {
    EXPECT_NEAR(c.range, 2 * amplitude, 1e-12);
    EXPECT_NEAR(c.mean, mean, 1e-12);
    total += c.count;
  }
  EXPECT_DOUBLE_EQ(total, periods);
  for (double m : {3.0, 4.0, 5.0}) EXPECT_NEAR(damage_equivalent_load(cycles, m, periods), 2 * amplitude, 1e-12);
  EXPECT_NEAR(damage_equivalent_load(cycles, 3.0, 1.0), 2 * amplitude * std::cbrt(periods), 1e-10);
}

// A Gaussian sea-like process: 120 components in 0.05-0.15 Hz of equal variance, each at a random frequency in
// its bin and a random phase (the central limit makes it nearly Gaussian; the random frequencies keep a record
// from repeating itself, which equal spacing would after 1 / df). Rice's up-crossing rate nu0 = sqrt(m2 / m0),
// and Davenport's expected maximum over each 1200 s record against the mean of 100 records' own largest values,
// within 3.5 standard errors of that Monte Carlo mean. (For a narrow band, 0.08-0.12 Hz, the same comparison
// shows Davenport's formula 4 % high: the clumping of peaks that a Poisson stream of up-crossings ignores.)
TEST(ExpectedMaximum, DavenportMatchesMonteCarloOfAGaussianProcess) {
  const int components = 120, records = 100;
  const double f_lo = 0.05, f_hi = 0.15, duration = 1200.0, dt = 0.25, sigma = 2.0, mean = 1.0;
  const double a = sigma * std::sqrt(2.0 / components);  // each component's amplitude: variance a^2 / 2
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const size_t samples = size_t(duration / dt) + 1;
  double sum_max = 0.0, sum_max2 = 0.0, sum_estimate = 0.0, sum_rate_ratio = 0.0;
  for (int r = 0; r < records; ++r) {
    std::vector<double> x(samples, mean);
    double m0 = 0.0, m2 = 0.0;
    for (int k = 0; k < components; ++k) {
      const double f = f_lo + (f_hi - f_lo) * (k + unit(random)) / components, p = 2 * pi * unit(random);
      m0 += 0.5 * a * a;
      m2 += 0.5 * a * a * f * f;
      for (size_t i = 0; i < samples; ++i) x[i] += a * std::cos(2 * pi * f * double(i) * dt + p);
    }
    const double largest = *std::max_element(x.begin(), x.end());
    const ExpectedMaximum e = expected_maximum(x, dt, duration);
    sum_max += largest;
    sum_max2 += largest * largest;
    sum_estimate += e.expected_maximum;
    sum_rate_ratio += e.upcrossing_rate / std::sqrt(m2 / m0);
  }
  EXPECT_NEAR(sum_rate_ratio / records, 1.0, 0.01);
  const double mc = sum_max / records;
  const double standard_error = std::sqrt((sum_max2 / records - mc * mc) / (records - 1));
  std::printf("nu0 / Rice %.4f; Davenport E[max] %.4f, Monte Carlo mean max %.4f +- %.4f (standard error)\n",
              sum_rate_ratio / records, sum_estimate / records, mc, standard_error);
  EXPECT_NEAR(sum_estimate / records, mc, 3.5 * standard_error);
  EXPECT_LT(standard_error, 0.02 * (mc - mean));  // the comparison resolves 2 % of the extreme's excess
  // A sine's mean up-crossing rate is its frequency; no extreme statistics for nu0 T < 1.
  std::vector<double> sine;
  for (size_t i = 0; i < samples; ++i) sine.push_back(std::sin(2 * pi * 0.1 * double(i) * dt + 0.3));
  EXPECT_NEAR(mean_upcrossing_rate(sine, dt), 0.1, 1.0 / duration);
  EXPECT_TRUE(std::isnan(expected_maximum(sine, dt, 5.0).expected_maximum));  // nu0 T = 0.5 < 1
}

}  // namespace
}  // namespace floatdyn
