#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "integrators/acceleration_predictor.hpp"

namespace floatdyn {
namespace {

constexpr double pi = 3.14159265358979323846;

Eigen::VectorXd scalar(double value) { return Eigen::VectorXd::Constant(1, value); }

// Feeds the predictor accepted steps of the given lengths along a(t), starting at t = 0; returns the time
// of the last step's end (the next step's start).
double feed(AccelerationPredictor& p, const std::function<double(double)>& a, const std::vector<double>& steps) {
  double t = 0.0;
  const Eigen::VectorXd q = scalar(0.0);
  for (double h : steps) {
    p.accept(scalar(a(t)), scalar(a(t + h)), q, h, 0.25);
    t += h;
  }
  return t;
}

// Lagrange extrapolation of order k through k + 1 past accelerations is exact for a polynomial of degree k,
// also with unequal steps (after a halving), and not for degree k + 1.
TEST(AccelerationPredictor, OrderKIsExactForPolynomialsOfDegreeK) {
  const std::vector<double> steps{0.3, 0.1, 0.05, 0.2};
  const double h = 0.15;
  for (int k = 0; k <= AccelerationPredictor::max_order; ++k) {
    for (int d : {k, k + 1}) {
      const auto a = [d](double t) { return std::pow(1.0 + 2.0 * t, d); };
      AccelerationPredictor p;
      const double t0 = feed(p, a, steps);
      ASSERT_GE(p.available_order(), k);
      Eigen::VectorXd a1;
      p.extrapolate(k, scalar(a(t0)), h, a1);
      const double exact = a(t0 + h);
      if (d == k)
        EXPECT_NEAR(a1[0], exact, 1e-12 * exact) << "order " << k << ", degree " << d;
      else
        EXPECT_GT(std::abs(a1[0] - exact), 1e-3 * exact) << "order " << k << ", degree " << d;
    }
  }
}

// A smooth motion (omega h = 0.06) is predicted best by the highest order: after a few steps it is chosen.
TEST(AccelerationPredictor, ChoosesTheHighestOrderForAResolvedMotion) {
  AccelerationPredictor p;
  feed(p, [](double t) { return std::cos(2.0 * pi * t); }, std::vector<double>(20, 0.01));
  EXPECT_EQ(p.order(), AccelerationPredictor::max_order);
}

// A mode at the Nyquist frequency of the step (samples +1, -1, +1, ...) is amplified by extrapolation:
// the order-k guess errs by 2^(k+1), so a1 = a0 (error 2) is chosen.
TEST(AccelerationPredictor, ChoosesOrderZeroForAnUnresolvedMode) {
  AccelerationPredictor p;
  const double h = 0.01;
  feed(p, [h](double t) { return std::cos(pi * t / h); }, std::vector<double>(20, h));
  EXPECT_EQ(p.order(), 0);
}

// The chosen order never exceeds the limit, and the history restarts at reset().
TEST(AccelerationPredictor, KeepsToItsLimitAndForgetsAtReset) {
  AccelerationPredictor linear(1);
  feed(linear, [](double t) { return std::cos(t); }, std::vector<double>(20, 0.01));
  EXPECT_EQ(linear.order(), 1);
  EXPECT_EQ(linear.available_order(), 1);
  linear.reset();
  EXPECT_EQ(linear.available_order(), 0);
  EXPECT_EQ(linear.order(), 0);
  Eigen::VectorXd a1;
  linear.predict(scalar(2.5), 0.01, a1);
  EXPECT_EQ(a1[0], 2.5);
  EXPECT_THROW(linear.extrapolate(1, scalar(2.5), 0.01, a1), std::invalid_argument);
  EXPECT_THROW(AccelerationPredictor(4), std::invalid_argument);
}

}  // namespace
}  // namespace floatdyn
