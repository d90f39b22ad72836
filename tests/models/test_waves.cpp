// Airy kinematics, Wheeler stretching, ramp, dual derivatives, current and sea state.
//
// Independent values: the closed-form Airy profiles written here with std::cosh/std::sinh, the
// linearised Euler equation, continuity, the linear free-surface conditions, the deep-water limit
// e^{kz}, rotational symmetry, and central finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "models/common/dual.hpp"
#include "models/common/vec.hpp"
#include "models/waves/current.hpp"
#include "models/waves/dispersion.hpp"
#include "models/waves/sea_state.hpp"
#include "models/waves/wave_field.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double depth = 30.0;

WaveSettings settings(bool stretching, double ramp_time = 0.0) {
  WaveSettings s;
  s.depth = depth;
  s.wheeler_stretching = stretching;
  s.ramp_time = ramp_time;
  return s;
}

WaveComponent component(double amplitude, double period, double phase, double heading, double h) {
  const double w = 2.0 * pi / period;
  return {amplitude, w, wave_number(w, h, 9.80665), phase, heading};
}

// Three components of intermediate depth (kh from about 1.3 to 6), different headings.
std::vector<WaveComponent> three_components(double h = depth) {
  return {component(1.0, 7.0, 0.3, 0.0, h), component(0.4, 10.0, 1.1, 0.5, h),
          component(0.25, 4.5, -2.0, -1.2, h)};
}

// Closed-form Airy flow of a sum of components at (x, y, z), direct hyperbolic functions.
FlowAt<double> airy_reference(const std::vector<WaveComponent>& cs, double h, double rho, double g,
                              double x, double y, double z, double t) {
  FlowAt<double> f = FlowAt<double>::zero();
  for (const WaveComponent& c : cs) {
    const double th = c.wave_number * (x * std::cos(c.heading) + y * std::sin(c.heading)) - c.omega * t + c.phase;
    const double kh = c.wave_number * h;
    const double ks = c.wave_number * (z + h);
    const double uh = c.omega * c.amplitude * std::cosh(ks) / std::sinh(kh) * std::cos(th);
    const double duh = c.omega * c.omega * c.amplitude * std::cosh(ks) / std::sinh(kh) * std::sin(th);
    f.velocity += Vector3(uh * std::cos(c.heading), uh * std::sin(c.heading),
                          c.omega * c.amplitude * std::sinh(ks) / std::sinh(kh) * std::sin(th));
    f.acceleration += Vector3(duh * std::cos(c.heading), duh * std::sin(c.heading),
                              -c.omega * c.omega * c.amplitude * std::sinh(ks) / std::sinh(kh) * std::cos(th));
    f.dynamic_pressure += rho * g * c.amplitude * std::cosh(ks) / std::cosh(kh) * std::cos(th);
  }
  return f;
}

double reference_elevation(const std::vector<WaveComponent>& cs, double x, double y, double t) {
  double eta = 0.0;
  for (const WaveComponent& c : cs)
    eta += c.amplitude * std::cos(c.wave_number * (x * std::cos(c.heading) + y * std::sin(c.heading)) -
                                  c.omega * t + c.phase);
  return eta;
}

// |a - b| <= tol * scale for vectors, pressures and velocities alike.
void expect_flow_near(const FlowAt<double>& a, const FlowAt<double>& b, double rel, double u_scale,
                      double a_scale, double p_scale) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.velocity[i], b.velocity[i], rel * u_scale) << "velocity " << i;
    EXPECT_NEAR(a.acceleration[i], b.acceleration[i], rel * a_scale) << "acceleration " << i;
  }
  EXPECT_NEAR(a.dynamic_pressure, b.dynamic_pressure, rel * p_scale);
}

struct Scales {
  double u, a, p;
};
Scales scales(const std::vector<WaveComponent>& cs, double h, double rho = 1025.0, double g = 9.80665) {
  Scales s{0.0, 0.0, 0.0};
  for (const WaveComponent& c : cs) {
    const double coth = 1.0 / std::tanh(c.wave_number * h);
    s.u += c.omega * c.amplitude * coth;
    s.a += c.omega * c.omega * c.amplitude * coth;
    s.p += rho * g * c.amplitude;
  }
  return s;
}

const std::vector<Vector3> submerged_points = {{3.0, -2.0, -4.0}, {-17.0, 5.0, -12.5}, {40.0, 11.0, -29.0}};
const std::vector<double> times = {0.0, 1.7, 6.2};

}  // namespace

TEST(WaveField, MatchesClosedFormAiry) {
  const auto cs = three_components();
  const WaveField field(settings(false), cs);
  const Scales sc = scales(cs, depth);
  for (const Vector3& p : submerged_points)
    for (double t : times) {
      const FlowAt<double> ref = airy_reference(cs, depth, 1025.0, 9.80665, p.x(), p.y(), p.z(), t);
      expect_flow_near(field.flow(p, t), ref, 1e-13, sc.u, sc.a, sc.p);
    }
  const FlowAt<double> bed = field.flow(Vector3(1.0, 2.0, -depth), 0.4);
  expect_flow_near(bed, airy_reference(cs, depth, 1025.0, 9.80665, 1.0, 2.0, -depth, 0.4), 1e-13, sc.u, sc.a, sc.p);
  EXPECT_NEAR(bed.velocity.z(), 0.0, 1e-14 * sc.u);
}

// Shallow water (kh = 0.14 and 0.0014): the exponential forms keep the accuracy of the direct ones.
TEST(WaveField, MatchesClosedFormAiryInShallowWater) {
  for (double period : {30.0, 3000.0}) {
    const double h = 2.0;
    const std::vector<WaveComponent> cs = {component(0.05, period, 0.2, 0.3, h)};
    WaveSettings s = settings(false);
    s.depth = h;
    const WaveField field(s, cs);
    const Scales sc = scales(cs, h);
    for (double z : {-0.1, -1.0, -1.9, -2.0})
      for (double t : times) {
        const FlowAt<double> ref = airy_reference(cs, h, 1025.0, 9.80665, 1.0, 3.0, z, t);
        expect_flow_near(field.flow(Vector3(1.0, 3.0, z), t), ref, 1e-13, sc.u, sc.a, sc.p);
      }
  }
}

// rho du/dt = -grad p_d (linearised Euler; the dispersion relation makes it hold).
TEST(WaveField, LinearisedEulerEquation) {
  const auto cs = three_components();
  const WaveField field(settings(false), cs);
  const double rho = field.settings().rho;
  const Scales sc = scales(cs, depth);
  const double d = 1e-3;
  for (const Vector3& p : submerged_points)
    for (double t : times) {
      const Vector3 acc = field.flow(p, t).acceleration;
      for (int i = 0; i < 3; ++i) {
        const Vector3 e = Vector3::Unit(i) * d;
        const double dp = (field.flow<double>(p + e, t).dynamic_pressure -
                           field.flow<double>(p - e, t).dynamic_pressure) / (2.0 * d);
        EXPECT_NEAR(rho * acc[i], -dp, 1e-7 * rho * sc.a) << "direction " << i;
      }
    }
}

TEST(WaveField, ContinuityAndIrrotationality) {
  const auto cs = three_components();
  const WaveField field(settings(false), cs);
  const Scales sc = scales(cs, depth);
  const double d = 1e-3;
  for (const Vector3& p : submerged_points)
    for (double t : times) {
      Matrix3 grad;  // grad(i, j) = du_i / dx_j
      for (int j = 0; j < 3; ++j) {
        const Vector3 e = Vector3::Unit(j) * d;
        grad.col(j) = (field.flow<double>(p + e, t).velocity - field.flow<double>(p - e, t).velocity) / (2.0 * d);
      }
      const double tol = 1e-7 * sc.a;  // a velocity gradient scale: k w a ~ w^2 a / g * g
      EXPECT_NEAR(grad.trace(), 0.0, tol);
      EXPECT_NEAR(grad(0, 1), grad(1, 0), tol);
      EXPECT_NEAR(grad(0, 2), grad(2, 0), tol);
      EXPECT_NEAR(grad(1, 2), grad(2, 1), tol);
    }
}

// Linear free-surface conditions: w(z = 0) = d eta / dt and p_d(z = 0) = rho g eta, where z = 0 is wet.
TEST(WaveField, FreeSurfaceConditions) {
  const auto cs = three_components();
  const WaveField field(settings(false), cs);
  const double rho_g = field.settings().rho * field.settings().g;
  const Scales sc = scales(cs, depth);
  int checked = 0;
  for (int i = 0; i < 40; ++i) {
    const double x = -20.0 + 3.1 * i, y = 0.7 * i, t = 0.37 * i;
    const double eta = field.elevation(x, y, t);
    if (eta <= 0.0) {
      EXPECT_EQ(field.flow(Vector3(x, y, 0.0), t).dynamic_pressure, 0.0);  // dry
      continue;
    }
    ++checked;
    const double dt = 1e-4;
    const double deta_dt = (field.elevation(x, y, t + dt) - field.elevation(x, y, t - dt)) / (2.0 * dt);
    const FlowAt<double> f = field.flow(Vector3(x, y, 0.0), t);
    EXPECT_NEAR(f.velocity.z(), deta_dt, 1e-8 * sc.u);
    EXPECT_NEAR(f.dynamic_pressure, rho_g * eta, 1e-12 * sc.p);
    // Constant extrapolation between the SWL and the surface.
    const FlowAt<double> above = field.flow(Vector3(x, y, 0.5 * eta), t);
    expect_flow_near(above, f, 0.0, 1.0, 1.0, 1.0);
    EXPECT_EQ(field.flow(Vector3(x, y, 1.01 * eta), t).dynamic_pressure, 0.0);
  }
  EXPECT_GE(checked, 10);
}

// Deep water: every profile is e^{kz}, k = w^2 / g; a huge finite kh must neither overflow nor NaN.
TEST(WaveField, DeepWaterLimit) {
  const double a = 1.5, period = 5.0, w = 2.0 * pi / period, g = 9.80665, rho = 1025.0;
  const double k = w * w / g;
  for (double h : {std::numeric_limits<double>::infinity(), 1e4}) {  // kh = inf and 1610
    WaveSettings s;
    s.depth = h;
    s.wheeler_stretching = false;
    const WaveField field = WaveField::regular(s, 2.0 * a, period);
    for (double z : {-1.6, -2.6, -11.6, -61.6, -601.6}) {  // below any trough
      const double x = 7.0, t = 2.3;
      const double th = k * x - w * t;
      const double ez = std::exp(k * z);
      const FlowAt<double> f = field.flow(Vector3(x, 0.0, z), t);
      EXPECT_NEAR(f.velocity.x(), w * a * ez * std::cos(th), 1e-14 * w * a);
      EXPECT_NEAR(f.velocity.z(), w * a * ez * std::sin(th), 1e-14 * w * a);
      EXPECT_NEAR(f.acceleration.x(), w * w * a * ez * std::sin(th), 1e-14 * w * w * a);
      EXPECT_NEAR(f.acceleration.z(), -w * w * a * ez * std::cos(th), 1e-14 * w * w * a);
      EXPECT_NEAR(f.dynamic_pressure, rho * g * a * ez * std::cos(th), 1e-14 * rho * g * a);
    }
    if (std::isfinite(h)) {
      const FlowAt<double> bed = field.flow(Vector3(0.0, 0.0, -h), 0.0);
      EXPECT_TRUE(bed.velocity.allFinite() && bed.acceleration.allFinite() && std::isfinite(bed.dynamic_pressure));
      EXPECT_EQ(bed.velocity.norm(), 0.0);
    }
  }
}

// A wave travelling along heading b at point p is the wave along +x at R(-b) p, rotated by R(b).
TEST(WaveField, HeadingRotation) {
  const double b = 0.7;
  const WaveField along_x = WaveField::regular(settings(true), 2.0, 8.0, 0.0, 0.4);
  const WaveField along_b = WaveField::regular(settings(true), 2.0, 8.0, b, 0.4);
  Matrix3 rot;
  rot << std::cos(b), -std::sin(b), 0.0, std::sin(b), std::cos(b), 0.0, 0.0, 0.0, 1.0;
  const Scales sc = scales(along_x.components(), depth);
  for (const Vector3& p : submerged_points)
    for (double t : times) {
      const Vector3 q = rot.transpose() * p;
      const FlowAt<double> fb = along_b.flow(p, t);
      const FlowAt<double> fx = along_x.flow(q, t);
      EXPECT_NEAR(along_b.elevation(p.x(), p.y(), t), along_x.elevation(q.x(), q.y(), t), 1e-13);
      const FlowAt<double> rotated{rot * fx.velocity, rot * fx.acceleration, fx.dynamic_pressure};
      expect_flow_near(fb, rotated, 1e-13, sc.u, sc.a, sc.p);
    }
}

// Wheeler: z = eta maps to z' = 0, z = -h to z' = -h, linearly in between; dry above eta.
TEST(WaveField, WheelerStretchingIdentities) {
  const double H = 3.0, period = 7.0;
  const WaveField field = WaveField::regular(settings(true), H, period);
  const auto& cs = field.components();
  const Scales sc = scales(cs, depth);
  const double lambda = 2.0 * pi / cs[0].wave_number;
  for (double x : {0.0, 0.5 * lambda}) {  // crest and trough at t = 0
    const double eta = field.elevation(x, 0.0, 0.0);
    EXPECT_NEAR(std::abs(eta), 0.5 * H, 1e-12);
    const auto ref = [&](double z) { return airy_reference(cs, depth, 1025.0, 9.80665, x, 0.0, z, 0.0); };
    expect_flow_near(field.flow(Vector3(x, 0.0, eta), 0.0), ref(0.0), 1e-13, sc.u, sc.a, sc.p);
    expect_flow_near(field.flow(Vector3(x, 0.0, -depth), 0.0), ref(-depth), 1e-13, sc.u, sc.a, sc.p);
    expect_flow_near(field.flow(Vector3(x, 0.0, 0.5 * (eta - depth)), 0.0), ref(-0.5 * depth), 1e-13, sc.u, sc.a,
                     sc.p);
    const FlowAt<double> dry = field.flow(Vector3(x, 0.0, eta + 1e-9), 0.0);
    EXPECT_EQ(dry.velocity.norm() + dry.acceleration.norm() + std::abs(dry.dynamic_pressure), 0.0);
    EXPECT_FALSE(field.sample(Vector3(x, 0.0, eta + 1e-9), 0.0).wet);
  }
  // Total pressure -rho g z + p_d vanishes on the stretched surface.
  const double eta = field.elevation(3.0, 0.0, 1.1);
  EXPECT_NEAR(-1025.0 * 9.80665 * eta + field.flow(Vector3(3.0, 0.0, eta), 1.1).dynamic_pressure, 0.0, 1e-11 * sc.p);
}

TEST(WaveField, StretchedProfileAtArbitraryPoints) {
  const auto cs = three_components();
  const WaveField field(settings(true), cs);
  const Scales sc = scales(cs, depth);
  for (double t : times)
    for (double x : {-5.0, 12.0})
      for (double fraction : {0.0, 0.1, 0.6, 1.0}) {
        const double eta = field.elevation(x, 1.0, t);  // bitwise the eta flow() uses
        EXPECT_NEAR(eta, reference_elevation(cs, x, 1.0, t), 1e-13);
        const double z = eta - fraction * (eta + depth);
        const double zp = (z - eta) * depth / (depth + eta);
        const FlowSample<double> s = field.sample(Vector3(x, 1.0, z), t);
        EXPECT_NEAR(s.profile_z, zp, 1e-12 * depth);
        EXPECT_NEAR(s.eta, eta, 1e-13);
        expect_flow_near(s.flow, airy_reference(cs, depth, 1025.0, 9.80665, x, 1.0, zp, t), 1e-13, sc.u, sc.a, sc.p);
      }
}

TEST(WaveField, RampScalesAmplitudeAndAccelerationIsDerivative) {
  const double tr = 20.0;
  const auto cs = three_components();
  const WaveField ramped(settings(false, tr), cs);
  const WaveField full(settings(false), cs);
  EXPECT_EQ(ramped.ramp(-1.0), 0.0);
  EXPECT_EQ(ramped.ramp(0.0), 0.0);
  EXPECT_NEAR(ramped.ramp(0.5 * tr), 0.5, 1e-15);
  EXPECT_EQ(ramped.ramp(tr), 1.0);
  EXPECT_EQ(ramped.ramp(3.0 * tr), 1.0);
  EXPECT_EQ(full.ramp(0.0), 1.0);
  for (double t : {0.5, 5.0, 13.0, 19.9}) {
    const double r = 0.5 * (1.0 - std::cos(pi * t / tr));
    EXPECT_NEAR(ramped.ramp(t), r, 1e-15);
    EXPECT_NEAR(ramped.elevation(4.0, -1.0, t), r * full.elevation(4.0, -1.0, t), 1e-14);
    const double dt = 1e-4;
    EXPECT_NEAR(ramped.ramp_rate(t), (ramped.ramp(t + dt) - ramped.ramp(t - dt)) / (2.0 * dt), 1e-9);
  }
  const Scales sc = scales(cs, depth);
  for (const Vector3& p : submerged_points)
    for (double t : {1.0, 7.5, 15.0, 25.0}) {
      const double dt = 1e-4;
      const Vector3 fd = (ramped.flow(p, t + dt).velocity - ramped.flow(p, t - dt).velocity) / (2.0 * dt);
      const Vector3 acc = ramped.flow(p, t).acceleration;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(acc[i], fd[i], 1e-7 * sc.a) << "t " << t << " component " << i;
      const double r = ramped.ramp(t);
      EXPECT_NEAR(ramped.flow(p, t).velocity.norm(), r * full.flow(p, t).velocity.norm(), 1e-13 * sc.u);
    }
}

// Dual derivatives of elevation and flow with respect to x, y, z (BodyDual slots 0-2) against
// central differences; with and without stretching, and during a ramp (whose rate enters the acceleration).
TEST(WaveField, DualDerivativesMatchFiniteDifferences) {
  const auto cs = three_components();
  for (const auto& [stretching, ramp_time] : {std::pair{false, 0.0}, {true, 0.0}, {true, 100.0}}) {
    WaveSettings ws = settings(stretching);
    ws.ramp_time = ramp_time;
    const WaveField field(ws, cs);
    const Scales sc = scales(cs, depth);
    double k_max = 0.0;
    for (const WaveComponent& c : cs) k_max = std::max(k_max, c.wave_number);
    for (const Vector3& p : submerged_points)
      for (double t : times) {
        const Vec3<BodyDual> pd(BodyDual::variable(p.x(), 0), BodyDual::variable(p.y(), 1),
                                BodyDual::variable(p.z(), 2));
        const FlowAt<BodyDual> f = field.flow(pd, t);
        const BodyDual eta = field.elevation(pd[0], pd[1], t);
        const FlowAt<double> fv = field.flow(p, t);
        EXPECT_NEAR(f.dynamic_pressure.v, fv.dynamic_pressure, 1e-14 * sc.p);
        EXPECT_NEAR((values_of(f.velocity) - fv.velocity).norm(), 0.0, 1e-14 * sc.u);
        // Central differences with step d: truncation ~ d^2 k^3 |f|, rounding ~ eps |f| / d, both far
        // below 1e-9 of the gradient scale k |f|.
        const double d = 1e-4, tol = 1e-9 * k_max;
        for (int j = 0; j < 3; ++j) {
          const Vector3 e = Vector3::Unit(j) * d;
          const FlowAt<double> fp = field.flow(Vector3(p + e), t), fm = field.flow(Vector3(p - e), t);
          for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(f.velocity[i].d[j], (fp.velocity[i] - fm.velocity[i]) / (2.0 * d), tol * sc.u);
            EXPECT_NEAR(f.acceleration[i].d[j], (fp.acceleration[i] - fm.acceleration[i]) / (2.0 * d), tol * sc.a);
          }
          EXPECT_NEAR(f.dynamic_pressure.d[j], (fp.dynamic_pressure - fm.dynamic_pressure) / (2.0 * d), tol * sc.p);
          if (j < 2) {
            const double de = (field.elevation(p.x() + e.x(), p.y() + e.y(), t) -
                               field.elevation(p.x() - e.x(), p.y() - e.y(), t)) / (2.0 * d);
            EXPECT_NEAR(eta.d[j], de, tol * 1.65);  // 1.65 m: the sum of the amplitudes
          }
        }
        for (int j = 3; j < body_dofs; ++j) EXPECT_EQ(f.velocity[0].d[j], 0.0);
      }
  }
}

TEST(WaveField, StillWaterAndValidation) {
  const WaveField none;
  EXPECT_TRUE(none.still());
  EXPECT_TRUE(std::isinf(none.settings().depth));
  const WaveField still(settings(true), {});
  EXPECT_TRUE(still.still());
  EXPECT_EQ(still.elevation(1.0, 2.0, 3.0), 0.0);
  const FlowSample<double> s = still.sample(Vector3(1.0, 2.0, -5.0), 3.0);
  EXPECT_TRUE(s.wet);
  EXPECT_EQ(s.profile_z, -5.0);
  EXPECT_EQ(s.flow.velocity.norm(), 0.0);
  EXPECT_FALSE(still.sample(Vector3(1.0, 2.0, 0.1), 3.0).wet);
  WaveSettings bad = settings(true);
  bad.depth = 0.0;
  EXPECT_THROW(WaveField(bad, {}), std::invalid_argument);
  // A component with wave_number <= 0 gets it from the dispersion relation.
  const WaveField filled(settings(true), {{1.0, 2.0 * pi / 10.0, 0.0, 0.0, 0.0}});
  EXPECT_EQ(filled.components()[0].wave_number, wave_number(2.0 * pi / 10.0, depth, 9.80665));
}

TEST(Current, UniformAndNone) {
  EXPECT_TRUE(Current().none());
  EXPECT_EQ(Current().velocity(-3.0).norm(), 0.0);
  const Current c = Current::uniform(0.8, pi / 6.0);
  EXPECT_FALSE(c.none());
  for (double z : {1.0, 0.0, -10.0, -200.0}) {
    EXPECT_NEAR(c.velocity(z).x(), 0.8 * std::sqrt(3.0) / 2.0, 1e-15);
    EXPECT_NEAR(c.velocity(z).y(), 0.4, 1e-15);
    EXPECT_EQ(c.velocity(z).z(), 0.0);
  }
}

TEST(Current, PowerLawProfile) {
  const double h = 1.7, u0 = 0.2;
  const Current c = Current::power_law(u0, 0.0, h);
  EXPECT_NEAR(c.velocity(0.0).x(), u0, 1e-15);
  EXPECT_NEAR(c.velocity(0.05).x(), u0, 1e-15);  // above the SWL: surface value
  EXPECT_NEAR(c.velocity(-0.5 * h).x(), u0 * std::pow(0.5, 1.0 / 7.0), 1e-15);
  EXPECT_EQ(c.velocity(-h).x(), 0.0);
  EXPECT_EQ(c.velocity(-1.1 * h).x(), 0.0);
  const Current square_root = Current::power_law(u0, pi / 2.0, h, 0.5);
  EXPECT_NEAR(square_root.velocity(-0.75 * h).y(), 0.5 * u0, 1e-15);
  EXPECT_NEAR(square_root.velocity(-0.75 * h).x(), 0.0, 1e-16);
  // dU/dz = U0 p / h ((h + z) / h)^(p - 1) from the dual number.
  const Dual<1> z = Dual<1>::variable(-0.5 * h, 0);
  EXPECT_NEAR(c.velocity(z).x().d[0], u0 / (7.0 * h) * std::pow(0.5, 1.0 / 7.0 - 1.0), 1e-14);
  EXPECT_THROW(Current::power_law(u0, 0.0, 0.0), std::invalid_argument);
}

TEST(SeaState, WavesPlusCurrentAtStretchedHeight) {
  SeaState sea{WaveField::regular(settings(true), 2.0, 7.0), Current::power_law(0.5, 0.3, depth)};
  EXPECT_EQ(sea.depth(), depth);
  EXPECT_EQ(sea.rho(), 1025.0);
  EXPECT_EQ(sea.g(), 9.80665);
  const Vector3 p(2.0, 1.0, -3.0);
  const double t = 0.9;
  const double eta = sea.elevation(p.x(), p.y(), t);
  const double zp = (p.z() - eta) * depth / (depth + eta);
  const FlowAt<double> f = sea.flow(p, t);
  const FlowAt<double> w = sea.waves.flow(p, t);
  const Vector3 expected_current = 0.5 * std::pow((depth + zp) / depth, 1.0 / 7.0) * Vector3(std::cos(0.3), std::sin(0.3), 0.0);
  EXPECT_LT((f.velocity - w.velocity - expected_current).norm(), 1e-15);
  EXPECT_EQ((f.acceleration - w.acceleration).norm(), 0.0);
  EXPECT_EQ(sea.flow(Vector3(p.x(), p.y(), eta + 0.01), t).velocity.norm(), 0.0);

  const SeaState calm{WaveField(settings(false), {}), Current::uniform(1.0, 0.0)};
  EXPECT_EQ(calm.flow(Vector3(0.0, 0.0, -1.0), 5.0).velocity.x(), 1.0);
  EXPECT_EQ(calm.flow(Vector3(0.0, 0.0, 0.5), 5.0).velocity.norm(), 0.0);
  const SeaState deflt;
  EXPECT_EQ(deflt.rho(), 1025.0);
  EXPECT_EQ(deflt.flow(Vector3(0.0, 0.0, -1.0), 0.0).velocity.norm(), 0.0);
}

}  // namespace floatdyn
