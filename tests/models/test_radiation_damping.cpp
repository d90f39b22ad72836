// Band-averaged radiation damping (MODEL Eq. 12-13).
//
// Independent values: hand integrals of piecewise-linear tables; for a table sampled from a smooth
// B(f), the exact integral of B with the linear-interpolation error bound h^2 max|B''| / 8.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "models/hydro/radiation_damping.hpp"

namespace floatdyn {

TEST(RadiationDamping, LinearTableIsAveragedExactly) {
  // B = 2 + 3 f on any points: the average over [f1, f2] is B at the band centre.
  const std::vector<double> f = {0.1, 0.25, 0.3, 0.7, 1.0};
  std::vector<double> b;
  for (double x : f) b.push_back(2.0 + 3.0 * x);
  EXPECT_NEAR(band_average(f, b, 0.33, 0.625), 2.0 + 3.0 * 0.4775, 1e-14);
  EXPECT_NEAR(band_average(f, b, 0.1, 1.0), 2.0 + 3.0 * 0.55, 1e-14);
  EXPECT_NEAR(band_average(f, b, 0.26, 0.27), 2.0 + 3.0 * 0.265, 1e-14);  // inside one interval
}

TEST(RadiationDamping, PiecewiseTableByHand) {
  // A hat: 0 at 0.2, 10 at 0.4, 0 at 0.6 (kg/s). Band [0.3, 0.5]: two trapezoids (5 + 10) / 2 * 0.1 each.
  const std::vector<double> f = {0.2, 0.4, 0.6}, b = {0.0, 10.0, 0.0};
  EXPECT_NEAR(band_average(f, b, 0.3, 0.5), 2.0 * 0.75 / 0.2, 1e-14);
  // Band [0.2, 0.6]: the whole hat, area 2, over 0.4.
  EXPECT_NEAR(band_average(f, b, 0.2, 0.6), 5.0, 1e-14);
  // Band [0.45, 0.6]: B from 7.5 to 0, a triangle of area 0.5625.
  EXPECT_NEAR(band_average(f, b, 0.45, 0.6), 3.75, 1e-14);
}

TEST(RadiationDamping, SmoothDampingWithinTheTrapezoidBound) {
  // B(f) = 40 f^2 exp(-f / 0.3): its integral is analytic, B'' <= 80 in magnitude on [0, 2].
  const auto B = [](double x) { return 40.0 * x * x * std::exp(-x / 0.3); };
  const auto primitive = [](double x) {  // integral of 40 x^2 e^{-x/c} = -40 c e^{-x/c} (x^2 + 2 c x + 2 c^2)
    const double c = 0.3;
    return -40.0 * c * std::exp(-x / c) * (x * x + 2.0 * c * x + 2.0 * c * c);
  };
  const double h = 0.01;
  std::vector<double> f, b;
  for (int i = 0; i <= 200; ++i) {
    f.push_back(i * h);
    b.push_back(B(i * h));
  }
  const double f1 = 0.333, f2 = 0.625;
  const double exact = (primitive(f2) - primitive(f1)) / (f2 - f1);
  EXPECT_NEAR(band_average(f, b, f1, f2), exact, h * h * 80.0 / 8.0);
}

TEST(RadiationDamping, RejectsBadBands) {
  const std::vector<double> f = {0.2, 0.4, 0.6}, b = {1.0, 2.0, 3.0};
  EXPECT_THROW(band_average(f, b, 0.1, 0.5), std::invalid_argument);
  EXPECT_THROW(band_average(f, b, 0.3, 0.7), std::invalid_argument);
  EXPECT_THROW(band_average(f, b, 0.5, 0.5), std::invalid_argument);
  EXPECT_THROW(band_average(f, b, 0.5, 0.3), std::invalid_argument);
  EXPECT_THROW(band_average({0.2, 0.2}, {1.0, 1.0}, 0.2, 0.2), std::invalid_argument);
  EXPECT_THROW(band_average({0.2}, {1.0}, 0.2, 0.3), std::invalid_argument);
  EXPECT_THROW(band_average(f, {1.0, 2.0}, 0.3, 0.4), std::invalid_argument);
}

}  // namespace floatdyn
