// Elastic catenary (MODEL §7): published OC4 figures, independent quadrature of the line's equilibrium
// equations, rigid-catenary closed forms, finite-difference sensitivities and the error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "models/mooring/catenary.hpp"

namespace floatdyn {
namespace {

constexpr double g = 9.80665;  // m/s^2

// OC4 DeepCwind chain (MODEL §6, Robertson et al. 2014): weight in water from the mass in air minus
// the displaced seawater, w = (113.35 - 1025 pi 0.0766^2 / 4) g, N/m.
CatenaryLine oc4_line(double friction = 0.0) {
  const double w = (113.35 - 1025.0 * std::numbers::pi * 0.0766 * 0.0766 / 4.0) * g;
  return CatenaryLine{835.5, 7.536e8, w, friction};
}
constexpr double oc4_span = 796.732;
constexpr double oc4_height = 186.0;

// MODEL §7 profile equations, written exactly as printed there.
Eigen::Vector2d model_profile(const CatenaryLine& c, double h, double v) {
  const double w = c.weight, l = c.length, ea = c.axial_stiffness, cb = c.seabed_friction;
  const double va = v - w * l;
  if (va > 0.0) {
    const double x = h / w * (std::asinh(v / h) - std::asinh(va / h)) + h * l / ea;
    const double z = h / w * (std::sqrt(1 + (v / h) * (v / h)) - std::sqrt(1 + (va / h) * (va / h))) +
                     (v * l - w * l * l / 2) / ea;
    return {x, z};
  }
  const double lb = l - v / w;
  double x = lb + h / w * std::asinh(v / h) + h * l / ea;
  if (cb > 0.0) x += cb * w / (2 * ea) * (-lb * lb + (lb - h / (cb * w)) * std::max(lb - h / (cb * w), 0.0));
  const double z = h / w * (std::sqrt(1 + (v / h) * (v / h)) - 1) + v * v / (2 * ea * w);
  return {x, z};
}

// Composite Simpson rule of f over [a, b] with n (even) intervals.
template <class F>
Eigen::Vector2d simpson(F f, double a, double b, int n) {
  const double step = (b - a) / n;
  Eigen::Vector2d sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(a + i * step);
  return sum * step / 3.0;
}

// Fairlead position from the line's own equilibrium, independent of the closed forms: along the
// unstretched arc length s from the anchor, each element stretches by T/EA and points along the
// tension. Seabed part (0 <= s <= L_B): T(s) = max(H - CB w (L_B - s), 0), dx/ds = 1 + T/EA.
// Suspended part: V(s) = V - w (L - s), T = sqrt(H^2 + V(s)^2), d(x, z)/ds = (H, V(s)) / T (1 + T/EA).
// The suspended part is integrated in u = asinh(V(s)/H) (ds = H cosh(u) du / w), which stays smooth
// however small H is: d(x, z)/du = H/w (1, sinh u) (1 + H cosh(u) / EA).
Eigen::Vector2d integrated_profile(const CatenaryLine& c, double h, double v) {
  const double w = c.weight, l = c.length, ea = c.axial_stiffness;
  EXPECT_GT(h, 0.0);
  const double lb = std::max(l - v / w, 0.0);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  if (lb > 0.0) {
    const auto seabed = [&](double s) {
      return Eigen::Vector2d(1.0 + std::max(h - c.seabed_friction * w * (lb - s), 0.0) / ea, 0.0);
    };
    // Tension is linear on each side of the point where friction has taken up all of H.
    const double kink = c.seabed_friction > 0.0 ? std::clamp(lb - h / (c.seabed_friction * w), 0.0, lb) : 0.0;
    p += simpson(seabed, 0.0, kink, 2) + simpson(seabed, kink, lb, 2);
  }
  const auto suspended = [&](double u) {
    const double dx_du = h / w * (1.0 + h * std::cosh(u) / ea);
    return Eigen::Vector2d(dx_du, dx_du * std::sinh(u));
  };
  const double v_bottom = lb > 0.0 ? 0.0 : v - w * l;
  return p + simpson(suspended, std::asinh(v_bottom / h), std::asinh(v / h), 200000);
}

struct Case {
  std::string name;
  CatenaryLine line;
  double span, height;
};

// One geometry in every regime: touching, friction taking part or all of H, anchor lifted, nearly
// vertical, nearly slack.
std::vector<Case> regime_cases() {
  const CatenaryLine oc4 = oc4_line();
  return {
      {"touching", oc4, oc4_span, oc4_height},
      {"friction_partial", oc4_line(1.0), oc4_span, oc4_height},
      {"friction_all", oc4_line(1.0), 700.0, oc4_height},
      {"suspended", oc4, 815.0, oc4_height},
      {"nearly_vertical", CatenaryLine{184.0, 7.536e8, oc4.weight, 0.0}, 5.0, 186.0},
      {"nearly_slack", oc4, 835.5 - 186.0 + 2.0, oc4_height},
      // CB w L_B = 1.4 H: friction takes all of H, close to the point where it stops doing so.
      {"friction_all_near_switch", oc4_line(5.0), oc4_span, oc4_height},
  };
}

TEST(Catenary, Oc4LineMatchesPublishedFigures) {
  const CatenarySolution s = solve_catenary(oc4_line(), oc4_span, oc4_height);
  EXPECT_NEAR(s.fairlead_h, 900.6e3, 0.002 * 900.6e3);
  EXPECT_NEAR(s.fairlead_v, 628.9e3, 0.002 * 628.9e3);
  EXPECT_NEAR(std::hypot(s.fairlead_h, s.fairlead_v), 1098.5e3, 0.002 * 1098.5e3);
  EXPECT_NEAR(s.seabed_length, 245.1, 0.2);
  EXPECT_DOUBLE_EQ(s.anchor_h, s.fairlead_h);  // no friction
  EXPECT_EQ(s.anchor_v, 0.0);
  EXPECT_LE(s.iterations, 10);
}

TEST(Catenary, SolutionsReproduceTheGeometryInEveryRegime) {
  for (const Case& c : regime_cases()) {
    SCOPED_TRACE(c.name);
    const CatenarySolution s = solve_catenary(c.line, c.span, c.height);
    const Eigen::Vector2d model = model_profile(c.line, s.fairlead_h, s.fairlead_v);
    EXPECT_NEAR(model[0], c.span, 1e-9 * c.line.length);
    EXPECT_NEAR(model[1], c.height, 1e-9 * c.line.length);
    const Eigen::Vector2d integrated = integrated_profile(c.line, s.fairlead_h, s.fairlead_v);
    EXPECT_NEAR(integrated[0], c.span, 1e-9 * c.line.length);
    EXPECT_NEAR(integrated[1], c.height, 1e-9 * c.line.length);
  }
}

TEST(Catenary, RegimesAreThoseIntended) {
  const std::vector<Case> cases = regime_cases();
  const CatenarySolution suspended = solve_catenary(cases[3].line, cases[3].span, cases[3].height);
  EXPECT_GT(suspended.anchor_v, 0.0);
  EXPECT_EQ(suspended.seabed_length, 0.0);
  EXPECT_DOUBLE_EQ(suspended.anchor_v, suspended.fairlead_v - cases[3].line.weight * cases[3].line.length);
  const CatenarySolution vertical = solve_catenary(cases[4].line, cases[4].span, cases[4].height);
  EXPECT_GT(vertical.anchor_v, 0.0);
  EXPECT_LT(vertical.fairlead_h / vertical.fairlead_v, 1.1 * cases[4].span / cases[4].height);
  const CatenarySolution slack = solve_catenary(cases[5].line, cases[5].span, cases[5].height);
  EXPECT_GT(slack.seabed_length, 600.0);
  EXPECT_LT(slack.fairlead_h, 0.01 * slack.fairlead_v);
  const CatenarySolution near_switch = solve_catenary(cases[6].line, cases[6].span, cases[6].height);
  const CatenaryLine& sticky = cases[6].line;
  const double friction_capacity = sticky.seabed_friction * sticky.weight * near_switch.seabed_length;
  EXPECT_GT(friction_capacity, near_switch.fairlead_h);
  EXPECT_LT(friction_capacity, 2.0 * near_switch.fairlead_h);
}

// Rigid catenary touching the seabed, parameter a = H/w: the suspended length l_s = sqrt(z^2 + 2 a z)
// and the span x = L - l_s + a acosh(1 + z/a), so V = w l_s.
TEST(Catenary, InextensibleTouchingLineMatchesRigidCatenary) {
  CatenaryLine line = oc4_line();
  line.axial_stiffness = 1e22;
  for (const double a : {10.0, 300.0, 1000.0}) {
    SCOPED_TRACE(a);
    const double z = 186.0;
    const double suspended = std::sqrt(z * z + 2 * a * z);
    const double x = line.length - suspended + a * std::acosh(1 + z / a);
    const CatenarySolution s = solve_catenary(line, x, z);
    EXPECT_NEAR(s.fairlead_h, line.weight * a, 1e-7 * line.weight * line.length);
    EXPECT_NEAR(s.fairlead_v, line.weight * suspended, 1e-7 * line.weight * line.length);
    EXPECT_NEAR(s.seabed_length, line.length - suspended, 1e-7 * line.length);
  }
}

// Rigid catenary between two points at span x and height z (anchor lifted), parameter a = H/w:
// sqrt(L^2 - z^2) = 2 a sinh(x / (2a)), and the vertical components at the ends satisfy
// V_top - V_bottom = w L and V_top + V_bottom = w z coth(x / (2a)).
TEST(Catenary, InextensibleSuspendedLineMatchesRigidCatenary) {
  CatenaryLine line = oc4_line();
  line.axial_stiffness = 1e22;
  const double z = 186.0, x = 780.0;
  for (const double a : {2500.0, 6000.0}) {
    SCOPED_TRACE(a);
    line.length = std::sqrt(z * z + std::pow(2 * a * std::sinh(x / (2 * a)), 2));
    const double v_top = 0.5 * line.weight * (line.length + z / std::tanh(x / (2 * a)));
    ASSERT_GT(v_top - line.weight * line.length, 0.0);  // the anchor is lifted
    const CatenarySolution s = solve_catenary(line, x, z);
    EXPECT_NEAR(s.fairlead_h, line.weight * a, 1e-7 * line.weight * line.length);
    EXPECT_NEAR(s.fairlead_v, v_top, 1e-7 * line.weight * line.length);
    EXPECT_NEAR(s.anchor_v, v_top - line.weight * line.length, 1e-7 * line.weight * line.length);
    EXPECT_EQ(s.seabed_length, 0.0);
  }
}

// With H = 0 the line hangs vertically over h_s, stretched by its own weight:
// z = h_s + w h_s^2 / (2 EA), V = w h_s; the remaining L - h_s lies on the seabed, so x = L - h_s.
TEST(Catenary, SlackLineHangsVerticallyWithElasticStretch) {
  const CatenaryLine line = oc4_line(0.5);
  const double z = oc4_height;
  const double ea = line.axial_stiffness, w = line.weight;
  const double hanging = std::expm1(0.5 * std::log1p(2 * w * z / ea)) * ea / w;
  ASSERT_GT(z - hanging, 1e-3);  // the stretch is resolved by the test
  const CatenarySolution s = solve_catenary(line, line.length - hanging, z);
  EXPECT_EQ(s.fairlead_h, 0.0);
  EXPECT_NEAR(s.fairlead_v, w * hanging, 1e-9 * w * line.length);
  EXPECT_NEAR(s.seabed_length, line.length - hanging, 1e-9 * line.length);
  EXPECT_EQ(s.anchor_h, 0.0);

  // Slightly less slack: small H, V continuous with the hanging line.
  const CatenarySolution near = solve_catenary(line, line.length - hanging + 1e-3, z);
  EXPECT_GT(near.fairlead_h, 0.0);
  EXPECT_LT(near.fairlead_h, 1e-3 * w * line.length);
  EXPECT_NEAR(near.fairlead_v, w * hanging, 1e-4 * w * hanging);
}

// Span -> 0 with a line just long enough to hang from the fairlead to the anchor (L = h_s + x: H = 0),
// and a line shorter by d = 1e-4 m: H is tiny but positive, V is the weight of the hanging part.
TEST(Catenary, SlackLineAboveTheAnchorAsSpanVanishes) {
  const CatenaryLine base = oc4_line();
  const double z = 100.0, ea = base.axial_stiffness, w = base.weight;
  const double hanging = std::expm1(0.5 * std::log1p(2 * w * z / ea)) * ea / w;
  for (const double x : {1.0, 1e-2, 0.0}) {
    SCOPED_TRACE(x);
    CatenaryLine line = base;
    line.length = hanging + x;
    const CatenarySolution exact = solve_catenary(line, x, z);
    EXPECT_EQ(exact.fairlead_h, 0.0);
    EXPECT_NEAR(exact.fairlead_v, w * hanging, 1e-9 * w * hanging);
    if (x == 0.0) continue;
    const double d = 1e-4;
    line.length = hanging + x - d;
    const CatenarySolution s = solve_catenary(line, x, z);
    EXPECT_GT(s.fairlead_h, 0.0);
    EXPECT_LT(s.fairlead_h, w * d);
    EXPECT_NEAR(s.fairlead_v, w * hanging, 1e-6 * w * hanging);
    const Eigen::Vector2d integrated = integrated_profile(line, s.fairlead_h, s.fairlead_v);
    EXPECT_NEAR(integrated[0], x, 1e-9 * line.length);
    EXPECT_NEAR(integrated[1], z, 1e-9 * line.length);
  }
}

// A vertical line clear of the seabed (L < z): H = 0 and z = L + (V L - w L^2 / 2) / EA; for a small
// span, x = H [ln(V / V_a) / w + L / EA] to first order in H (the integral of dx/ds = H/V(s) + H/EA).
TEST(Catenary, NearlyVerticalLineIsSuspended) {
  const CatenaryLine line{184.0, 7.536e8, oc4_line().weight, 0.0};
  const double z = 186.0, w = line.weight, l = line.length, ea = line.axial_stiffness;
  const double v_vertical = ea * (z - l) / l + w * l / 2;
  const CatenarySolution vertical = solve_catenary(line, 0.0, z);
  EXPECT_EQ(vertical.fairlead_h, 0.0);
  EXPECT_NEAR(vertical.fairlead_v, v_vertical, 1e-12 * v_vertical);
  EXPECT_NEAR(vertical.anchor_v, v_vertical - w * l, 1e-12 * v_vertical);
  EXPECT_EQ(vertical.seabed_length, 0.0);

  const double x = 1e-3;
  const CatenarySolution s = solve_catenary(line, x, z);
  const double compliance = std::log(v_vertical / (v_vertical - w * l)) / w + l / ea;
  EXPECT_NEAR(s.fairlead_h, x / compliance, 1e-6 * x / compliance);
  // The offset lengthens the chord by sqrt(x^2 + z^2) - z, against the axial stiffness EA / L; the
  // sag neglected by that estimate changes V by O(H^2 / V), here 2e-4 N.
  const double v_offset = v_vertical + ea / l * (std::hypot(x, z) - z);
  EXPECT_NEAR(s.fairlead_v, v_offset, 4.0 * s.fairlead_h * s.fairlead_h / v_vertical);
}

// At V = w L the touchdown point reaches the anchor: both profiles give the same (x, z), and H, V
// pass smoothly from the touching side (shorter span) to the suspended side.
TEST(Catenary, TransitionBetweenTouchingAndSuspendedIsContinuous) {
  const CatenaryLine line = oc4_line();
  const double h0 = 1.5e6, v0 = line.weight * line.length;
  const Eigen::Vector2d p0 = model_profile(line, h0, v0);
  const CatenarySolution at = solve_catenary(line, p0[0], p0[1]);
  EXPECT_NEAR(at.fairlead_h, h0, 1e-8 * h0);
  EXPECT_NEAR(at.fairlead_v, v0, 1e-8 * v0);

  const double dx = 1e-2;
  const CatenarySolution before = solve_catenary(line, p0[0] - dx, p0[1]);
  const CatenarySolution after = solve_catenary(line, p0[0] + dx, p0[1]);
  EXPECT_GT(before.seabed_length, 0.0);
  EXPECT_EQ(before.anchor_v, 0.0);
  EXPECT_EQ(after.seabed_length, 0.0);
  EXPECT_GT(after.anchor_v, 0.0);
  // The one-sided slopes agree (C1 across the transition) to the curvature term O(dx).
  const double slope_before = (at.fairlead_h - before.fairlead_h) / dx;
  const double slope_after = (after.fairlead_h - at.fairlead_h) / dx;
  EXPECT_NEAR(slope_before, slope_after, 1e-3 * std::abs(slope_after));
  const double v_slope_before = (at.fairlead_v - before.fairlead_v) / dx;
  const double v_slope_after = (after.fairlead_v - at.fairlead_v) / dx;
  EXPECT_NEAR(v_slope_before, v_slope_after, 1e-3 * std::abs(v_slope_after));
}

TEST(Catenary, FrictionReducesAnchorTensionAlongTheSeabed) {
  const CatenaryLine line = oc4_line(1.0);
  const double w = line.weight;
  const CatenarySolution partial = solve_catenary(line, oc4_span, oc4_height);
  ASSERT_GT(partial.fairlead_h, w * partial.seabed_length);  // friction takes only part of H
  EXPECT_NEAR(partial.anchor_h, partial.fairlead_h - w * partial.seabed_length, 1e-9 * partial.fairlead_h);

  const CatenarySolution all = solve_catenary(line, 700.0, oc4_height);
  ASSERT_LT(all.fairlead_h, w * all.seabed_length);  // friction takes all of H before the anchor
  EXPECT_EQ(all.anchor_h, 0.0);

  // Friction relieves the seabed part of some stretch, so the same geometry needs a larger H.
  const CatenarySolution frictionless = solve_catenary(oc4_line(), oc4_span, oc4_height);
  EXPECT_GT(partial.fairlead_h, frictionless.fairlead_h);
  // Size of that change: to first order dH = -dx_f / (dx/dH at fixed z), with the stretch removed
  // by friction dx_f = -CB w L_B^2 / (2 EA).
  const double removed = w * partial.seabed_length * partial.seabed_length / (2 * line.axial_stiffness);
  const Eigen::Matrix2d sens = catenary_sensitivity(oc4_line(), frictionless);
  // (second-order terms: L_B itself moves by about 0.5 m, 0.2 % of L_B)
  EXPECT_NEAR(partial.fairlead_h - frictionless.fairlead_h, sens(0, 0) * removed,
              5e-3 * sens(0, 0) * removed);
}

TEST(Catenary, SensitivityMatchesFiniteDifferences) {
  for (const Case& c : regime_cases()) {
    SCOPED_TRACE(c.name);
    const CatenarySolution s = solve_catenary(c.line, c.span, c.height);
    const Eigen::Matrix2d analytic = catenary_sensitivity(c.line, s);
    const double step = 1e-3;
    Eigen::Matrix2d fd;
    for (int j = 0; j < 2; ++j) {
      const double dx = j == 0 ? step : 0.0, dz = j == 1 ? step : 0.0;
      const CatenarySolution plus = solve_catenary(c.line, c.span + dx, c.height + dz, &s);
      const CatenarySolution minus = solve_catenary(c.line, c.span - dx, c.height - dz, &s);
      fd(0, j) = (plus.fairlead_h - minus.fairlead_h) / (2 * step);
      fd(1, j) = (plus.fairlead_v - minus.fairlead_v) / (2 * step);
    }
    const double scale = analytic.cwiseAbs().maxCoeff();
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) EXPECT_NEAR(analytic(i, j), fd(i, j), 1e-6 * scale) << i << "," << j;
  }
}

TEST(Catenary, SensitivityOfVerticalLineIsFinite) {
  const CatenaryLine line{184.0, 7.536e8, oc4_line().weight, 0.0};
  const CatenarySolution s = solve_catenary(line, 0.0, 186.0);
  const Eigen::Matrix2d analytic = catenary_sensitivity(line, s);
  const double step = 1e-3;
  const CatenarySolution right = solve_catenary(line, step, 186.0);  // H is odd in the span
  EXPECT_NEAR(analytic(0, 0), right.fairlead_h / step, 1e-6 * analytic(0, 0));
  // z = L + (V L - w L^2 / 2) / EA at x = 0, so dV/dz = EA / L.
  EXPECT_NEAR(analytic(1, 1), line.axial_stiffness / line.length, 1e-9 * analytic(1, 1));
  EXPECT_NEAR(analytic(1, 0), 0.0, 1e-12 * analytic(1, 1));
}

// Spans from just beyond the slack limit to 9 % mean strain, heights from 5 % to 99.9 % of L, with and
// without friction: every cold solve converges and reproduces its geometry.
TEST(Catenary, SolvesEveryGeometryFromSlackToTaut) {
  for (const double friction : {0.0, 1.0}) {
    const CatenaryLine line = oc4_line(friction);
    for (const double z_fraction : {0.05, 0.3, 0.7, 0.99, 0.999}) {
      const double z = z_fraction * line.length;
      const double hanging = z / (1 + std::sqrt(1 + 2 * line.weight * z / line.axial_stiffness)) * 2;
      const double x_slack = line.length - hanging;
      const double x_taut = std::sqrt(std::pow(1.09 * line.length, 2) - z * z);
      for (int k = 0; k <= 60; ++k) {
        const double x = x_slack + (x_taut - x_slack) * std::pow(k / 60.0, 3) + 1e-6;
        SCOPED_TRACE(testing::Message() << "CB " << friction << " z " << z << " x " << x);
        const CatenarySolution s = solve_catenary(line, x, z);
        EXPECT_LE(s.iterations, 20);
        const Eigen::Vector2d model = model_profile(line, s.fairlead_h, s.fairlead_v);
        EXPECT_NEAR(model[0], x, 1e-9 * line.length);
        EXPECT_NEAR(model[1], z, 1e-9 * line.length);
      }
    }
  }
  // Found by a random sweep: light, nearly vertical line just off the slack limit, where the
  // touchdown corner at V = w L is sharp.
  const CatenaryLine corner{25.968169811260061, 64900944.827459991, 84.557963221721337, 2.3752907311210039};
  const CatenarySolution s = solve_catenary(corner, 0.0014933811071572501, 25.96841621478022);
  const Eigen::Vector2d model = model_profile(corner, s.fairlead_h, s.fairlead_v);
  EXPECT_NEAR(model[0], 0.0014933811071572501, 1e-9 * corner.length);
  EXPECT_NEAR(model[1], 25.96841621478022, 1e-9 * corner.length);
}

TEST(Catenary, WarmStartConvergesInFewIterations) {
  const CatenaryLine line = oc4_line(1.0);
  CatenarySolution previous = solve_catenary(line, oc4_span, oc4_height);
  for (int k = 1; k <= 20; ++k) {
    const CatenarySolution s = solve_catenary(line, oc4_span + 0.5 * k, oc4_height + 0.1 * k, &previous);
    EXPECT_LE(s.iterations, 3) << k;
    previous = s;
  }
}

// The error message of f(), or "" if f() does not throw CatenaryError.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const CatenaryError& e) {
    return e.what();
  }
  return "";
}

TEST(Catenary, BadInputsThrowNamingTheQuantity) {
  const auto solve_with = [](CatenaryLine line) { return [line] { solve_catenary(line, 796.7, 186.0); }; };
  CatenaryLine line = oc4_line();
  line.length = 0.0;
  EXPECT_NE(error_of(solve_with(line)).find("length"), std::string::npos);
  line = oc4_line();
  line.length = -5.0;
  EXPECT_NE(error_of(solve_with(line)).find("length"), std::string::npos);
  line = oc4_line();
  line.axial_stiffness = -1.0;
  EXPECT_NE(error_of(solve_with(line)).find("EA"), std::string::npos);
  line = oc4_line();
  line.weight = 0.0;
  EXPECT_NE(error_of(solve_with(line)).find("weight"), std::string::npos);
  line = oc4_line();
  line.seabed_friction = -0.1;
  EXPECT_NE(error_of(solve_with(line)).find("friction"), std::string::npos);

  const std::string too_far = error_of([] { solve_catenary(oc4_line(), 900.0, 186.0); });
  EXPECT_NE(too_far.find("cannot reach"), std::string::npos) << too_far;
  EXPECT_NE(too_far.find("strain"), std::string::npos) << too_far;
  // Within 10 % of the chord but so heavy that the fairlead strain exceeds 10 %.
  CatenaryLine soft = oc4_line();
  soft.axial_stiffness = 1e7;
  const std::string overstrained = error_of([&] { solve_catenary(soft, 895.0, 186.0); });
  EXPECT_NE(overstrained.find("strain"), std::string::npos) << overstrained;

  const std::string slack = error_of([] { solve_catenary(oc4_line(), 500.0, 186.0); });
  EXPECT_NE(slack.find("longer than span + height"), std::string::npos) << slack;
  EXPECT_NE(slack.find("seabed beyond the anchor"), std::string::npos) << slack;

  EXPECT_NE(error_of([] { solve_catenary(oc4_line(), -1.0, 186.0); }).find("span"), std::string::npos);
  EXPECT_NE(error_of([] { solve_catenary(oc4_line(), 796.7, -3.0); }).find("height"), std::string::npos);
  EXPECT_NE(error_of([] { solve_catenary(oc4_line(), 796.7, 0.0); }).find("height"), std::string::npos);
}

}  // namespace
}  // namespace floatdyn
