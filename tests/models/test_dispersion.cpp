// Linear dispersion w^2 = g k tanh(k h): the figures of MODEL §7 and the residual over a sweep of kh.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "models/waves/dispersion.hpp"

namespace floatdyn {
namespace {

constexpr double g = 9.80665;

double omega_of_period(double period) { return 2.0 * std::numbers::pi / period; }

}  // namespace

// MODEL §7 quotes k to six decimals; half a unit of the last digit is the tolerance.
TEST(Dispersion, ModelFigures) {
  constexpr double half_digit = 0.5e-6;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(wave_number(omega_of_period(10.0), inf, g), 0.040257, half_digit);
  EXPECT_NEAR(wave_number(omega_of_period(10.0), 20.0, g), 0.051837, half_digit);
  EXPECT_NEAR(wave_number(omega_of_period(10.0), 5.0, g), 0.092853, half_digit);
  EXPECT_NEAR(wave_number(omega_of_period(3.0), 2.0, g), 0.555872, half_digit);
  EXPECT_NEAR(wave_number(omega_of_period(8.0), 10.0, g), 0.088641, half_digit);  // Morison example
}

TEST(Dispersion, DeepWaterConventions) {
  const double w = omega_of_period(10.0);
  const double k_deep = w * w / g;
  EXPECT_EQ(wave_number(w, 0.0, g), k_deep);
  EXPECT_EQ(wave_number(w, -3.0, g), k_deep);
  EXPECT_EQ(wave_number(w, std::numeric_limits<double>::infinity(), g), k_deep);
  EXPECT_EQ(wave_number(-w, 20.0, g), wave_number(w, 20.0, g));
  EXPECT_EQ(wave_number(0.0, 20.0, g), 0.0);
  EXPECT_TRUE(std::isnan(wave_number(w, std::numeric_limits<double>::quiet_NaN(), g)));
}

// For kh from 1e-4 to 1e3: w from the exact relation at a known k, then k recovered from w.
TEST(Dispersion, MachinePrecisionOverKhSweep) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  constexpr double depth = 7.0;
  constexpr int points = 301;
  double worst_residual = 0.0;
  double worst_k_error = 0.0;
  for (int i = 0; i < points; ++i) {
    const double kh = std::pow(10.0, -4.0 + 7.0 * i / (points - 1));
    const double k_true = kh / depth;
    const double w = std::sqrt(g * k_true * std::tanh(kh));
    const double k = wave_number(w, depth, g);
    const double residual = std::abs(w * w - g * k * std::tanh(k * depth)) / (w * w);
    worst_residual = std::max(worst_residual, residual);
    worst_k_error = std::max(worst_k_error, std::abs(k - k_true) / k_true);
  }
  EXPECT_LE(worst_residual, 4.0 * eps);
  EXPECT_LE(worst_k_error, 8.0 * eps);
  RecordProperty("worst_residual_over_eps", std::to_string(worst_residual / eps));
  RecordProperty("worst_k_error_over_eps", std::to_string(worst_k_error / eps));
}

// Shallow-water limit k -> w / sqrt(g h) for kh -> 0 (relative correction (kh)^2 / 6).
TEST(Dispersion, ShallowWaterLimit) {
  const double depth = 1.0;
  const double w = 1e-3 * std::sqrt(g / depth);
  const double k = wave_number(w, depth, g);
  const double k_shallow = w / std::sqrt(g * depth);
  EXPECT_NEAR(k / k_shallow - 1.0, (k * depth) * (k * depth) / 6.0, 1e-12);
}

}  // namespace floatdyn
