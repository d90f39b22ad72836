#include "models/mooring/beam_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/mooring/line_hydrodynamics.hpp"
#include "models/structure/rotation_vector.hpp"

namespace floatdyn {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("beam line: " + what);
}

constexpr double isotropic_torsion_ratio = 1.0 / 1.3;  // GJ / EI = 1 / (1 + nu), nu = 0.3

// The horizontal unit direction from the anchor to the fairlead; for a free end, whose anchor point only sets
// the layout and may be right below the fairlead, +x when they are on one vertical.
Vector3 reference_axis(const Vector3& anchor, const Vector3& fairlead, bool free_end) {
  Vector3 d = fairlead - anchor;
  d.z() = 0.0;
  const bool vertical = !(d.norm() > 1e-9 * (1.0 + (fairlead - anchor).norm()));
  if (free_end && d.allFinite() && vertical) return Vector3::UnitX();
  require(d.allFinite() && !vertical,
          "the fairlead must not be on the anchor's vertical (the straight reference is horizontal)");
  return d.normalized();
}

// The section of a beam line's type (see the header).
BeamSection line_section(const LineType& t) {
  BeamSection s;
  s.axial_stiffness = t.axial_stiffness;
  s.shear_stiffness_y = s.shear_stiffness_z = t.axial_stiffness;
  s.bending_stiffness_y = s.bending_stiffness_z = t.bending_stiffness;
  s.torsional_stiffness =
      t.torsional_stiffness > 0.0 ? t.torsional_stiffness : isotropic_torsion_ratio * t.bending_stiffness;
  s.mass_per_length = t.mass_per_length;
  const double d2 = t.diameter * t.diameter;
  s.polar_inertia_per_length = t.mass_per_length * d2 / 8.0;
  s.inertia_y_per_length = s.inertia_z_per_length = t.mass_per_length * d2 / 16.0;
  return s;
}

// The line laid straight from the anchor along `axis`, node frames the identity, weightless (the weight in
// water is a line load), with the anchor's twist spring when both ends are pinned (a clamp holds the twist).
BeamStructure straight_structure(const DynamicLine& truss, const Vector3& axis, bool both_pinned) {
  std::vector<BeamNode> nodes;
  for (int i = 0; i < truss.nodes(); ++i) nodes.push_back({truss.anchor() + truss.arclength(i) * axis, Matrix3::Identity()});
  const Vector3 across = Vector3::UnitZ().cross(axis);
  std::vector<BeamElementSpec> elements;
  for (int e = 0; e < truss.elements(); ++e) {
    const LineType& t = truss.element_type(e);
    require(t.bending_stiffness > 0.0, "every section of a beam line needs EI > 0 (element " + std::to_string(e) + ")");
    const double beta = t.axial_damping / t.axial_stiffness;  // s
    elements.push_back({e, e + 1, line_section(t), across, RayleighCoefficients{0.0, beta}});
  }
  std::vector<BeamSpringSpec> springs;
  if (both_pinned) {
    BeamSpringSpec twist;
    twist.node_a = -1;
    twist.node_b = 0;
    twist.stiffness.bottomRightCorner<3, 3>() =
        (line_section(truss.element_type(0)).torsional_stiffness / truss.element_length(0)) * axis * axis.transpose();
    springs.push_back(twist);
  }
  const BeamMassModel mass =
      truss.settings().mass == MassModel::lumped ? BeamMassModel::lumped : BeamMassModel::consistent;
  BeamStructure structure(std::move(nodes), elements, mass, Vector3::Zero(), springs);
  for (int i = 1; i < truss.elements(); ++i)
    if (truss.point_mass(i) > 0.0) structure.add_point_mass({i, truss.point_mass(i), Matrix3::Zero()});
  return structure;
}

}  // namespace

BeamLine::BeamLine(std::vector<LineSection> sections, const Vector3& anchor, const Vector3& fairlead, Seabed seabed,
                   DynamicLineSettings settings, std::vector<LineJoint> joints, AnchorEnd anchor_end,
                   FairleadEnd fairlead_end)
    : truss_(std::move(sections), anchor, std::move(seabed), settings, std::move(joints)),
      anchor_end_(anchor_end),
      fairlead_end_(fairlead_end),
      axis_(reference_axis(anchor, fairlead, settings.free_end)),
      structure_(straight_structure(truss_, axis_,
                                    anchor_end == AnchorEnd::pinned && fairlead_end == FairleadEnd::pinned)) {
  require(truss_.seabed().contact() != SeabedContact::constraint,
          "the constraint seabed mode is not available for beam lines (use penalty)");
  require(!truss_.free_end() || (anchor_end == AnchorEnd::pinned && fairlead_end == FairleadEnd::clamped),
          "a free-ended beam line needs its fairlead clamped (with both ends free to turn nothing holds its twist)");
  const int n = elements();
  for (int i = 0; i <= n; ++i)
    for (int j = std::max(0, i - 1); j <= std::min(n, i + 1); ++j)
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          const int r = local(6 * i + a), c = local(6 * j + b);
          if (r >= 0 && c >= 0) entries_.emplace_back(r, c);
        }
  std::sort(entries_.begin(), entries_.end());
  entry_start_.assign(static_cast<size_t>(coordinates() + 1), 0);
  for (const auto& [r, c] : entries_) ++entry_start_[static_cast<size_t>(r + 1)];
  for (size_t r = 1; r < entry_start_.size(); ++r) entry_start_[r] += entry_start_[r - 1];
  // The structure's Jacobian at its straight reference state gives the sparsity every evaluation has.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(structure_.coordinates());
  for (int i = 0; i <= n; ++i) q.segment<3>(6 * i) = structure_.node(i).position;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const Eigen::SparseMatrix<double> J = structure_.jacobian(q, zero, zero, 1.0, 1.0, 1.0);
  for (int column = 0; column < J.outerSize(); ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, column); it; ++it) {
      const int row = local(static_cast<int>(it.row())), col = local(static_cast<int>(it.col()));
      structure_entries_.push_back(row >= 0 && col >= 0 ? entry(row, col) : -1);
    }
}

int BeamLine::local(int s) const {
  const int i = s / 6, c = s % 6;
  if (c >= 3)
    return i < first_rotation_node() || i > last_rotation_node() ? -1
                                                                 : translations() + 3 * (i - first_rotation_node()) + (c - 3);
  if ((i == 0 && !truss_.free_end()) || i == elements()) return -1;
  return truss_.node_coordinate(i) + c;
}

int BeamLine::entry(int row, int column) const {
  const auto first = entries_.begin() + entry_start_[static_cast<size_t>(row)];
  const auto last = entries_.begin() + entry_start_[static_cast<size_t>(row + 1)];
  const auto it = std::lower_bound(first, last, std::pair<int, int>{row, column});
  return static_cast<int>(it - entries_.begin());
}

Eigen::VectorXd BeamLine::initial_positions(const Vector3& fairlead, double rho, double g) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(coordinates());
  x.head(translations()) = truss_.initial_positions(fairlead, rho, g);
  const int n = elements();
  for (int i = first_rotation_node(); i <= last_rotation_node(); ++i) {
    const Vector3 chord = node_position(std::min(i + 1, n), x, fairlead) - node_position(std::max(i - 1, 0), x, fairlead);
    x.segment<3>(translations() + 3 * (i - first_rotation_node())) = rotation_onto(chord);
  }
  return x;
}

Vector3 BeamLine::fairlead_rotation_at_rest(const Vector3& fairlead, double rho, double g) const {
  const Eigen::VectorXd x = truss_.initial_positions(fairlead, rho, g);
  const int n = elements();
  // The profile's tangent at the fairlead to second order in the element length (the one-sided difference
  // 3 x_N - 4 x_{N-1} + x_{N-2}; with equal last elements), the last chord for a line of two elements.
  const Vector3 xn = node_position(n, x, fairlead), xm = node_position(n - 1, x, fairlead);
  const bool equal = n >= 3 && std::abs(truss_.element_length(n - 1) - truss_.element_length(n - 2)) <=
                                   1e-9 * truss_.element_length(n - 1);
  return rotation_onto(equal ? Vector3(3.0 * xn - 4.0 * xm + node_position(n - 2, x, fairlead)) : Vector3(xn - xm));
}

Vector3 BeamLine::rotation_onto(const Vector3& chord) const {
  const Vector3 t = chord.normalized();
  const Vector3 k = axis_.cross(t);
  const double angle = std::atan2(k.norm(), axis_.dot(t));
  return k.norm() > 0.0 ? Vector3(angle * k.normalized()) : Vector3::Zero();
}

void BeamLine::evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                        const PointMotion<double>& fairlead, BeamLineEvaluation& out,
                        const FairleadRotation& rotation) const {
  evaluate_impl(t, sea, x, xd, xdd, fairlead, rotation, false, 0.0, 0.0, 0.0, out);
}

void BeamLine::evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                        const PointMotion<double>& fairlead, double c_q, double c_v, double c_a,
                        BeamLineEvaluation& out, const FairleadRotation& rotation) const {
  evaluate_impl(t, sea, x, xd, xdd, fairlead, rotation, true, c_q, c_v, c_a, out);
}

void BeamLine::evaluate_impl(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                             const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                             const PointMotion<double>& fairlead, const FairleadRotation& rotation, bool jacobian,
                             double c_q, double c_v, double c_a, BeamLineEvaluation& out) const {
  const int n = elements();
  const auto nodes_count = static_cast<size_t>(n + 1);
  // The structure's coordinates: free ones from x, the ends' positions from the anchor and the fairlead.
  const int size = structure_.coordinates();
  Eigen::VectorXd q(size), v(size), a(size);
  for (int s = 0; s < size; ++s) {
    const int l = local(s);
    q[s] = l >= 0 ? x[l] : 0.0;
    v[s] = l >= 0 ? xd[l] : 0.0;
    a[s] = l >= 0 ? xdd[l] : 0.0;
  }
  if (!truss_.free_end()) q.head<3>() = anchor();
  q.segment<3>(6 * n) = fairlead.position;
  v.segment<3>(6 * n) = fairlead.velocity;
  a.segment<3>(6 * n) = fairlead.acceleration;
  if (fairlead_end_ == FairleadEnd::clamped) {
    q.segment<3>(6 * n + 3) = rotation.psi;
    v.segment<3>(6 * n + 3) = rotation.rate;
    a.segment<3>(6 * n + 3) = rotation.acceleration;
  }
  Eigen::VectorXd r;
  structure_.residual(q, v, a, r, &out.section_forces);  // the section forces from the same element pass

  out.hydrodynamic_force.assign(nodes_count, Vector3::Zero());
  out.seabed_force.assign(nodes_count, Vector3::Zero());
  if (jacobian) {
    out.jacobian.assign(entries_.size(), 0.0);
    clear_fairlead_coupling(out);
  }
  // Adds c_q K + c_v C + c_a M (3 x 3, translations of nodes i and j; K, C, M the derivatives of a load on node i
  // with respect to node j's position, velocity and acceleration) to the Jacobian, free rows and columns; the
  // blocks between the fairlead and node N-1 to the fairlead coupling.
  const auto add_block = [&](int i, int j, const Matrix3& k, const Matrix3& c, const Matrix3& m) {
    const int first = truss_.first_free_node();
    if (i < first || j < first) return;
    if (i == n || j == n) {
      add_fairlead_load_block(i == n, j == n, k, c, m, out);
      return;
    }
    const Matrix3 combined = c_q * k + c_v * c + c_a * m;
    for (int p = 0; p < 3; ++p)
      for (int s = 0; s < 3; ++s)
        out.jacobian[static_cast<size_t>(entry(truss_.node_coordinate(i) + p, truss_.node_coordinate(j) + s))] -=
            combined(p, s);
  };
  const auto position = [&](int i) -> Vector3 { return q.segment<3>(6 * i); };
  const auto velocity = [&](int i) -> Vector3 { return v.segment<3>(6 * i); };
  const auto acceleration = [&](int i) -> Vector3 { return a.segment<3>(6 * i); };

  // Weight in water, half of each element's to each node; Morison per element (the truss line's loads).
  const double rho = sea.rho(), g = sea.g();
  const bool lumped = truss_.settings().mass == MassModel::lumped;
  const double own = lumped ? 0.5 : 1.0 / 3.0, other = lumped ? 0.0 : 1.0 / 6.0;
  const bool moving_water = !(sea.waves.still() && sea.current.none());
  ElementLoad hydro;
  for (int e = 0; e < n; ++e) {
    const LineType& type = truss_.element_type(e);
    const double L = truss_.element_length(e);
    const double half_weight = 0.5 * type.weight_in_water(rho, g) * L;
    r[6 * e + 2] += half_weight;
    r[6 * (e + 1) + 2] += half_weight;
    const ElementFlow flow =
        moving_water ? sample_element_flow(sea, 0.5 * (position(e) + position(e + 1)), t, jacobian) : ElementFlow{};
    morison_element_load(type, L, rho, flow, position(e), position(e + 1), velocity(e), velocity(e + 1),
                         acceleration(e), acceleration(e + 1), own, other, jacobian, hydro);
    for (int p = 0; p < 2; ++p) {
      r.segment<3>(6 * (e + p)) -= hydro.force[static_cast<size_t>(p)];
      out.hydrodynamic_force[static_cast<size_t>(e + p)] += hydro.force[static_cast<size_t>(p)];
      if (!jacobian) continue;
      for (int s = 0; s < 2; ++s) {
        const auto up = static_cast<size_t>(p), us = static_cast<size_t>(s);
        add_block(e + p, e + s, hydro.d_position[up][us], hydro.d_velocity[up][us], hydro.d_acceleration[up][us]);
      }
    }
  }
  // Joints: weight in water of the point mass and volume (their mass is in the structure).
  for (int i = 1; i < n; ++i) r[6 * i + 2] += (truss_.point_mass(i) - rho * truss_.point_volume(i)) * g;

  // Seabed penalty and friction on the free nodes.
  const Seabed& seabed = truss_.seabed();
  for (int i = truss_.first_free_node(); i < n && seabed.contact() == SeabedContact::penalty; ++i) {
    const int behind = DynamicLine::behind_node(i);  // the chord is one-sided at a free end
    const PenaltyNodeLoad load = seabed_penalty_node_load(
        seabed.plane(), seabed.penalty_settings(), seabed.friction_velocity(), truss_.tributary_length(i),
        truss_.friction_axial(i), truss_.friction_transverse(i), position(i), velocity(i),
        position(i + 1) - position(behind), jacobian);
    r.segment<3>(6 * i) -= load.force;
    out.seabed_force[static_cast<size_t>(i)] = load.force;
    if (!jacobian) continue;
    const Matrix3 zero = Matrix3::Zero();
    add_block(i, i, load.d_position, load.d_velocity, zero);
    add_block(i, i + 1, load.d_chord, zero, zero);
    add_block(i, behind, -load.d_chord, zero, zero);
  }

  out.residual.resize(coordinates());
  for (int s = 0; s < size; ++s)
    if (const int l = local(s); l >= 0) out.residual[l] = r[s];
  out.fairlead_force = -r.segment<3>(6 * n);
  out.anchor_force = truss_.free_end() ? Vector3::Zero() : Vector3(-r.head<3>());
  // A clamped anchor's rows T(psi_0)^T m with psi_0 = 0, T = I: the world moment the clamp supplies, -m on it;
  // a clamped fairlead's T(psi_N)^T m likewise.
  out.anchor_moment = anchor_end_ == AnchorEnd::clamped ? Vector3(-r.segment<3>(3)) : Vector3::Zero();
  out.fairlead_rows = r.segment(6 * n, fairlead_coordinates());
  out.fairlead_moment = fairlead_end_ == FairleadEnd::clamped
                            ? Vector3(-(rotation_tangent_inverse<double>(rotation.psi).transpose() *
                                        Vector3(r.segment<3>(6 * n + 3))))
                            : Vector3::Zero();
  out.tension.resize(static_cast<size_t>(n));
  out.bending_moment.resize(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) {
    const BeamResultants& resultants = out.section_forces[static_cast<size_t>(e)];
    out.tension[static_cast<size_t>(e)] = resultants.force[0];
    out.bending_moment[static_cast<size_t>(e)] = std::hypot(resultants.moment[1], resultants.moment[2]);
  }
  if (!jacobian) return;
  const Eigen::SparseMatrix<double> J = structure_.jacobian(q, v, a, c_q, c_v, c_a);
  if (static_cast<size_t>(J.nonZeros()) != structure_entries_.size())
    throw std::logic_error("beam line: the structure's Jacobian changed its sparsity");
  const double* values = J.valuePtr();
  for (size_t k = 0; k < structure_entries_.size(); ++k)
    if (const int e = structure_entries_[k]; e >= 0) out.jacobian[static_cast<size_t>(e)] += values[k];
  add_fairlead_structure_blocks(q, v, a, out);
}

std::vector<int> BeamLine::fairlead_neighbours() const {
  std::vector<int> out;
  for (int s : neighbour_structure_coordinates()) out.push_back(local(s));
  return out;
}

std::vector<int> BeamLine::neighbour_structure_coordinates() const {
  const int n = elements();
  std::vector<int> out;
  for (int c = 0; c < 6; ++c) out.push_back(6 * (n - 1) + c);  // x_{N-1}, psi_{N-1}
  if (fairlead_end_ == FairleadEnd::pinned)
    for (int c = 3; c < 6; ++c) out.push_back(6 * n + c);  // psi_N
  return out;
}

void BeamLine::clear_fairlead_coupling(BeamLineEvaluation& out) const {
  const Eigen::Index e = fairlead_coordinates(), c = static_cast<Eigen::Index>(neighbour_structure_coordinates().size());
  for (Eigen::MatrixXd* m : {&out.force_d_fairlead_position, &out.force_d_fairlead_velocity,
                             &out.force_d_fairlead_acceleration})
    m->setZero(e, e);
  for (Eigen::MatrixXd* m : {&out.force_d_neighbour_position, &out.force_d_neighbour_velocity,
                             &out.force_d_neighbour_acceleration})
    m->setZero(e, c);
  for (Eigen::MatrixXd* m : {&out.neighbour_rows_d_fairlead_position, &out.neighbour_rows_d_fairlead_velocity,
                             &out.neighbour_rows_d_fairlead_acceleration})
    m->setZero(c, e);
}

// A load block between the fairlead (node N) and node N-1 (or the fairlead and itself): the load on the
// fairlead enters F = -R_N with its sign, the load on node N-1 enters that node's rows R -= load.
void BeamLine::add_fairlead_load_block(bool row_is_fairlead, bool column_is_fairlead, const Matrix3& k,
                                       const Matrix3& c, const Matrix3& m, BeamLineEvaluation& out) {
  if (row_is_fairlead && column_is_fairlead) {  // the fairlead's translations
    out.force_d_fairlead_position.topLeftCorner<3, 3>() += k;
    out.force_d_fairlead_velocity.topLeftCorner<3, 3>() += c;
    out.force_d_fairlead_acceleration.topLeftCorner<3, 3>() += m;
  } else if (row_is_fairlead) {  // the fairlead's translation rows x node N-1's position, the first neighbours
    out.force_d_neighbour_position.topLeftCorner<3, 3>() += k;
    out.force_d_neighbour_velocity.topLeftCorner<3, 3>() += c;
    out.force_d_neighbour_acceleration.topLeftCorner<3, 3>() += m;
  } else {  // node N-1's translation rows x the fairlead's position
    out.neighbour_rows_d_fairlead_position.topLeftCorner<3, 3>() -= k;
    out.neighbour_rows_d_fairlead_velocity.topLeftCorner<3, 3>() -= c;
    out.neighbour_rows_d_fairlead_acceleration.topLeftCorner<3, 3>() -= m;
  }
}

// The structure's part of the coupling: dR/dq, dR/dv, dR/da of the terms on the fairlead node (every entry in
// its rows and columns, BeamStructure::node_jacobian), split into the fairlead's rows and columns.
void BeamLine::add_fairlead_structure_blocks(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                             const Eigen::VectorXd& a, BeamLineEvaluation& out) const {
  const int fairlead = 6 * elements();
  const std::vector<int> neighbours = neighbour_structure_coordinates();
  const auto neighbour = [&](Eigen::Index s) -> int {
    for (size_t c = 0; c < neighbours.size(); ++c)
      if (neighbours[c] == s) return static_cast<int>(c);
    return -1;
  };
  const auto is_fairlead = [&](Eigen::Index s) { return s >= fairlead && s < fairlead + fairlead_coordinates(); };
  Eigen::MatrixXd* force_d_fairlead[3] = {&out.force_d_fairlead_position, &out.force_d_fairlead_velocity,
                                          &out.force_d_fairlead_acceleration};
  Eigen::MatrixXd* force_d_neighbour[3] = {&out.force_d_neighbour_position, &out.force_d_neighbour_velocity,
                                           &out.force_d_neighbour_acceleration};
  Eigen::MatrixXd* rows_d_fairlead[3] = {&out.neighbour_rows_d_fairlead_position,
                                         &out.neighbour_rows_d_fairlead_velocity,
                                         &out.neighbour_rows_d_fairlead_acceleration};
  for (int which = 0; which < 3; ++which) {
    const Eigen::SparseMatrix<double> J =
        structure_.node_jacobian(elements(), q, v, a, which == 0, which == 1, which == 2);
    for (int column = 0; column < J.outerSize(); ++column)
      for (Eigen::SparseMatrix<double>::InnerIterator it(J, column); it; ++it) {
        const Eigen::Index row = it.row(), col = it.col();
        if (is_fairlead(row) && is_fairlead(col)) {
          (*force_d_fairlead[which])(row - fairlead, col - fairlead) -= it.value();
        } else if (is_fairlead(row)) {
          if (const int c = neighbour(col); c >= 0) (*force_d_neighbour[which])(row - fairlead, c) -= it.value();
        } else if (is_fairlead(col)) {
          if (const int r = neighbour(row); r >= 0) (*rows_d_fairlead[which])(r, col - fairlead) += it.value();
        }
      }
  }
}

}  // namespace floatdyn
