#include "models/waves/dispersion.hpp"

#include <cmath>
#include <numbers>
#include <limits>

namespace floatdyn {
namespace {

// Guo's explicit approximation (J. Guo, Coastal Engineering 45, 2002), relative error below 0.75 %:
// k h = x0 (1 - exp(-x0^(5/4)))^(-2/5), x0 = w^2 h / g (the deep-water k times h), dimensionless.
double guo_kh(double x0) {
  return x0 * std::pow(-std::expm1(-std::pow(x0, 1.25)), -0.4);
}

// Newton's method on f(y) = y tanh(y) - x0 for y = k h, f'(y) = tanh(y) + y (1 - tanh^2(y)).
double newton_kh(double x0, double y) {
  constexpr double tolerance = 4.0 * std::numeric_limits<double>::epsilon();
  constexpr int max_iterations = 50;
  for (int i = 0; i < max_iterations; ++i) {
    const double t = std::tanh(y);
    const double step = (y * t - x0) / (t + y * (1.0 - t * t));
    y -= step;
    if (std::abs(step) <= tolerance * y) break;
  }
  return y;
}

}  // namespace

double wave_number(double omega, double depth, double g) {
  if (std::isnan(depth)) return std::numeric_limits<double>::quiet_NaN();
  const double k_deep = omega * omega / g;  // 1/m
  if (depth <= 0.0 || std::isinf(depth) || k_deep == 0.0) return k_deep;
  const double x0 = k_deep * depth;
  return newton_kh(x0, guo_kh(x0)) / depth;
}

double breaking_height(double period, double depth, double g) {
  const double k = wave_number(2.0 * std::numbers::pi / period, depth, g);
  const double length = 2.0 * std::numbers::pi / k;
  return 0.142 * length * std::tanh(k * depth);
}

}  // namespace floatdyn
