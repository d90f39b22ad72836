// The lattice power series of the Airy sums (series_kinematics.hpp) against the direct sums, component by
// component, of the same wave field: values, partial derivatives and the surface, in deep and finite depth,
// one and several headings, near the surface, at depth, near the seabed, far from the origin and at late times.
//
// Independent value: WaveField with series_kinematics = false (the sums of wave_field.hpp, themselves tested
// against closed-form Airy kinematics in test_waves.cpp). Tolerance: the series' stated 1e-13 of each sum's
// amplitude, plus the rounding of the direct sums' own phases at large |k x - w t| (~1e-16 x 1e4 rad).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <numbers>
#include <random>
#include <vector>

#include "models/common/dual.hpp"
#include "models/waves/dispersion.hpp"
#include "models/waves/wave_field.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;

// n components with periods 3.5-25 s, random amplitudes and phases, the given headings in turn.
std::vector<WaveComponent> sea(int n, double depth, const std::vector<double>& headings, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<WaveComponent> cs;
  for (int j = 0; j < n; ++j) {
    const double omega = 2.0 * pi / 25.0 + (2.0 * pi / 3.5 - 2.0 * pi / 25.0) * (j + u(rng)) / n;
    cs.push_back({0.05 + 0.3 * u(rng), omega, wave_number(omega, depth, 9.80665), 2.0 * pi * u(rng),
                  headings[j % headings.size()]});
  }
  return cs;
}

WaveField field(const std::vector<WaveComponent>& cs, double depth, bool series, bool stretching = true) {
  WaveSettings s;
  s.depth = depth;
  s.wheeler_stretching = stretching;
  s.ramp_time = 30.0;
  s.series_kinematics = series;
  return WaveField(s, cs);
}

struct Amplitudes {  // sum_j of each family's amplitude: the scale the tolerance refers to
  double eta = 0.0, u = 0.0, a = 0.0, p = 0.0, k = 0.0;
};
Amplitudes amplitudes(const std::vector<WaveComponent>& cs, double depth) {
  Amplitudes s;
  for (const WaveComponent& c : cs) {
    const double coth = std::isinf(depth) ? 1.0 : 1.0 / std::tanh(c.wave_number * depth);
    s.eta += c.amplitude;
    s.u += c.amplitude * c.omega * coth;
    s.a += c.amplitude * c.omega * c.omega * coth;
    s.p += 1025.0 * 9.80665 * c.amplitude;
    s.k = std::max(s.k, c.wave_number);
  }
  return s;
}

struct Case {
  double depth;
  std::vector<double> headings;
  bool stretching;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << "depth " << c.depth << ", " << c.headings.size() << " heading(s)" << (c.stretching ? ", Wheeler" : "");
}

class SeriesKinematicsCase : public ::testing::TestWithParam<Case> {};

// Points from 1 m above the crests to the seabed, over 2 km along and across the waves, at times to 3 h.
std::vector<Vector3> points(double depth, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double bottom = std::isinf(depth) ? 250.0 : depth;
  std::vector<Vector3> ps;
  for (int i = 0; i < 300; ++i) {
    const double z = i % 3 == 0 ? 4.0 * u(rng) : -0.5 * bottom * (1.0 + u(rng));
    ps.emplace_back(1000.0 * u(rng), 1000.0 * u(rng), z);
  }
  ps.emplace_back(0.0, 0.0, -bottom);
  ps.emplace_back(1e5, -3e4, -5.0);
  return ps;
}

TEST_P(SeriesKinematicsCase, ValuesAndSurfaceEqualTheDirectSums) {
  const Case c = GetParam();
  const auto cs = sea(200, c.depth, c.headings, 7);
  const WaveField series = field(cs, c.depth, true, c.stretching), direct = field(cs, c.depth, false, c.stretching);
  const Amplitudes s = amplitudes(cs, c.depth);
  const double tol = 2e-12;  // 1e-13 of the series, 1e-12 of the direct sums' phase rounding at 1e4 rad
  int wet = 0;
  for (double t : {0.0, 17.3, 612.9, 10800.0})
    for (const Vector3& p : points(c.depth, 11)) {
      ASSERT_NEAR(series.elevation(p.x(), p.y(), t), direct.elevation(p.x(), p.y(), t), tol * s.eta);
      const FlowSample<double> a = series.sample(p, t), b = direct.sample(p, t);
      ASSERT_EQ(a.wet, b.wet);
      if (!a.wet) continue;
      ++wet;
      for (int i = 0; i < 3; ++i) {
        ASSERT_NEAR(a.flow.velocity[i], b.flow.velocity[i], tol * s.u) << p.transpose() << " t " << t;
        ASSERT_NEAR(a.flow.acceleration[i], b.flow.acceleration[i], tol * s.a) << p.transpose() << " t " << t;
      }
      ASSERT_NEAR(a.flow.dynamic_pressure, b.flow.dynamic_pressure, tol * s.p);
    }
  EXPECT_GT(wet, 600);
}

TEST_P(SeriesKinematicsCase, PartialDerivativesEqualTheDirectSums) {
  const Case c = GetParam();
  const auto cs = sea(200, c.depth, c.headings, 3);
  const WaveField series = field(cs, c.depth, true, c.stretching), direct = field(cs, c.depth, false, c.stretching);
  const Amplitudes s = amplitudes(cs, c.depth);
  const double tol = 2e-12 * s.k;  // d/dx of a sum: k times its amplitude
  using D = Dual<3>;
  for (double t : {5.0, 1234.5})
    for (const Vector3& p : points(c.depth, 5)) {
      const Vec3<D> pd(D::variable(p.x(), 0), D::variable(p.y(), 1), D::variable(p.z(), 2));
      const FlowAt<D> a = series.flow(pd, t), b = direct.flow(pd, t);
      const D ea = series.elevation(pd[0], pd[1], t), eb = direct.elevation(pd[0], pd[1], t);
      for (int k = 0; k < 2; ++k) ASSERT_NEAR(ea.d[k], eb.d[k], tol * s.eta);
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) {
          ASSERT_NEAR(a.velocity[i].d[k], b.velocity[i].d[k], tol * s.u) << p.transpose();
          ASSERT_NEAR(a.acceleration[i].d[k], b.acceleration[i].d[k], tol * s.a) << p.transpose();
        }
        ASSERT_NEAR(a.dynamic_pressure.d[k], b.dynamic_pressure.d[k], tol * s.p);
      }
    }
}

const Case seas[] = {{std::numeric_limits<double>::infinity(), {0.0}, true},
                     {200.0, {0.3}, true},
                     {20.0, {0.0}, true},
                     {50.0, {0.0, 2.0, -1.0}, false}};
std::string sea_name(const ::testing::TestParamInfo<Case>& info) {
  static const char* const names[] = {"DeepOneHeading", "Depth200", "Shallow20", "ThreeHeadingsNoStretching"};
  return names[info.index];
}
INSTANTIATE_TEST_SUITE_P(Seas, SeriesKinematicsCase, ::testing::ValuesIn(seas), sea_name);

// The moments are formed once per node and per time: every further point near a node at that time costs only
// its Horner sums, and a return to one of the last two times reuses them.
TEST(SeriesKinematics, MomentsAreSharedAcrossPointsAndTimes) {
  const auto cs = sea(200, 200.0, {0.0}, 1);
  const WaveField series = field(cs, 200.0, true);
  for (int i = 0; i < 50; ++i) series.flow(Vector3(0.01 * i, 0.0, -3.0), 10.0);
  const SeriesKinematics& s = series.series();
  const std::size_t nodes = s.nodes(), sets = s.moment_sets();
  EXPECT_LE(nodes, 2u);  // the surface node and the flow node
  for (int i = 0; i < 50; ++i) series.flow(Vector3(0.01 * i, 0.0, -3.0), 10.05);
  series.flow(Vector3(0.0, 0.0, -3.0), 10.0);
  EXPECT_EQ(s.nodes(), nodes);
  EXPECT_EQ(s.moment_sets(), 2 * sets);
}

// A node's moments at a new time are formed only to the reach its points used at the previous time; a point
// beyond it at that time forms them again, wider, and every point keeps the stated tolerance.
TEST(SeriesKinematics, APointBeyondThePreviousReachWidensTheMoments) {
  const double depth = 200.0;
  const auto cs = sea(200, depth, {0.0}, 1);
  const WaveField series = field(cs, depth, true, false), direct = field(cs, depth, false, false);
  const Amplitudes a = amplitudes(cs, depth);
  const double r = SeriesKinematics::reach / a.k, s = std::sqrt(2.0) * r;  // the lattice of series_kinematics.hpp
  const Vector3 node(40.0 * s, 0.0, -3.0 * s), near = node + Vector3(0.05 * r, 0.0, 0.0),
                far = node + Vector3(0.68 * r, 0.0, 0.68 * r);  // |delta| 0.05 and 0.96
  const auto expect_direct = [&](const Vector3& p, double t) {
    const FlowAt<double> x = series.flow(p, t), y = direct.flow(p, t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(x.velocity[i], y.velocity[i], 2e-12 * a.u);
      EXPECT_NEAR(x.acceleration[i], y.acceleration[i], 2e-12 * a.a);
    }
    EXPECT_NEAR(x.dynamic_pressure, y.dynamic_pressure, 2e-12 * a.p);
  };
  const SeriesKinematics& sk = series.series();
  expect_direct(near, 3.0);  // the node's first time: the whole disc
  expect_direct(near, 3.1);  // formed to the previous reach, 0.05 (the least radius, 1/4)
  EXPECT_EQ(sk.widened_moment_sets(), 0u);
  expect_direct(far, 3.1);  // beyond 1/4: formed again, to 0.96
  EXPECT_EQ(sk.widened_moment_sets(), 1u);
  expect_direct(near, 3.2);  // formed to 0.96 now: both points without widening
  expect_direct(far, 3.2);
  EXPECT_EQ(sk.widened_moment_sets(), 1u);
}

TEST(SeriesKinematics, FewComponentsAndTheSwitchUseTheDirectSums) {
  EXPECT_TRUE(field(sea(7, 100.0, {0.0}, 1), 100.0, true).series().empty());
  EXPECT_FALSE(field(sea(8, 100.0, {0.0}, 1), 100.0, true).series().empty());
  EXPECT_TRUE(field(sea(200, 100.0, {0.0}, 1), 100.0, false).series().empty());
}

}  // namespace
}  // namespace floatdyn
