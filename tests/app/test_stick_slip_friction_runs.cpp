// Stick-slip seabed friction in time integration (models/mooring/stick_slip_friction.hpp): a two-element chain
// lying on the seabed, its fairlead end pulled along the line by a slow smooth ramp, held, then pulled on. The
// free node carries the difference of the two tensions as its friction. Checked against closed forms:
//   - stick: the node's displacement is d_s G(F / (mu F_n)), G(y) = (atanh y + atan y) / 2, the monotone loading
//     curve (F / k_stick, k_stick = mu F_n / d_s, to 1 + (F / mu F_n)^4 / 5);
//   - hold: no creep (the regularised Coulomb law of the same friction cannot hold the load at all);
//   - slide: the friction plateau is mu F_n;
// with Newmark, HHT, IDA and CVODE on the same residual.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "models/mooring/dynamic_line.hpp"
#include "models/mooring/stick_slip_friction.hpp"
#include "src/io/model_description.hpp"
#include "src/system/integrator_factory.hpp"
#include "src/system/line_problem.hpp"

namespace floatdyn {
namespace {

constexpr double depth = 1.0;      // m
constexpr double length = 1.0;     // m, two elements of 0.5 m
constexpr double pretension_strain = 0.01;
constexpr double stick = 0.005;    // m, d_s
constexpr double mu = 0.5;
constexpr double hold_start = 20.0, hold_end = 60.0, slide_end = 90.0;  // s
constexpr double hold_pull = 0.007, slide_pull = 0.067;                 // m

SeaState still_water() {
  WaveSettings s;
  s.depth = depth;
  s.rho = 1000.0;
  SeaState sea;
  sea.waves = WaveField(s, {});
  return sea;
}

LineType chain() {  // the tank's 3 mm chain, made soft (EA 100 N) so that its tensions resolve mm displacements
  LineType t;
  t.diameter = 0.005;
  t.mass_per_length = 0.146;
  t.axial_stiffness = 100.0;
  t.added_mass_normal = 1.0;
  t.drag_normal = 1.2;
  t.friction_axial = mu;
  t.friction_transverse = mu;
  return t;
}

double smoothstep(double s) { return s <= 0.0 ? 0.0 : s >= 1.0 ? 1.0 : s * s * (3.0 - 2.0 * s); }

// The fairlead's pull along x (m): up to hold_pull by t = hold_start, held, then on to slide_pull by slide_end.
double pull(double t) {
  if (t <= hold_end) return hold_pull * smoothstep(t / hold_start);
  return hold_pull + (slide_pull - hold_pull) * smoothstep((t - hold_end) / (slide_end - hold_end));
}

LineProblem pulled_chain(bool stick_slip) {
  const LineType t = chain();
  const SeaState sea = still_water();
  const double w = t.weight_in_water(sea.rho(), sea.g());
  Seabed seabed = Seabed::penalty(SeabedPlane::flat(depth), SeabedPenalty::for_line(w, t.mass_per_length, 0.005), 0.01);
  if (stick_slip) {
    StickSlipFriction law;
    law.stick_displacement = stick;
    law.damping_time = stick_slip_damping_time(1.0, t.mass_per_length, w, mu, stick);
    law.slip_velocity = 1e-6;  // m/s: the pull (0.1-0.3 mm/s) is far above it, so the loading curve is G's
    seabed = seabed.with_stick_slip(law);
  }
  const Vector3 anchor(0.0, 0.0, -depth);
  const Vector3 fairlead = anchor + Vector3(length * (1.0 + pretension_strain), 0.0, 0.0);
  std::vector<double> times;
  std::vector<Vector3> positions;
  for (double s = 0.0; s <= slide_end + 1e-9; s += 0.1) {
    times.push_back(s);
    positions.push_back(fairlead + Vector3(pull(s), 0.0, 0.0));
  }
  std::vector<DrivenLine> lines;
  lines.push_back({"chain", DynamicLine({LineSection{t, length, 2}}, anchor, seabed),
                   PrescribedMotion::table(std::move(times), std::move(positions))});
  return LineProblem(std::move(lines), sea);
}

struct Sample {
  double x;         // m, the free node's position along the line
  double friction;  // N, the seabed's tangential force on it (along x)
  double normal;    // N, its normal force
};

Sample sample(LineProblem& problem, const TimeIntegrator& integrator) {
  Eigen::VectorXd r(problem.size());
  problem.residual(integrator.time(), integrator.q(), integrator.v(), integrator.a(), r);
  const LineEvaluation& ev = problem.evaluation(0);
  return {integrator.q()[0], ev.seabed_force[1].x(), ev.normal_force[1]};
}

std::unique_ptr<TimeIntegrator> integrator_for(const std::string& name, LineProblem& problem) {
  SimulationDescription sim;
  sim.integrator = name;
  sim.dt = 0.005;
  sim.ida.rtol = sim.cvode.rtol = sim.esdirk.rtol = 1e-8;
  sim.ida.length_scale = sim.cvode.length_scale = sim.esdirk.length_scale = 0.01;
  return make_integrator(sim, problem, std::vector<bool>(static_cast<size_t>(problem.size()), false));
}

TEST(StickSlipFrictionRun, AChainHeldByFrictionSticksHoldsWithoutCreepAndSlidesAtMuFn) {
  for (const std::string name : {"newmark", "hht", "ida", "cvode", "esdirk"}) {
    SCOPED_TRACE(name);
    LineProblem problem = pulled_chain(true);
    ASSERT_EQ(problem.size(), 3 + 2);  // one free node and its bristle
    const Eigen::VectorXd q0 = problem.solve_static().q;
    std::unique_ptr<TimeIntegrator> integrator = integrator_for(name, problem);
    integrator->initialise(0.0, q0, Eigen::VectorXd::Zero(problem.size()));
    const double x0 = q0[0];
    const double dt_out = 0.5;
    Sample held{}, end_of_hold{};
    double largest_plateau_error = 0.0;
    for (int k = 1; k * dt_out <= slide_end + 1e-9; ++k) {
      const double t = k * dt_out;
      integrator->advance_to(t);
      const Sample s = sample(problem, *integrator);
      if (std::abs(t - (hold_start + 5.0)) < 1e-9) held = s;
      // The table's cubic spline starts the slide a little early (its moments reach back a few knots): the hold
      // is judged to 2 s before its end, where the fairlead is still to rounding.
      if (std::abs(t - (hold_end - 2.0)) < 1e-9) end_of_hold = s;
      if (t >= hold_end + 10.0 && t <= slide_end - 10.0)  // sliding at 1-2 mm/s
        largest_plateau_error = std::max(largest_plateau_error, std::abs(-s.friction / (mu * s.normal) - 1.0));
    }
    // Stick: loaded to 0.5-0.9 of mu F_n, the displacement on the monotone loading curve.
    const double fraction = -held.friction / (mu * held.normal);
    EXPECT_GT(fraction, 0.5);
    EXPECT_LT(fraction, 0.9);
    const double expected = stick * stick_slip_loading_displacement(fraction);
    EXPECT_NEAR(held.x - x0, expected, 2e-4 * expected) << "F / k_stick = " << stick * fraction;
    // Hold: no creep over 33 s (0 for all four integrators when this was written).
    EXPECT_LT(std::abs(end_of_hold.x - held.x), 1e-12);
    // Slide: the friction is mu F_n.
    EXPECT_LT(largest_plateau_error, 2e-3);
    std::printf("%s: F / (mu F_n) %.4f, displacement %.6f m (closed form %.6f, F / k_stick %.6f), creep in the hold "
                "%.2e m, plateau within %.2e\n",
                name.c_str(), fraction, held.x - x0, expected, stick * fraction, end_of_hold.x - held.x,
                largest_plateau_error);
  }
}

// The cause of issue 12's drift: the regularised law cannot hold the load. A node needing the friction F creeps at
// v_c F / (mu F_n) (here 6 mm/s at F = 0.6 mu F_n), so during the pull it slides to where the tensions balance
// and holds nothing: the chain is re-laid, not loaded.
TEST(StickSlipFrictionRun, TheRegularisedLawHoldsNoLoad) {
  LineProblem problem = pulled_chain(false);
  ASSERT_EQ(problem.size(), 3);
  const Eigen::VectorXd q0 = problem.solve_static().q;
  std::unique_ptr<TimeIntegrator> integrator = integrator_for("newmark", problem);
  integrator->initialise(0.0, q0, Eigen::VectorXd::Zero(problem.size()));
  integrator->advance_to(hold_start + 5.0);
  const Sample held = sample(problem, *integrator);
  EXPECT_LT(std::abs(held.friction) / (mu * held.normal), 1e-3);
  EXPECT_NEAR(held.x - q0[0], 0.5 * hold_pull, 1e-3 * hold_pull);  // half the pull: the frictionless chain's
}

}  // namespace
}  // namespace floatdyn
