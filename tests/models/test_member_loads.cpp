// Morison strip loads against closed forms (MODEL §7), the pressure accounting against the closed-form
// pressure integral (MODEL §2.4), and the dual-number Jacobian against central differences.
#include <gtest/gtest.h>

#include <numbers>

#include "models/hydro/member_loads.hpp"
#include "models/waves/dispersion.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/test_names.hpp"
#include "tests/support/cylinder_member.hpp"

namespace floatdyn {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double g = 9.80665;

using testing::cylinder;

std::shared_ptr<SeaState> sea(double depth, double rho, double height, double period, bool stretching) {
  WaveSettings s;
  s.depth = depth;
  s.rho = rho;
  s.g = g;
  s.wheeler_stretching = stretching;
  auto out = std::make_shared<SeaState>();
  out->waves = WaveField::regular(s, height, period);
  return out;
}

BodyMotion<double> at_rest() {
  const Vector6 zero = Vector6::Zero();
  return BodyMotion<double>::from_coordinates(zero, zero, zero);
}

// MODEL §7: fixed vertical cylinder from the seabed to the SWL, D 1, h 10, H 2, T 8, C_M 2, C_D 1, rho 1025.
TEST(MemberLoads, FixedCylinderInertiaAndDragAmplitudes) {
  const double D = 1.0, h = 10.0, H = 2.0, T = 8.0, rho = 1025.0;
  const double w = 2 * pi / T, k = wave_number(w, h, g);
  EXPECT_NEAR(k, 0.088641, 5e-7);
  const MemberLoads loads(sea(h, rho, H, T, false), {cylinder("pile", {0, 0, -h}, {0, 0, 0}, D, 1.0, 1.0, 0.02)});
  const double F_I = rho * 2.0 * pi * D * D / 4 * g * H / 2 * std::tanh(k * h);
  const double F_D = 0.5 * rho * 1.0 * D * std::pow(w * H / 2, 2) * (2 * k * h + std::sinh(2 * k * h)) /
                     (4 * k * std::pow(std::sinh(k * h), 2));
  EXPECT_NEAR(F_I, 11204.4, 0.1);
  EXPECT_NEAR(F_D, 4071.3, 0.1);
  // eta = a cos(w t) at x = 0: the crest (t = 0) has the largest velocity and no acceleration; three
  // quarters of a period later the acceleration du/dt = w^2 a sin(-w t) ... is largest and the velocity zero.
  const double drag_peak = loads.generalized_force(0.0, at_rest())[0];
  const double inertia_peak = loads.generalized_force(3 * T / 4, at_rest())[0];
  EXPECT_NEAR(drag_peak / F_D, 1.0, 2e-4);
  EXPECT_NEAR(inertia_peak / F_I, 1.0, 2e-4);
}

// Airy dynamic pressure at depth z (Pa) for eta = a cos(w t) at x = 0.
double airy_pressure(double rho, double a, double k, double h, double z, double w, double t) {
  return rho * g * a * std::cosh(k * (z + h)) / std::cosh(k * h) * std::cos(w * t);
}

struct ColumnCase {
  const char* name;
  bool heave_plate;
  double height;  // wave height, m
  bool stretching;
  double tolerance;  // relative to the compared quantity
  bool dynamic_only;
};

void PrintTo(const ColumnCase& c, std::ostream* out) { *out << c.name; }

class PressureConsistency : public ::testing::TestWithParam<ColumnCase> {};

// A fixed vertical column, draft 20 m, in Airy waves: buoyancy plus axial Froude-Krylov equals the
// closed-form pressure integral over the wetted faces: A [rho g d + p_d(-d)] for a plain column, and
// A_h [rho g d + p_d(-d)] - (A_h - A_c) [rho g d_p + p_d(-d_p)] with a heave plate of top depth d_p.
TEST_P(PressureConsistency, VerticalForceEqualsThePressureIntegral) {
  const ColumnCase c = GetParam();
  const double rho = 1025.0, h = 200.0, T = 10.0, d = 20.0, dp = 14.0, Dc = 12.0, Dh = 24.0;
  const double w = 2 * pi / T, k = wave_number(w, h, g), a = c.height / 2;
  Member m = cylinder("column", {0, 0, -d}, {0, 0, 10}, Dc, 1.0, 0.6, 0.5);
  if (c.heave_plate) {
    m.stations = {0.0, d - dp, d - dp, d + 10};
    m.diameters = {Dh, Dh, Dc, Dc};
    m.added_mass.assign(4, 1.0);
    m.drag.assign(4, 0.6);
    m.end_added_mass.assign(4, 0.0);
    m.end_drag.assign(4, 0.0);
  }
  const MemberLoads loads(sea(h, rho, c.height, T, c.stretching), {m});
  const double Ac = pi * Dc * Dc / 4, Ah = pi * Dh * Dh / 4;
  double largest = 0.0, worst = 0.0;
  for (int i = 0; i < 16; ++i) {
    const double t = T * i / 16.0;
    double expected = 0.0, face_terms = 0.0;
    if (c.heave_plate) {
      const double bottom = Ah * (rho * g * d + airy_pressure(rho, a, k, h, -d, w, t));
      const double annulus = (Ah - Ac) * (rho * g * dp + airy_pressure(rho, a, k, h, -dp, w, t));
      expected = bottom - annulus;
      face_terms = c.dynamic_only ? Ah * std::abs(airy_pressure(rho, a, k, h, -d, w, t)) +
                                        (Ah - Ac) * std::abs(airy_pressure(rho, a, k, h, -dp, w, t))
                                  : std::abs(expected);
    } else {
      expected = Ac * (rho * g * d + airy_pressure(rho, a, k, h, -d, w, t));
      face_terms = c.dynamic_only ? Ac * std::abs(airy_pressure(rho, a, k, h, -d, w, t)) : std::abs(expected);
    }
    const double ours = loads.generalized_force(t, at_rest())[2];
    largest = std::max(largest, face_terms);
    worst = std::max(worst, std::abs(ours - expected));
  }
  EXPECT_LT(worst / largest, c.tolerance) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Columns, PressureConsistency,
    ::testing::Values(
        // The total force, in the wave height of the OC4 case, to 0.5 %.
        ColumnCase{"plain, H 3 m, total", false, 3.0, true, 5e-3, false},
        ColumnCase{"heave plate, H 3 m, total", true, 3.0, true, 5e-3, false},
        // The wave-induced part alone, to 0.5 % of the amplitude of the dynamic face pressures, in waves small
        // enough for the second-order terms (ka ~ 0.004 with stretching; the constant extrapolation above
        // the SWL without it adds rho A eta w'(0), so a smaller wave there) to stay below that. A double-counted
        // or missing pressure term would be off by ~100 %.
        ColumnCase{"plain, H 0.2 m, dynamic part", false, 0.2, true, 5e-3, true},
        ColumnCase{"heave plate, H 0.2 m, dynamic part", true, 0.2, true, 5e-3, true},
        ColumnCase{"heave plate, H 0.05 m, dynamic part, no stretching", true, 0.05, false, 5e-3, true}),
    [](const auto& info) { return testing::test_name(info.param.name); });

TEST(MemberLoads, ColumnInStillWaterDisplacesItsVolume) {
  auto still = std::make_shared<SeaState>();
  WaveSettings s;
  s.depth = 200.0;
  still->waves = WaveField(s, {});
  Member m = cylinder("column", {0, 0, -20}, {0, 0, 10}, 12.0, 1.0, 0.6, 0.7);
  const MemberLoads loads(still, {m});
  EXPECT_NEAR(loads.submerged_volume(0.0, at_rest()), pi * 36.0 * 20.0, 1e-9);
  // Tilted by 10 deg about y: the volume below the SWL of the obliquely cut cylinder is A times the axial
  // length to where the axis meets the waterline, and the pitch moment about that point is the buoyancy's
  // arm plus the waterplane's own -rho g (pi D^4 / 64) sin(theta).
  Vector6 q = Vector6::Zero();
  q[4] = 10.0 * pi / 180.0;
  const BodyMotion<double> tilted = BodyMotion<double>::from_coordinates(q, Vector6::Zero(), Vector6::Zero());
  const double axial = 20.0;  // the axis meets the SWL at the origin, the pivot
  EXPECT_NEAR(loads.submerged_volume(0.0, tilted), pi * 36.0 * axial, 1e-6);
  const Vector6 Q = loads.generalized_force(0.0, tilted);
  const double V = pi * 36.0 * axial, rho = 1025.0;
  // Centroid of the wetted volume about the origin: along the axis at -axial/2, shifted towards the low side
  // by I tan(theta) / V; the buoyancy moment about y is -rho g V x_centroid.
  const double x_axis = -axial / 2 * std::sin(q[4]);
  const double I = pi * std::pow(12.0, 4) / 64;
  const double x_shift = I * std::tan(q[4]) / V * std::cos(q[4]);
  const double expected_moment = -rho * g * V * (x_axis + x_shift);
  EXPECT_NEAR(Q[4] / expected_moment, 1.0, 1e-3);
}

// The exact Jacobian of all strip and face terms, moving body in waves, against central differences.
TEST(MemberLoads, DualJacobianMatchesFiniteDifferences) {
  Member plate = cylinder("column", {10, 0, -20}, {10, 0, 12}, 12.0, 1.0, 0.6, 1.3);
  plate.stations = {0, 6, 6, 32};
  plate.diameters = {24, 24, 12, 12};
  plate.added_mass = {1.0, 1.0, 0.9, 0.8};
  plate.drag = {0.7, 0.7, 0.6, 0.6};
  plate.end_added_mass = {1.27, 0.3, 0.0, 0.0};
  plate.end_drag = {9.6, 2.0, 0.0, 0.0};
  plate.end_rotational_added_mass = {1.27, 0.3, 0.0, 0.0};
  const Member brace = cylinder("brace", {3, 1, -16.2}, {22, 4, 9.1}, 1.6, 1.0, 0.63, 0.9);
  const Member pontoon = cylinder("pontoon", {-14, -13, -17}, {-14, 13, -17}, 1.6, 1.0, 0.63, 0.8);
  auto s = sea(200.0, 1025.0, 3.0, 9.0, true);
  s->current = Current::uniform(0.4, 0.3);
  const MemberLoads loads(s, {plate, brace, pontoon});
  Vector6 q, v, a;
  q << 1.3, -0.4, 0.35, 0.03, -0.05, 0.1;
  v << 0.4, 0.2, -0.3, 0.01, -0.02, 0.03;
  a << -0.2, 0.1, 0.15, -0.004, 0.006, 0.002;
  const double t = 13.7;
  for (int which = 0; which < 3; ++which) {
    Vec6<BodyDual> qd = q.cast<BodyDual>(), vd = v.cast<BodyDual>(), ad = a.cast<BodyDual>();
    for (int j = 0; j < 6; ++j) (which == 0 ? qd : which == 1 ? vd : ad)[j].d[j] = 1.0;
    const Vec6<BodyDual> Qd = loads.generalized_force(t, BodyMotion<BodyDual>::from_coordinates(qd, vd, ad));
    Eigen::MatrixXd J(6, 6);
    for (int i = 0; i < 6; ++i) J.row(i) = Qd[i].d.transpose();
    const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      Vector6 qq = q, vv = v, aa = a;
      (which == 0 ? qq : which == 1 ? vv : aa) = x;
      return loads.generalized_force(t, BodyMotion<double>::from_coordinates(qq, vv, aa));
    };
    const Vector6 x = which == 0 ? q : which == 1 ? v : a;
    EXPECT_LT(testing::relative_difference(J, testing::central_difference(f, x, 1e-7)), 1e-6) << "block " << which;
  }
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

Member plate_column(std::optional<double> cmz, double cdz) {
  Member m = cylinder("column", {0, 0, -20}, {0, 0, 10}, 12.0, 1.0, 0.6, 0.5);
  m.stations = {0.0, 6.0, 6.0, 30.0};
  m.diameters = {24.0, 24.0, 12.0, 12.0};
  m.added_mass.assign(4, 1.0);
  m.drag.assign(4, 0.6);
  m.end_added_mass.assign(4, 0.0);
  m.end_drag.assign(4, 0.0);
  m.heave_plate = HeavePlate{cmz, cdz};
  return m;
}

TEST(HeavePlate, Table4InertiaCoefficient) {
  // 4 pi (D/2)^3 / (3 V_z) for the paper's plate: D 280 mm, 5 mm thick.
  const double V = pi * 0.28 * 0.28 / 4 * 0.005;
  EXPECT_NEAR(table4_plate_added_mass(0.28, 0.005), 4 * pi * std::pow(0.14, 3) / 3 / V, 1e-12);
  EXPECT_NEAR(table4_plate_added_mass(0.28, 0.005), 37.333, 1e-3);
}

// Oscillating in heave in still water, the force beyond hydrostatics is Eq. 3's added mass and drag on the
// plate: F = -rho (C_Mz - 1) V_z z'' - 1/2 rho C_dz A_C |z'| z'.
TEST(HeavePlate, OscillatingPlateInStillWaterFollowsEquation3) {
  auto still = std::make_shared<SeaState>();
  WaveSettings s;
  s.depth = 200.0;
  still->waves = WaveField(s, {});
  const double cmz = 2.5, cdz = 4.8, rho = 1025.0;
  const MemberLoads loads(still, {plate_column(cmz, cdz)});
  const double Vz = pi * 24 * 24 / 4 * 6, Ac = pi * 24 * 24 / 4;
  const double A = 1.5, w = 2 * pi / 17.0;
  for (int i = 0; i < 12; ++i) {
    const double t = 17.0 * i / 12.0;
    Vector6 q = Vector6::Zero(), v = Vector6::Zero(), a = Vector6::Zero();
    q[2] = A * std::sin(w * t);
    v[2] = A * w * std::cos(w * t);
    a[2] = -A * w * w * std::sin(w * t);
    const double total = loads.generalized_force(t, BodyMotion<double>::from_coordinates(q, v, a))[2];
    const double hydrostatic =
        loads.generalized_force(t, BodyMotion<double>::from_coordinates(q, Vector6::Zero(), Vector6::Zero()))[2];
    const double expected = -rho * (cmz - 1) * Vz * a[2] - 0.5 * rho * cdz * Ac * std::abs(v[2]) * v[2];
    EXPECT_NEAR(total - hydrostatic, expected, 1e-9 * rho * Vz) << "t = " << t;
  }
}

// Fixed in Airy waves: the pressure integral over the plate's faces plus Eq. 3's diffraction and drag terms
// with the undisturbed flow at the plate's bottom face (z = -20 m).
TEST(HeavePlate, FixedPlateInWavesIsPressureIntegralPlusEquation3) {
  const double rho = 1025.0, h = 200.0, T = 10.0, H = 0.2, cdz = 4.8;
  const double w = 2 * pi / T, k = wave_number(w, h, g), a = H / 2;
  const MemberLoads loads(sea(h, rho, H, T, true), {plate_column(std::nullopt, cdz)});
  const double Ah = pi * 24 * 24 / 4, Ac = pi * 12 * 12 / 4, Vz = Ah * 6.0;
  const double cmz = table4_plate_added_mass(24.0, 6.0);
  double worst = 0.0, scale = 0.0;
  for (int i = 0; i < 16; ++i) {
    const double t = T * i / 16.0;
    // eta = a cos(-w t) at x = 0; w_z = w a sinh(k(z+h))/sinh(kh) sin(-w t); dw/dt = -w^2 a ... cos(-w t)
    const double wz = w * a * std::sinh(k * (h - 20)) / std::sinh(k * h) * std::sin(-w * t);
    const double dwz = -w * w * a * std::sinh(k * (h - 20)) / std::sinh(k * h) * std::cos(-w * t);
    const double pressure = Ah * (rho * g * 20 + airy_pressure(rho, a, k, h, -20, w, t)) -
                            (Ah - Ac) * (rho * g * 14 + airy_pressure(rho, a, k, h, -14, w, t));
    const double eq3 = rho * (cmz - 1) * Vz * dwz + 0.5 * rho * cdz * Ah * std::abs(wz) * wz;
    const double ours = loads.generalized_force(t, at_rest())[2];
    worst = std::max(worst, std::abs(ours - pressure - eq3));
    scale = std::max(scale, std::abs(rho * (cmz - 1) * Vz * dwz) + Ah * std::abs(airy_pressure(rho, a, k, h, -20, w, t)));
  }
  EXPECT_LT(worst / scale, 5e-3);
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

// The hydrostatic force keeps its slope when the surface passes from one strip to the next, also for an
// inclined, surface-piercing brace in waves: each end's height is taken above the surface at that end and the
// cut solves z = eta(x, y) along the axis. (Taking eta at each strip's middle made the two strips disagree
// about their shared end: over a band of heave offsets neither strip's wetted volume changed, the heave
// stiffness vanished there, and Newmark lost its second order in pitch on OC4.) The slope of F_z against the
// heave offset stays within 10 % of rho g A / sin(angle), the brace's waterplane area, for small waves.
// A thin disk (D 2 m) deep in still water, tilting: CaEndRot = 4/pi on its bottom face gives Lamb's added
// moment of inertia (16/45) rho a^5 about its diameters and none about its axis (Lamb, Hydrodynamics §373).
TEST(MemberLoads, TiltingDiskHasLambsAddedInertia) {
  const double rho = 1025.0, a_disk = 1.0;
  Member disk = cylinder("disk", {0, 0, -50}, {0, 0, -49.95}, 2 * a_disk, 0.0, 0.0, 1.0);
  const MemberLoads plain(sea(200.0, rho, 0.0, 10.0, false), {disk});
  disk.end_rotational_added_mass = {4 / pi, 0.0};
  const MemberLoads tilting(sea(200.0, rho, 0.0, 10.0, false), {disk});
  Vector6 acc;
  acc << 0, 0, 0, 0.3, -0.2, 0.5;
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(Vector6::Zero(), Vector6::Zero(), acc);
  const Vector6 extra = tilting.generalized_force(0.0, m) - plain.generalized_force(0.0, m);
  const double I = 16.0 / 45.0 * rho * std::pow(a_disk, 5);
  EXPECT_NEAR(extra[3], -I * 0.3, 1e-9 * I);
  EXPECT_NEAR(extra[4], I * 0.2, 1e-9 * I);
  EXPECT_NEAR(extra[5], 0.0, 1e-9 * I);
  EXPECT_NEAR(extra.head<3>().norm(), 0.0, 1e-9 * I);
}

// A fixed horizontal heave plate (D 24 m) under a wave: the fluid's normal acceleration varies across it, which
// the model takes by central differences over D/4; against the gradient by differences over 1 mm, the moment
// agrees to (k D/4)^2 / 6, 1 % for T 10 s.
TEST(MemberLoads, FixedDiskInAWaveFeelsTheAccelerationGradient) {
  const double rho = 1025.0, D = 24.0;
  Member disk = cylinder("plate", {0, 0, -20}, {0, 0, -19.9}, D, 0.0, 0.0, 1.0);
  disk.end_rotational_added_mass = {4 / pi, 0.0};
  auto s = sea(200.0, rho, 3.0, 10.0, false);
  const MemberLoads plain(s, {cylinder("plate", {0, 0, -20}, {0, 0, -19.9}, D, 0.0, 0.0, 1.0)});
  const MemberLoads tilting(s, {disk});
  const double I = 16.0 / 45.0 * rho * std::pow(D / 2, 5);
  for (double t : {1.7, 4.1, 7.3}) {
    const Vector6 extra = tilting.generalized_force(t, at_rest()) - plain.generalized_force(t, at_rest());
    const Vector3 c(0, 0, -20), e = Vector3::UnitZ();
    const double h = 1e-3;
    const auto an = [&](const Vector3& p) { return e.dot(s->flow(p, t).acceleration); };
    const Vector3 grad((an(c + h * Vector3::UnitX()) - an(c - h * Vector3::UnitX())) / (2 * h),
                       (an(c + h * Vector3::UnitY()) - an(c - h * Vector3::UnitY())) / (2 * h), 0.0);
    const Vector3 expected = I * grad.cross(e);
    EXPECT_NEAR(extra[4], expected.y(), 0.012 * expected.norm() + 1e-6) << "t " << t;
    EXPECT_NEAR(extra[3], expected.x(), 0.012 * expected.norm() + 1e-6) << "t " << t;
    EXPECT_GT(expected.norm(), 1e-3 * I);  // the wave does tilt the fluid under the plate
  }
}

TEST(MemberLoads, HydrostaticStiffnessIsContinuousAcrossStripBoundaries) {
  const Member brace = cylinder("brace", {3.25, 0, -16.2}, {22.868, 0, 9.13}, 1.6, 1.0, 0.63, 1.0);
  const MemberLoads loads(sea(200.0, 1025.0, 1.0, 9.0, true), {brace});
  const double t = 7.3, dz = 1e-3;
  const double sin_angle = 25.33 / std::hypot(19.618, 25.33);
  const double stiffness = 1025.0 * g * pi * 1.6 * 1.6 / 4 / sin_angle;
  double worst = 0.0, previous = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    Vector6 q = Vector6::Zero();
    q[2] = -1.5 + i * dz;
    q[4] = 0.02;
    const double Fz = loads.generalized_force(t, BodyMotion<double>::from_coordinates(q, Vector6::Zero(), Vector6::Zero()))[2];
    if (i > 0) worst = std::max(worst, std::abs((previous - Fz) / dz / stiffness - 1.0));
    previous = Fz;
  }
  EXPECT_LT(worst, 0.1);
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

// Axial Froude-Krylov ("DynPre") on a fixed inclined brace in Airy waves equals the dynamic pressure integrated
// over its two end faces (Gauss quadrature over each disk; the lateral surface has no axial component).
TEST(MemberLoads, AxialFroudeKrylovOnAnInclinedBraceIsTheEndFacePressure) {
  const double rho = 1025.0, h = 200.0, T = 8.0, H = 2.0, D = 1.6;
  const double w = 2 * pi / T, k = wave_number(w, h, g), a = H / 2;
  const Vector3 A(3.0, 1.0, -16.0), B(15.0, 4.0, -5.0);
  Member brace = cylinder("brace", A, B, D, 0.0, 0.0, 0.25);  // no added mass, no drag
  const MemberLoads loads(sea(h, rho, H, T, false), {brace});
  const Vector3 e = (B - A).normalized();
  // Airy dynamic pressure at (x, z) for eta = a cos(k x - w t).
  const auto p = [&](const Vector3& r, double t) {
    return rho * g * a * std::cosh(k * (r.z() + h)) / std::cosh(k * h) * std::cos(k * r.x() - w * t);
  };
  // Two unit vectors across the axis.
  const Vector3 u = e.cross(Vector3::UnitY()).normalized(), v = e.cross(u);
  const auto disk = [&](const Vector3& centre, double t) {  // integral of p over the disk, polar Gauss-Legendre
    const double nodes[4] = {-0.8611363116, -0.3399810436, 0.3399810436, 0.8611363116};
    const double weights[4] = {0.3478548451, 0.6521451549, 0.6521451549, 0.3478548451};
    double sum = 0.0;
    const int angles = 32;
    for (int i = 0; i < 4; ++i) {
      const double r = 0.5 * (nodes[i] + 1.0) * D / 2;
      for (int j = 0; j < angles; ++j) {
        const double phi = 2 * pi * j / angles;
        sum += weights[i] * 0.5 * (D / 2) * r * (2 * pi / angles) * p(centre + r * (std::cos(phi) * u + std::sin(phi) * v), t);
      }
    }
    return sum;
  };
  double worst = 0.0, scale = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double t = T * i / 12.0;
    const Vector6 Q = loads.generalized_force(t, at_rest());
    const double V = pi * D * D / 4 * (B - A).norm();
    const double axial = Q.head<3>().dot(e) - rho * g * V * e.z();  // minus the buoyancy's axial part
    const double expected = disk(A, t) - disk(B, t);
    worst = std::max(worst, std::abs(axial - expected));
    scale = std::max(scale, std::abs(expected));
  }
  EXPECT_LT(worst / scale, 5e-3);
}

}  // namespace
}  // namespace floatdyn

namespace floatdyn {
namespace {

// The force split by term (for the paper's Fig. 9) adds up to the total load, for a moving body in waves.
TEST(MemberLoads, ComponentsAddUpToTheLoad) {
  Member plate = cylinder("column", {10, 0, -20}, {10, 0, 12}, 12.0, 1.0, 0.6, 1.3);
  plate.stations = {0, 6, 6, 32};
  plate.diameters = {24, 24, 12, 12};
  plate.added_mass.assign(4, 1.0);
  plate.drag.assign(4, 0.6);
  plate.end_added_mass.assign(4, 0.0);
  plate.end_drag.assign(4, 0.0);
  plate.heave_plate = HeavePlate{std::nullopt, 4.8};
  const MemberLoads loads(sea(200.0, 1025.0, 3.0, 9.0, true), {plate, cylinder("brace", {3, 1, -16}, {22, 4, 9}, 1.6, 1.0, 0.63, 0.9)});
  Vector6 q, v, a;
  q << 1.3, -0.4, 0.35, 0.03, -0.05, 0.1;
  v << 0.4, 0.2, -0.3, 0.01, -0.02, 0.03;
  a << -0.2, 0.1, 0.15, -0.004, 0.006, 0.002;
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q, v, a);
  const MemberLoads::Components c = loads.components(4.2, m);
  const Vector6 total = loads.generalized_force(4.2, m);
  EXPECT_LT((c.buoyancy + c.froude_krylov + c.added_mass + c.drag - total).norm(), 1e-9 * total.norm());
  EXPECT_GT(c.drag.norm(), 0.0);
  EXPECT_GT(c.added_mass.norm(), 0.0);
}

}  // namespace
}  // namespace floatdyn
