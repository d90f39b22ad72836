#include "src/system/model_check.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "src/system/line_outputs.hpp"
#include "src/system/linearisation.hpp"
#include "src/system/model_builder.hpp"
#include "src/system/model_statics.hpp"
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

// The mode's DOF with the largest share of kinetic energy phi_i M_ii phi_i, and phi scaled so that it is 1.
CoupledMode normalised_mode(double period, const Vector6& phi, const Matrix6& M) {
  CoupledMode m;
  m.period = period;
  Vector6 energy;
  for (int i = 0; i < 6; ++i) energy[i] = phi[i] * M(i, i) * phi[i];
  energy.maxCoeff(&m.dominant_dof);
  m.shape = phi / phi[m.dominant_dof];
  return m;
}

// Eigenmodes of K phi = w^2 (M + A) phi, real parts, sorted by dominant DOF. A coordinate f without restoring
// stiffness (its row and column of K zero) is a mode of infinite period; the others solve
// K_rr phi_r = w^2 (M_rr - M_rf M_ff^-1 M_fr) phi_r with phi_f = -M_ff^-1 M_fr phi_r (the free coordinates
// follow by inertia alone). K is not exactly symmetric: the mooring and hydrostatic moments of a displaced body
// are not.
std::vector<CoupledMode> coupled_modes(const Matrix6& M, const Matrix6& K, const std::vector<int>& unrestrained) {
  std::vector<int> restrained;
  for (int i = 0; i < 6; ++i)
    if (std::find(unrestrained.begin(), unrestrained.end(), i) == unrestrained.end()) restrained.push_back(i);
  const Eigen::Index nr = static_cast<Eigen::Index>(restrained.size());
  const Eigen::Index nf = 6 - nr;
  std::vector<CoupledMode> modes;
  for (int f : unrestrained) modes.push_back(normalised_mode(INFINITY, Vector6::Unit(f), M));
  if (nr > 0) {
    const auto block = [&](const std::vector<int>& rows, const std::vector<int>& cols, const Matrix6& A) {
      Eigen::MatrixXd out(rows.size(), cols.size());
      for (size_t i = 0; i < rows.size(); ++i)
        for (size_t j = 0; j < cols.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = A(rows[i], cols[j]);
      return out;
    };
    Eigen::MatrixXd follow = Eigen::MatrixXd::Zero(nf, nr);  // phi_f = follow phi_r
    Eigen::MatrixXd mass = block(restrained, restrained, M);
    if (nf > 0) {
      follow = -block(unrestrained, unrestrained, M).lu().solve(block(unrestrained, restrained, M));
      mass += block(restrained, unrestrained, M) * follow;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> solver(mass.lu().solve(block(restrained, restrained, K)));
    for (Eigen::Index k = 0; k < nr; ++k) {
      const double w2 = solver.eigenvalues()[k].real();
      const Eigen::VectorXd phi_r = solver.eigenvectors().col(k).real();
      const Eigen::VectorXd phi_f = follow * phi_r;
      Vector6 phi = Vector6::Zero();
      for (Eigen::Index i = 0; i < nr; ++i) phi[restrained[static_cast<size_t>(i)]] = phi_r[i];
      for (Eigen::Index i = 0; i < nf; ++i) phi[unrestrained[static_cast<size_t>(i)]] = phi_f[i];
      modes.push_back(normalised_mode(w2 > 0.0 ? 2.0 * std::numbers::pi / std::sqrt(w2) : 0.0, phi, M));
    }
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const CoupledMode& a, const CoupledMode& b) { return a.dominant_dof < b.dominant_dof; });
  return modes;
}

}  // namespace

namespace {

// "state space: 8 DOF pairs, 150 states, fit error at most 0.49 % of max |K| (order 9-29)" or the convolution's.
std::string radiation_memory_summary(const CoupledSystem& system, const ModelDescription& model) {
  const PlatformRadiation& r = system.radiation();
  std::ostringstream out;
  if (r.states) {
    double worst = 0.0;
    int low = 1 << 30, high = 0;
    for (const RadiationMemoryPair& p : r.states->pairs()) {
      worst = std::max(worst, p.fit.error);
      low = std::min(low, p.fit.order());
      high = std::max(high, p.fit.order());
    }
    out << "state space: " << r.states->pairs().size() << " DOF pairs, " << r.states->state_count()
        << " states, fit error at most " << std::setprecision(3) << 100.0 * worst << " % of max |K| (orders " << low
        << "-" << high << ")";
  } else if (r.convolution) {
    out << "convolution: kernels over " << r.convolution->support() << " s at " << model.potential_flow.convolution_dt
        << " s";
  } else if (model.potential_flow.enabled) {
    out << "none";
  }
  return out.str();
}

}  // namespace

ModelCheck check_model(const ModelDescription& model) {
  ModelCheck c;
  BuiltModel built = build_model(model, SeaCondition::still_water);
  const MassProperties mass = built.body->mass_properties();
  c.mass = mass.mass;
  c.centre_of_gravity = mass.centre_of_gravity;
  const Eigen::VectorXd state = model_equilibrium(model, built);
  c.equilibrium = state.head<6>();
  const BodyMotion<double> rest = BodyMotion<double>::from_coordinates(c.equilibrium, Vector6::Zero(), Vector6::Zero());
  c.displaced_volume = built.hydrodynamics->submerged_volume(0.0, rest);
  c.strips = static_cast<int>(built.hydrodynamics->strips().size());
  c.faces = static_cast<int>(built.hydrodynamics->faces().size());
  for (const auto& load : built.body->loads()) {
    const Matrix6 K = load_stiffness(*load, c.equilibrium);
    // With potential flow the hydrostatics are the .hst's (linear_hydrostatics) or the potential_flow members'
    // (potential_flow_member_hydrostatics) beside the strips of the others.
    if (load.get() == built.hydrodynamics || load->name() == "linear_hydrostatics" ||
        load->name() == "potential_flow_member_hydrostatics")
      c.hydrostatic_stiffness += K;
    if (load.get() == built.mooring) c.mooring_stiffness = K;
    if (load->name() == "gravity") c.gravity_stiffness = K;
  }
  c.radiation_memory = radiation_memory_summary(*built.system, model);
  c.mass_matrix = platform_mass(*built.system, state, built.system->structure().coordinates());
  c.total_stiffness = platform_stiffness(*built.system, state);
  if (!built.mooring && built.system->lines().count() > 0)
    c.mooring_stiffness = c.total_stiffness - c.hydrostatic_stiffness - c.gravity_stiffness;
  c.unrestrained = built.system->unrestrained();
  for (int i = 0; i < 6; ++i) {
    const double K = c.total_stiffness(i, i);
    c.natural_periods[i] = K > 0.0 ? 2.0 * std::numbers::pi * std::sqrt(c.mass_matrix(i, i) / K) : 0.0;
  }
  for (int i : c.unrestrained) c.natural_periods[i] = INFINITY;
  c.coupled_modes = coupled_modes(c.mass_matrix, c.total_stiffness, c.unrestrained);
  c.radiation_damping = model.hydro.radiation.damping;
  c.radiation_source = model.hydro.radiation.source;
  c.rayleigh_damping = rayleigh_damping_matrix(model, state);
  if (const StructureAssembly& s = built.system->structure(); s.present()) {
    for (int i = 0; i < s.structure().nodes(); ++i) c.structure_mass += s.structure().node_mass(i);
    c.structure_displaced_volume = s.hydrodynamics().displaced_volume(s.structure());
    for (const SubmergedElement& e : s.hydrodynamics().elements()) c.structure_piercing_elements += e.surface_piercing;
    c.structure_submerged_elements = static_cast<int>(s.hydrodynamics().elements().size());
    c.structure_modes = structure_modes(*built.system, state, 12);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(state.size());
  for (const LineOutput& l : line_outputs(built, 0.0, state, zero, zero)) {
    LineCheck check;
    check.name = l.name;
    check.fairlead_tension = l.fairlead_tension;
    check.anchor_tension = l.anchor_tension;
    check.seabed_length = l.seabed_length;
    check.anchor_moment = l.anchor_moment.norm();
    check.fairlead_moment = l.fairlead_moment.norm();
    c.lines.push_back(check);
  }
  const LineAssembly& dynamic = built.system->lines();
  for (LineCheck& l : c.lines)
    for (int k = 0; k < dynamic.count(); ++k) {
      if (dynamic.name(k) != l.name) continue;
      const DynamicLine& line = dynamic.line(k);
      const LineType& type = line.element_type(0);  // the application builds one section per line
      l.elements = line.elements();
      l.element_length = line.element_length(0);
      l.axial_damping = type.axial_damping;
      l.axial_damping_ratio = axial_damping_ratio(type, l.element_length);
      l.axial_mode_frequency =
          2.0 / l.element_length * std::sqrt(type.axial_stiffness / type.mass_per_length) / (2.0 * std::numbers::pi);
      if (line.free_end()) l.anchor_end = "free";
      if (const BeamLine* beam = dynamic.beam(k)) {
        l.bending_stiffness = type.bending_stiffness;
        l.anchor_end = line.free_end() ? "free" : beam->anchor_end() == AnchorEnd::clamped ? "clamped" : "pinned";
        l.fairlead_end = beam->fairlead_end() == FairleadEnd::clamped ? "clamped" : "pinned";
      }
    }
  return c;
}

}  // namespace floatdyn
