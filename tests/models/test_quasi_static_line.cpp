// Quasi-static mooring line (MODEL §4): force on the fairlead, its direction, its dual-number
// Jacobian against central finite differences, warm starts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tests/support/oc4_line.hpp"
#include "models/mooring/quasi_static_line.hpp"

namespace floatdyn {
namespace {

// OC4 DeepCwind line 1 (MODEL §6): anchor (418.8, 725.383, -200), fairlead (20.434, 35.393, -14).
CatenaryLine oc4_line(double friction = 0.0) {
  const double w = (113.35 - 1025.0 * std::numbers::pi * 0.0766 * 0.0766 / 4.0) * 9.80665;
  return CatenaryLine{835.5, 7.536e8, w, friction};
}
using testing::oc4_anchor;
using testing::oc4_fairlead;

TEST(QuasiStaticLine, KeepsItsDescription) {
  const QuasiStaticLine line("line 1", oc4_line(0.5), oc4_anchor);
  EXPECT_EQ(line.name(), "line 1");
  EXPECT_EQ(line.line().seabed_friction, 0.5);
  EXPECT_EQ(line.anchor(), oc4_anchor);
}

TEST(QuasiStaticLine, ForcePullsTowardsTheAnchorAndDown) {
  const QuasiStaticLine line("line 1", oc4_line(), oc4_anchor);
  const Vector3 force = line.fairlead_force(oc4_fairlead);
  const CatenarySolution s = line.solve(oc4_fairlead);
  Vector3 to_anchor = oc4_anchor - oc4_fairlead;
  to_anchor.z() = 0.0;
  EXPECT_NEAR(std::hypot(to_anchor.x(), to_anchor.y()), 796.732, 1e-3);  // the span of MODEL §7
  to_anchor.normalize();
  const Vector3 horizontal(force.x(), force.y(), 0.0);
  EXPECT_NEAR(horizontal.dot(to_anchor), s.fairlead_h, 1e-9 * s.fairlead_h);
  EXPECT_NEAR(horizontal.cross(to_anchor).norm(), 0.0, 1e-9 * s.fairlead_h);
  EXPECT_NEAR(force.z(), -s.fairlead_v, 1e-9 * s.fairlead_v);
  EXPECT_LT(force.z(), 0.0);
  EXPECT_NEAR(s.fairlead_h, 900.6e3, 0.002 * 900.6e3);  // MODEL §7
}

// dF/dr from Dual<3> against central differences of the double force, for fairleads in every
// regime: resting chain, friction, lifted anchor, a short vertical tendon, nearly slack.
TEST(QuasiStaticLine, DualJacobianMatchesFiniteDifferences) {
  struct Case {
    std::string name;
    CatenaryLine line;
    Vector3 fairlead;
  };
  const CatenaryLine tendon{184.0, 7.536e8, oc4_line().weight, 0.0};
  const std::vector<Case> cases = {
      {"oc4", oc4_line(), oc4_fairlead},
      {"oc4_surge_10m", oc4_line(), oc4_fairlead + Vector3(10.0, 0.0, 0.0)},
      {"friction", oc4_line(1.0), oc4_fairlead + Vector3(-30.0, -40.0, 2.0)},
      {"lifted_anchor", oc4_line(), oc4_fairlead + Vector3(-10.0, -16.0, 0.0)},
      {"tendon_offset", tendon, oc4_anchor + Vector3(3.0, -4.0, 186.0)},
      {"nearly_slack", oc4_line(), oc4_anchor + Vector3(-(835.5 - 186.0 + 2.0), 0.0, 186.0)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const QuasiStaticLine line("line", c.line, oc4_anchor);
    Vec3<Dual<3>> r;
    for (int k = 0; k < 3; ++k) r[k] = Dual<3>::variable(c.fairlead[k], k);
    const Vec3<Dual<3>> force = line.fairlead_force(r);
    const Vector3 value = line.fairlead_force(c.fairlead);
    Matrix3 analytic, fd;
    const double step = 1e-3;
    for (int j = 0; j < 3; ++j) {
      Vector3 plus = c.fairlead, minus = c.fairlead;
      plus[j] += step;
      minus[j] -= step;
      fd.col(j) = (line.fairlead_force(plus) - line.fairlead_force(minus)) / (2 * step);
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(force[i].v, value[i], 1e-12 * value.norm());
      for (int j = 0; j < 3; ++j) analytic(i, j) = force[i].d[j];
    }
    const double scale = analytic.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(analytic(i, j), fd(i, j), 1e-6 * scale) << i << "," << j;
  }
}

// A vertical tendon right above its anchor: no horizontal force, and a lateral stiffness equal to
// 1 / compliance, where x = H [ln(V / V_a) / w + L / EA] for small offsets (the integral of
// dx/ds = H / V(s) + H / EA along the line, V(s) = V_a + w s).
TEST(QuasiStaticLine, VerticalTendonHasPendulumStiffness) {
  const CatenaryLine tendon{184.0, 7.536e8, oc4_line().weight, 0.0};
  const QuasiStaticLine line("tendon", tendon, oc4_anchor);
  const Vector3 above = oc4_anchor + Vector3(0.0, 0.0, 186.0);
  Vec3<Dual<3>> r;
  for (int k = 0; k < 3; ++k) r[k] = Dual<3>::variable(above[k], k);
  const Vec3<Dual<3>> force = line.fairlead_force(r);
  const double w = tendon.weight, l = tendon.length, ea = tendon.axial_stiffness;
  const double v = ea * (186.0 - l) / l + w * l / 2;  // z = L + (V L - w L^2 / 2) / EA
  EXPECT_EQ(force[0].v, 0.0);
  EXPECT_EQ(force[1].v, 0.0);
  EXPECT_NEAR(force[2].v, -v, 1e-12 * v);
  const double stiffness = 1.0 / (std::log(v / (v - w * l)) / w + l / ea);
  EXPECT_NEAR(force[0].d[0], -stiffness, 1e-9 * stiffness);
  EXPECT_NEAR(force[1].d[1], -stiffness, 1e-9 * stiffness);
  EXPECT_NEAR(force[0].d[1], 0.0, 1e-12 * stiffness);
  EXPECT_NEAR(force[2].d[2], -ea / l, 1e-9 * ea / l);  // axial stiffness of the taut line
}

TEST(QuasiStaticLine, WarmStartConvergesInOneToThreeIterations) {
  const QuasiStaticLine line("line 1", oc4_line(0.6), oc4_anchor);
  line.solve(oc4_fairlead);
  for (int k = 1; k <= 50; ++k) {
    const double t = 0.2 * k;
    const Vector3 r = oc4_fairlead + Vector3(3.0 * std::sin(t), 1.0 * std::sin(0.7 * t), 0.5 * std::cos(t));
    const CatenarySolution s = line.solve(r);
    EXPECT_GE(s.iterations, 1) << k;
    EXPECT_LE(s.iterations, 3) << k;
  }
}

TEST(QuasiStaticLine, ErrorsNameTheLine) {
  CatenaryLine bad = oc4_line();
  bad.weight = -1.0;
  EXPECT_THROW(QuasiStaticLine("bad", bad, oc4_anchor), CatenaryError);
  const QuasiStaticLine line("line 2", oc4_line(), oc4_anchor);
  try {
    line.solve(oc4_anchor + Vector3(-1000.0, 0.0, 186.0));
    FAIL() << "a fairlead out of reach must throw";
  } catch (const CatenaryError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("line 2"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot reach"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

// A fairlead moved towards its anchor past the slack limit: the excess chain piles on the seabed, H = 0 and
// V = w h_s with h_s the stretched hanging length (z = h_s + w h_s^2 / (2 EA)), continuous with the just-slack
// state; solve_catenary itself still refuses it (an input error at rest).
TEST(QuasiStaticLine, ExcessLengthPilesOnTheSeabed) {
  const CatenaryLine line = oc4_line();
  const QuasiStaticLine q("line 1", line, oc4_anchor);
  const double height = 186.0;
  const double hs = 2 * height / (1 + std::sqrt(1 + 2 * line.weight * height / line.axial_stiffness));
  const double slack_span = line.length - hs;
  const Vector3 towards = Vector3(oc4_anchor.x(), oc4_anchor.y(), 0).normalized();
  const auto fairlead_at = [&](double span) {
    return Vector3(oc4_anchor.x() - span * towards.x(), oc4_anchor.y() - span * towards.y(), oc4_anchor.z() + height);
  };
  const CatenarySolution piled = q.solve(fairlead_at(0.8 * slack_span));
  EXPECT_EQ(piled.fairlead_h, 0.0);
  EXPECT_NEAR(piled.fairlead_v, line.weight * hs, 1e-9 * line.weight * hs);
  EXPECT_NEAR(piled.seabed_length, line.length - hs, 1e-9 * line.length);
  const CatenarySolution just = q.solve(fairlead_at(slack_span * (1 + 1e-9)));
  EXPECT_NEAR(just.fairlead_v, piled.fairlead_v, 1e-6 * piled.fairlead_v);
  EXPECT_LT(just.fairlead_h, 1e-3 * piled.fairlead_v);
  EXPECT_THROW(solve_catenary(line, 0.8 * slack_span, height), CatenaryError);
}

}  // namespace
}  // namespace floatdyn
