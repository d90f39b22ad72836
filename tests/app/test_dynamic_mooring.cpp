// The platform coupled to dynamic mooring lines (issue 4): the exact Jacobian of the whole problem against
// central differences, the static equilibrium against the quasi-static model, and the paper's finding that
// the quasi-static model overestimates the tension amplitude in waves (MODEL §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "src/io/model_reader.hpp"
#include "src/system/line_outputs.hpp"
#include "src/system/model_check.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/rao_study.hpp"
#include "src/system/simulation.hpp"
#include "tests/support/coupled_jacobian.hpp"
#include "tests/support/hanging_catenary.hpp"
#include "tests/support/validation_deck.hpp"

namespace floatdyn {
namespace {

ModelDescription model(const std::vector<std::string>& sets) { return validation_deck("oc4-semi-regular.yaml", sets); }

std::vector<std::string> dynamic(int elements) {
  std::vector<std::string> sets = {"mooring.model=dynamic"};
  for (int i = 0; i < 3; ++i) sets.push_back("mooring.lines[" + std::to_string(i) + "].elements=" + std::to_string(elements));
  return sets;
}

// The coupled Jacobian at a displaced, moving state of p (lines on their catenaries, every coordinate moving).
// Steps: 1e-7 relative for positions (hundreds of m); 1e-5 for the small velocities and accelerations, whose
// derivatives are small next to forces of 1e6 N and moments of 4e7 N m (rounding of the residual).
void expect_busy_coupled_jacobian_matches(CoupledSystem& p) {
  Vector6 body;
  body << 1.5, -0.4, 0.3, 0.02, 0.03, -0.01;
  const Eigen::VectorXd q = p.initial_state(body);
  const Eigen::Index n = q.size();
  Eigen::VectorXd v = 0.05 * Eigen::VectorXd::Random(n), a = 0.02 * Eigen::VectorXd::Random(n);
  v.head<6>() << 0.4, 0.1, -0.2, 0.01, -0.02, 0.005;
  testing::expect_coupled_jacobian_matches(p, 41.0, q, v, a);
}

// J = c_q dR/dq + c_v dR/dv + c_a dR/da with lines in waves: body and line blocks and both couplings.
TEST(DynamicMooring, CoupledJacobianMatchesFiniteDifferences) {
  BuiltModel m = build_model(model(dynamic(8)));
  expect_busy_coupled_jacobian_matches(*m.system);
}

// The same with stick-slip seabed friction: the bristle coordinates' rows, the friction on the lying nodes and the
// fairlead couplings (OC4's chain given a friction coefficient of 1; bristles of about half d_s).
TEST(DynamicMooring, CoupledJacobianWithStickSlipFrictionMatchesFiniteDifferences) {
  std::vector<std::string> sets = dynamic(8);
  sets.insert(sets.end(), {"mooring.line_types[0].seabed_friction=1.0",
                           "mooring.seabed.friction={model: stick_slip, stick_displacement: 0.1, slip_velocity: 0.01}"});
  BuiltModel m = build_model(model(sets));
  CoupledSystem& p = *m.system;
  ASSERT_TRUE(p.lines().has_bristles());
  EXPECT_EQ(p.size(), 6 + 3 * (3 * 7 + 2 * 7));
  EXPECT_EQ(p.coordinate_name(6 + 21 + 5), "line1.node3.bristle_2");
  expect_busy_coupled_jacobian_matches(p);
}

// A yaw release of the tank deck with stick-slip friction starts from rest: the lines settled from the still-water
// equilibrium with the lying chain held by its bristles (anchored where it lay) are in equilibrium with those
// bristles as the run's state (every row of R(0, q0, v0, 0) vanishes), the bristles carry load, and the lying
// nodes stay where they lay to within the bristles' stick (the regularised settling re-lays them by centimetres).
TEST(DynamicMooring, YawReleaseWithStickSlipStartsFromTheChainHeldWhereItLay) {
  const std::vector<std::string> sets = {"mooring.seabed.friction={model: stick_slip, stick_displacement: 0.001}"};
  BuiltModel b = build_model(validation_deck("case2-decay.yaml", sets), SeaCondition::still_water);
  CoupledSystem& p = *b.system;
  const Eigen::VectorXd settled = p.solve_equilibrium(Vector6::Zero());
  Vector6 offset = settled.head<6>();
  offset[5] += 5.0 * std::numbers::pi / 180.0;
  const auto [q0, v0] = p.solve_lines_equilibrium_held_by_friction(settled, offset);
  EXPECT_EQ(q0.head<6>(), offset);
  EXPECT_EQ(v0.head<6>(), Vector6::Zero());
  Eigen::VectorXd r(p.size());
  ASSERT_EQ(p.residual(0.0, q0, v0, Eigen::VectorXd::Zero(p.size()), r), Status::ok);
  EXPECT_LT(r.tail(p.size() - 6).cwiseAbs().maxCoeff(), 1e-9);  // N (weights of ~0.07 N a node) and m/s
  const LineAssembly& lines = p.lines();
  double largest_bristle = 0.0, largest_move = 0.0, relaid_move = 0.0;
  const Eigen::VectorXd relaid = p.solve_lines_equilibrium(offset);
  for (int k = 0; k < lines.count(); ++k) {
    const DynamicLine& l = lines.line(k);
    for (int i = 1; i < l.elements(); ++i) {
      const Eigen::Index node = lines.offset(k) + 3 * (i - 1);
      largest_bristle = std::max(largest_bristle, v0.segment<2>(lines.offset(k) + l.bristle_coordinate(i)).norm());
      if (settled[node + 2] > -1.7) continue;  // lying on the floor (z = -1.7 m) when settled
      largest_move = std::max(largest_move, (q0.segment<2>(node) - settled.segment<2>(node)).norm());
      relaid_move = std::max(relaid_move, (relaid.segment<2>(node) - settled.segment<2>(node)).norm());
    }
  }
  EXPECT_GT(largest_bristle, 0.5e-3);
  EXPECT_LE(largest_bristle, 1e-3 * (1.0 + 1e-12));
  EXPECT_LT(largest_move, 3e-3);
  EXPECT_GT(relaid_move, 1e-2);
  std::printf("yaw 5 deg: largest bristle %.3e m, lying nodes moved <= %.3e m (re-laid: %.3e m)\n", largest_bristle,
              largest_move, relaid_move);
}

TEST(DynamicMooring, StaticEquilibriumAgreesWithTheQuasiStaticModel) {
  BuiltModel qs = build_model(model({}), SeaCondition::still_water);
  BuiltModel dyn = build_model(model(dynamic(50)), SeaCondition::still_water);
  const Eigen::VectorXd a = qs.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd b = dyn.system->solve_equilibrium(Vector6::Zero());
  EXPECT_NEAR(a[2], b[2], 1e-3);  // heave (m)
  const std::vector<LineOutput> la = line_outputs(qs, 0.0, a, Eigen::VectorXd::Zero(a.size()), Eigen::VectorXd::Zero(a.size()));
  const std::vector<LineOutput> lb = line_outputs(dyn, 0.0, b, Eigen::VectorXd::Zero(b.size()), Eigen::VectorXd::Zero(b.size()));
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i) {
    EXPECT_NEAR(lb[i].fairlead_tension / la[i].fairlead_tension, 1.0, 1e-2) << la[i].name;
    EXPECT_NEAR(lb[i].anchor_tension / la[i].anchor_tension, 1.0, 1e-2) << la[i].name;
  }
}

// The OC4 deck with dynamic lines of `elements` each and a fourth line: `points` (YAML flow items) added to the
// deck's six, and `line` (one flow item) after the three OC4 lines.
std::vector<std::string> oc4_with_a_fourth_line(int elements, const std::string& points, const std::string& line) {
  std::vector<std::string> sets = {"mooring.model=dynamic"};
  sets.push_back("mooring.points=[{name: anchor1, type: fixed, position: [-837.6, 0, -200]}, "
                 "{name: anchor2, type: fixed, position: [418.8, 725.383, -200]}, "
                 "{name: anchor3, type: fixed, position: [418.8, -725.383, -200]}, "
                 "{name: fairlead1, type: body, position: [-40.868, 0, -14]}, "
                 "{name: fairlead2, type: body, position: [20.434, 35.393, -14]}, "
                 "{name: fairlead3, type: body, position: [20.434, -35.393, -14]}, " + points + "]");
  std::string lines = "mooring.lines=[";
  for (int k = 1; k <= 3; ++k) {
    const std::string n = std::to_string(k);
    lines += "{name: line" + n + ", type: chain, length: 835.5, anchor: anchor" + n + ", fairlead: fairlead" + n +
             ", elements: " + std::to_string(elements) + "}, ";
  }
  sets.push_back(lines + line + "]");
  return sets;
}

// A jumper on the platform: a fourth dynamic line, 200 m of the chain from a fixed point 140 m above the seabed to
// a platform point 120 m away and about 46 m higher, longer than span + height (the quasi-static catenary check
// refused the model). The coupled statics hangs it on the elastic catenary through its ends at the equilibrium
// pose (the closed form, to the truss's O(l^2) at 30 elements).
TEST(DynamicMooring, CoupledStaticsHangsAJumperOnItsCatenary) {
  const ModelDescription m = validation_deck(
      "oc4-semi.yaml",
      oc4_with_a_fourth_line(30, "{name: hang, type: fixed, position: [0, 140, -60]}, {name: top, type: body, position: [0, 20, -14]}",
                             "{name: jumper, type: chain, length: 200, anchor: hang, fairlead: top, elements: 30}"));
  ASSERT_EQ(m.mooring.lines.size(), 4u);
  BuiltModel built = build_model(m, SeaCondition::still_water);
  const Eigen::VectorXd q = built.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const LineOutput jumper = line_outputs(built, 0.0, q, zero, zero).at(3);
  const Vector3 top = BodyMotion<double>::from_coordinates(q.head<6>(), Vector6::Zero(), Vector6::Zero())
                          .point_position(Vector3(0.0, 20.0, -14.0));
  const Vector3 d = top - Vector3(0.0, 140.0, -60.0);
  const LineTypeDescription& chain = m.mooring.line_types.at(0);
  const double w = submerged_weight(chain, m.environment.rho, m.environment.g);
  const testing::HangingLine exact =
      testing::hanging_elastic_catenary(std::hypot(d.x(), d.y()), d.z(), 200.0, w, chain.axial_stiffness);
  const double tolerance = 1e-4 * w * 200.0;
  EXPECT_NEAR(std::hypot(jumper.fairlead_force.x(), jumper.fairlead_force.y()), exact.h, tolerance);
  EXPECT_NEAR(-jumper.fairlead_force.z(), exact.v_fairlead, tolerance);
  EXPECT_NEAR(jumper.anchor_force.z(), exact.v_anchor, tolerance);
  EXPECT_EQ(jumper.seabed_length, 0.0);
}

// A cable hanging from the platform with its lower end free (anchor_end: free): 100 m of the chain from a body point
// at (0, 20, -14) m, laid out at first towards a fixed point 80 m below and 60 m aside, clear of the seabed. The
// coupled statics lets it hang straight down below its point, carrying its whole weight in water W = w L there,
// and the platform settles by the linear prediction K^-1 dF of that load (K the model's stiffness without the
// cable: heave -W / K_33 and the roll of its moment 20 m off the centre line).
TEST(DynamicMooring, CoupledStaticsHangsAFreeEndedCableBelowItsBodyPoint) {
  std::vector<std::string> sets = {"mooring.model=dynamic"};
  for (int i = 0; i < 3; ++i) sets.push_back("mooring.lines[" + std::to_string(i) + "].elements=20");
  const ModelDescription plain = validation_deck("oc4-semi.yaml", sets);
  const ModelDescription hung = validation_deck(
      "oc4-semi.yaml",
      oc4_with_a_fourth_line(20, "{name: below, type: fixed, position: [60, 20, -94]}, {name: top, type: body, position: [0, 20, -14]}",
                             "{name: cable, type: chain, length: 100, anchor: below, fairlead: top, elements: 20, "
                             "anchor_end: free}"));
  BuiltModel with = build_model(hung, SeaCondition::still_water);
  BuiltModel without = build_model(plain, SeaCondition::still_water);
  ASSERT_TRUE(with.system->lines().line(3).free_end());
  EXPECT_EQ(with.system->coordinate_name(with.system->lines().offset(3)), "cable.node0.x");  // node 0 is free
  EXPECT_EQ(with.system->coordinate_name(with.system->lines().offset(3) + 3 * 20 - 1), "cable.node19.z");
  const Eigen::VectorXd q = with.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd q0 = without.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const LineOutput cable = line_outputs(with, 0.0, q, zero, zero).at(3);
  const Vector3 top = BodyMotion<double>::from_coordinates(q.head<6>(), Vector6::Zero(), Vector6::Zero())
                          .point_position(Vector3(0.0, 20.0, -14.0));
  const LineTypeDescription& chain = hung.mooring.line_types.at(0);
  const double W = submerged_weight(chain, hung.environment.rho, hung.environment.g) * 100.0;  // N
  EXPECT_LT((cable.fairlead_force - Vector3(0.0, 0.0, -W)).norm(), 1e-6 * W);
  EXPECT_EQ(cable.anchor_force, Vector3::Zero());
  const DynamicLine& line = with.system->lines().line(3);
  const Eigen::VectorXd x = with.system->lines().part(q, 3);
  for (int i = 0; i < line.elements(); ++i) {  // straight down below the top
    const Vector3 node = line.node_position(i, x, top);
    EXPECT_LT(std::hypot(node.x() - top.x(), node.y() - top.y()), 1e-6) << "node " << i;
    EXPECT_LT(node.z(), top.z());
  }
  EXPECT_NEAR(top.z() - line.node_position(0, x, top).z(), 100.0, 0.01);  // its length, stretched by ~1e-4 m
  // The platform: the linear prediction of the cable's load, F_z = -W and M_x = 20 m x (-W) at the point.
  Vector6 load = Vector6::Zero();
  load[2] = -W;
  load[3] = 20.0 * -W;
  const Vector6 predicted = check_model(plain).total_stiffness.fullPivLu().solve(load);
  const Vector6 settled = q.head<6>() - q0.head<6>();
  std::printf("[ cable    ] heave %.5f m (predicted %.5f), roll %.6f rad (%.6f)\n", settled[2], predicted[2], settled[3],
              predicted[3]);
  EXPECT_NEAR(settled[2] / predicted[2], 1.0, 0.02);
  EXPECT_NEAR(settled[3] / predicted[3], 1.0, 0.02);
}

// A free decay from an offset: the dynamic lines settle to the offset fairleads with the platform held there,
// so they start with the catenary tensions of the offset pose (the quasi-static model's, independently), not
// with the whole offset as stretch in their first elements; and the released run does not whip them.
TEST(DynamicMooring, DecayStartsWithTheLinesSettledAtTheOffset) {
  const auto still_model = [](const std::vector<std::string>& sets) { return validation_deck("oc4-semi.yaml", sets); };
  BuiltModel qs = build_model(still_model({}), SeaCondition::still_water);
  BuiltModel dyn = build_model(still_model(dynamic(50)), SeaCondition::still_water);
  Vector6 offset = dyn.system->solve_equilibrium(Vector6::Zero()).head<6>();
  offset[0] += 10.0;  // m of surge
  const Eigen::VectorXd b = dyn.system->solve_lines_equilibrium(offset);
  EXPECT_EQ(b.head<6>(), offset);
  Eigen::VectorXd a = qs.system->initial_state(offset);
  const std::vector<LineOutput> la = line_outputs(qs, 0.0, a, Eigen::VectorXd::Zero(a.size()), Eigen::VectorXd::Zero(a.size()));
  const std::vector<LineOutput> lb = line_outputs(dyn, 0.0, b, Eigen::VectorXd::Zero(b.size()), Eigen::VectorXd::Zero(b.size()));
  ASSERT_EQ(la.size(), lb.size());
  for (size_t i = 0; i < la.size(); ++i)
    EXPECT_NEAR(lb[i].fairlead_tension / la[i].fairlead_tension, 1.0, 1e-2) << la[i].name;

  // Released: over the first 0.25 s (the platform moves by millimetres) the tensions stay at the settled
  // values. (Before the lines were settled, a 10 m offset was all in the first elements: tens of MN.)
  std::vector<std::string> sets = dynamic(50);
  sets.insert(sets.end(), {"simulation.duration=0.25", "simulation.dt=0.05", "simulation.output_dt=0.05",
                           "simulation.initial={from_equilibrium: true, offset: [10, 0, 0, 0, 0, 0]}"});
  const RunSummary run = run_simulation(still_model(sets), RunOptions{});
  for (const LineOutput& l : lb) {
    const SignalSummary& t = run.fairlead_tension.at(l.name);
    EXPECT_NEAR(t.max / l.fairlead_tension, 1.0, 1e-2) << l.name;
    EXPECT_NEAR(t.min / l.fairlead_tension, 1.0, 1e-2) << l.name;
  }
}

// The tank model's chain at its physical EA (7.65e5 N at a 5 N pretension, strain 7e-6): the first guess on
// the catenary used to leave the elements near touchdown shorter than their length (a chord on the curve),
// slack with zero stiffness, and the first Jacobian singular. Now the line starts on a more compliant catenary
// and Newton tightens it; the tensions match the quasi-static catenary's (constraint contact: no penetration;
// no friction, which acts differently at rest in the two models).
TEST(DynamicMooring, StiffChainStaticsAgreesWithTheCatenary) {
  const auto tank_model = [](const std::string& mooring) {
    std::vector<std::string> sets = {"mooring.model=" + mooring, "mooring.line_types[0].EA=7.65e5",
                                     "mooring.line_types[0].seabed_friction=0"};
    if (mooring == "dynamic") {
      sets.push_back("mooring.seabed={contact: constraint}");
      sets.push_back("simulation.integrator=ida");  // constraint contact needs IDA (an input error otherwise)
    }
    return validation_deck("mirai-1to50.yaml", sets);
  };
  BuiltModel qs = build_model(tank_model("quasi-static"), SeaCondition::still_water);
  BuiltModel dyn = build_model(tank_model("dynamic"), SeaCondition::still_water);
  const Eigen::VectorXd a = qs.system->solve_equilibrium(Vector6::Zero());
  const Eigen::VectorXd b = dyn.system->solve_equilibrium(Vector6::Zero());
  const std::vector<LineOutput> la = line_outputs(qs, 0.0, a, Eigen::VectorXd::Zero(a.size()), Eigen::VectorXd::Zero(a.size()));
  const std::vector<LineOutput> lb = line_outputs(dyn, 0.0, b, Eigen::VectorXd::Zero(b.size()), Eigen::VectorXd::Zero(b.size()));
  ASSERT_EQ(la.size(), 6u);
  for (size_t i = 0; i < la.size(); ++i)
    EXPECT_NEAR(lb[i].fairlead_tension / la[i].fairlead_tension, 1.0, 3e-3) << la[i].name;
}

// MODEL §4: the quasi-static model overestimates the tension RAO, the dynamic one much less (line drag and
// inertia). Here: the first-harmonic amplitude of the windward line's fairlead tension in a regular wave.
TEST(DynamicMooring, QuasiStaticModelOverestimatesTheTensionAmplitude) {
  RaoSettings settings;
  settings.height = 3.0;
  settings.ramp_periods = 2;
  settings.transient_periods = 8;
  settings.fit_periods = 4;
  settings.threads = 2;
  std::vector<std::string> coarse = {"simulation.dt=0.1", "simulation.output_dt=0.5"};
  std::vector<std::string> dyn = dynamic(20);
  dyn.insert(dyn.end(), coarse.begin(), coarse.end());
  const RaoTable a = run_raos(model(coarse), {14.1}, settings);
  const RaoTable b = run_raos(model(dyn), {14.1}, settings);
  const size_t line1 = 6;  // after the six platform coordinates; line1 is the upwave line at (-837.6, 0)
  ASSERT_EQ(a.responses[line1], "line1_tension");
  const double quasi_static = a.points[0].amplitude[line1], dynamic_model = b.points[0].amplitude[line1];
  EXPECT_GT(quasi_static, 1.1 * dynamic_model) << "quasi-static " << quasi_static << " N/m, dynamic " << dynamic_model;
  // The platform's surge hardly depends on the mooring model in this wave.
  EXPECT_NEAR(b.points[0].amplitude[0] / a.points[0].amplitude[0], 1.0, 0.1);
}

}  // namespace
}  // namespace floatdyn
