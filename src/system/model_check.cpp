#include "src/system/model_check.hpp"

#include <cmath>
#include <numbers>

#include "src/system/model_builder.hpp"
#include "src/system/rayleigh_setup.hpp"
#include "src/system/static_equilibrium.hpp"

namespace floatdyn {

namespace {

// -dQ/dq of one load at rest in pose q, by dual numbers.
Matrix6 load_stiffness(const BodyLoad& load, const Vector6& q) {
  Vec6<BodyDual> qd = q.cast<BodyDual>();
  for (int j = 0; j < 6; ++j) qd[j].d[j] = 1.0;
  const Vec6<BodyDual> zero = Vec6<BodyDual>::Zero();
  const Vec6<BodyDual> Q = load.generalized_force(0.0, BodyMotion<BodyDual>::from_coordinates(qd, zero, zero));
  Matrix6 K;
  for (int i = 0; i < 6; ++i) K.row(i) = -Q[i].d.transpose();
  return K;
}

Matrix6 system_matrix(SecondOrderProblem& p, const Vector6& q, double c_q, double c_a) {
  SparseMatrix J = p.pattern().make_matrix();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  p.jacobian(0.0, q, zero, zero, c_q, 0.0, c_a, J);
  return Matrix6(Eigen::MatrixXd(J));
}

}  // namespace

ModelCheck check_model(const ModelDescription& model) {
  ModelCheck c;
  BuiltModel built = build_model(model, SeaCondition::still_water);
  const MassProperties mass = built.body->mass_properties();
  c.mass = mass.mass;
  c.centre_of_gravity = mass.centre_of_gravity;
  c.equilibrium = solve_static_equilibrium(*built.system, Eigen::VectorXd::Zero(6)).q;
  const BodyMotion<double> rest = BodyMotion<double>::from_coordinates(c.equilibrium, Vector6::Zero(), Vector6::Zero());
  c.displaced_volume = built.hydrodynamics->submerged_volume(0.0, rest);
  c.strips = static_cast<int>(built.hydrodynamics->strips().size());
  c.faces = static_cast<int>(built.hydrodynamics->faces().size());
  for (const auto& load : built.body->loads()) {
    const Matrix6 K = load_stiffness(*load, c.equilibrium);
    if (load.get() == built.hydrodynamics) c.hydrostatic_stiffness = K;
    if (load.get() == built.mooring) c.mooring_stiffness = K;
    if (load->name() == "gravity") c.gravity_stiffness = K;
  }
  c.mass_matrix = system_matrix(*built.system, c.equilibrium, 0.0, 1.0);
  c.total_stiffness = system_matrix(*built.system, c.equilibrium, 1.0, 0.0);
  for (int i = 0; i < 6; ++i) {
    const double K = c.total_stiffness(i, i);
    c.natural_periods[i] = K > 0.0 ? 2.0 * std::numbers::pi * std::sqrt(c.mass_matrix(i, i) / K) : 0.0;
  }
  c.radiation_damping = model.hydro.radiation.damping;
  c.radiation_source = model.hydro.radiation.source;
  c.rayleigh_damping = rayleigh_damping_matrix(model, c.equilibrium);
  if (built.mooring) {
    const std::vector<CatenarySolution> states = built.mooring->line_states(rest);
    for (size_t i = 0; i < states.size(); ++i)
      c.lines.push_back({built.mooring->lines()[i].line.name(), std::hypot(states[i].fairlead_h, states[i].fairlead_v),
                         std::hypot(states[i].anchor_h, states[i].anchor_v), states[i].seabed_length});
  }
  return c;
}

}  // namespace floatdyn
