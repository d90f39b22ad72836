#include "src/system/line_assembly.hpp"

#include <algorithm>
#include <cmath>

namespace floatdyn {

namespace {

constexpr const char* axes[3] = {"x", "y", "z"};

// Distance (m) within which a node counts as resting on the seabed for the first contact set; and a
// tolerance that keeps a node that just touches from switching back and forth on rounding.
constexpr double contact_tolerance = 1e-6;

}  // namespace

LineAssembly::LineAssembly(std::vector<NamedLine> lines, int first_coordinate, int first_event)
    : lines_(std::move(lines)), size_(0), events_(0) {
  for (size_t k = 0; k < lines_.size(); ++k) {
    if (lines_[k].name.empty()) lines_[k].name = "line" + std::to_string(k + 1);
    offsets_.push_back(first_coordinate + size_);
    event_offsets_.push_back(first_event + events_);
    size_ += coordinates(static_cast<int>(k));
    events_ += lines_[k].line.num_events();
  }
  evaluations_.resize(lines_.size());
  beam_evaluations_.resize(lines_.size());
  positions_.resize(lines_.size());
  couplings_.resize(lines_.size());
  for (int k = 0; k < count(); ++k) {
    FairleadCoupling& c = couplings_[static_cast<size_t>(k)];
    if (const BeamLine* b = beam(k))
      for (int local : b->fairlead_neighbours()) c.coordinates.push_back(offset(k) + local);
    else
      for (int i = 0; i < 3; ++i) c.coordinates.push_back(last_node(k) + i);
    const auto m = static_cast<Eigen::Index>(c.coordinates.size());
    c.clamped = beam(k) && beam(k)->fairlead_end() == FairleadEnd::clamped;
    const Eigen::Index e = c.clamped ? 6 : 3;
    for (auto* f : {&c.force_d_position, &c.force_d_velocity, &c.force_d_acceleration}) f->setZero(e, m);
    for (auto* r : {&c.rows_d_fairlead_position, &c.rows_d_fairlead_velocity, &c.rows_d_fairlead_acceleration})
      r->setZero(m, e);
  }
}

bool LineAssembly::is_rotation(int i) const {
  for (int k = 0; k < count(); ++k)
    if (beam(k) && i >= offset(k) + beam(k)->translations() && i < offset(k) + coordinates(k)) return true;
  return false;
}

Eigen::Ref<const Eigen::VectorXd> LineAssembly::part(const Eigen::VectorXd& y, int k) const {
  return y.segment(offset(k), coordinates(k));
}

Eigen::Ref<Eigen::VectorXd> LineAssembly::part(Eigen::VectorXd& y, int k) const {
  return y.segment(offset(k), coordinates(k));
}

void LineAssembly::add_pattern_entries(std::vector<std::pair<Index, Index>>& entries) const {
  for (int k = 0; k < count(); ++k)
    for (const auto& [r, c] : pattern_entries(k)) entries.emplace_back(offset(k) + r, offset(k) + c);
}

void LineAssembly::locate(const SparsePattern& pattern) {
  for (int k = 0; k < count(); ++k) {
    std::vector<Index>& positions = positions_[static_cast<size_t>(k)];
    positions.clear();
    for (const auto& [r, c] : pattern_entries(k)) positions.push_back(pattern.position(offset(k) + r, offset(k) + c));
  }
}

void LineAssembly::evaluate(int k, double t, const SeaState& sea, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a, const PointMotion<double>& fairlead, bool jacobian,
                            double c_q, double c_v, double c_a, const FairleadRotation& rotation) {
  LineEvaluation& ev = evaluations_[static_cast<size_t>(k)];
  if (const BeamLine* b = beam(k)) {
    BeamLineEvaluation& be = beam_evaluations_[static_cast<size_t>(k)];
    if (jacobian)
      b->evaluate(t, sea, part(q, k), part(v, k), part(a, k), fairlead, c_q, c_v, c_a, be, rotation);
    else
      b->evaluate(t, sea, part(q, k), part(v, k), part(a, k), fairlead, be, rotation);
    FairleadCoupling& c = couplings_[static_cast<size_t>(k)];
    if (c.clamped) c.rows = be.fairlead_rows;
    ev.residual = be.residual;
    ev.jacobian = be.jacobian;
    ev.fairlead_force = be.fairlead_force;
    ev.anchor_force = be.anchor_force;
    ev.tension = be.tension;
    ev.damping_tension.assign(be.tension.size(), 0.0);
    ev.hydrodynamic_force = be.hydrodynamic_force;
    ev.seabed_force = be.seabed_force;
    ev.normal_force.resize(be.seabed_force.size());
    for (size_t i = 0; i < be.seabed_force.size(); ++i)
      ev.normal_force[i] = line(k).seabed().plane().normal.dot(be.seabed_force[i]);
    if (!jacobian) return;
    ev.force_d_fairlead_position = be.force_d_fairlead_position.topLeftCorner<3, 3>();
    ev.force_d_fairlead_velocity = be.force_d_fairlead_velocity.topLeftCorner<3, 3>();
    ev.force_d_fairlead_acceleration = be.force_d_fairlead_acceleration.topLeftCorner<3, 3>();
    if (c.clamped) {
      c.force_d_end_position = be.force_d_fairlead_position;
      c.force_d_end_velocity = be.force_d_fairlead_velocity;
      c.force_d_end_acceleration = be.force_d_fairlead_acceleration;
    }
    c.force_d_position = be.force_d_neighbour_position;
    c.force_d_velocity = be.force_d_neighbour_velocity;
    c.force_d_acceleration = be.force_d_neighbour_acceleration;
    c.rows_d_fairlead_position = be.neighbour_rows_d_fairlead_position;
    c.rows_d_fairlead_velocity = be.neighbour_rows_d_fairlead_velocity;
    c.rows_d_fairlead_acceleration = be.neighbour_rows_d_fairlead_acceleration;
    return;
  }
  if (!jacobian) {
    line(k).evaluate(t, sea, part(q, k), part(v, k), part(a, k), fairlead, ev);
    return;
  }
  line(k).evaluate(t, sea, part(q, k), part(v, k), part(a, k), fairlead, c_q, c_v, c_a, ev);
  FairleadCoupling& c = couplings_[static_cast<size_t>(k)];
  c.force_d_position = ev.force_d_node_position;
  c.force_d_velocity = ev.force_d_node_velocity;
  c.force_d_acceleration = ev.force_d_node_acceleration;
  c.rows_d_fairlead_position = ev.rows_d_fairlead_position;
  c.rows_d_fairlead_velocity = ev.rows_d_fairlead_velocity;
  c.rows_d_fairlead_acceleration = ev.rows_d_fairlead_acceleration;
}

void LineAssembly::evaluate_end_forces(int k, double t, const SeaState& sea, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                       const PointMotion<double>& fairlead, const FairleadRotation& rotation) {
  if (beam(k)) return evaluate(k, t, sea, q, v, a, fairlead, false, 0.0, 0.0, 0.0, rotation);
  line(k).evaluate_end_forces(t, sea, part(q, k), part(v, k), part(a, k), fairlead,
                              evaluations_[static_cast<size_t>(k)]);
}

Status LineAssembly::write_residual(int k, Eigen::VectorXd& r, std::string& error) const {
  const Eigen::VectorXd& rk = evaluation(k).residual;
  if (!rk.allFinite()) {
    error = name(k) + ": the residual is not finite (a zero-length element?)";
    return Status::recoverable;
  }
  r.segment(offset(k), rk.size()) = rk;
  return Status::ok;
}

Status LineAssembly::write_jacobian(int k, SparseMatrix& J, std::string& error) const {
  const std::vector<double>& values = evaluation(k).jacobian;
  const auto& entries = pattern_entries(k);
  const std::vector<Index>& positions = positions_[static_cast<size_t>(k)];
  for (size_t e = 0; e < values.size(); ++e) {
    if (!std::isfinite(values[e])) {
      error = "the Jacobian entry (" + coordinate_name(offset(k) + entries[e].first) + ", " +
              coordinate_name(offset(k) + entries[e].second) + ") is not finite";
      return Status::recoverable;
    }
    J.valuePtr()[positions[e]] += values[e];
  }
  return Status::ok;
}

bool LineAssembly::mark_algebraic_rows(std::vector<bool>& rows) const {
  bool any = false;
  for (int k = 0; k < count(); ++k) {
    if (beam(k)) continue;  // penalty seabed only: no algebraic rows
    const std::vector<bool> local = line(k).algebraic_rows();
    for (size_t i = 0; i < local.size(); ++i) {
      rows[static_cast<size_t>(offset(k)) + i] = local[i];
      any = any || local[i];
    }
  }
  return any;
}

void LineAssembly::events(int k, const Eigen::VectorXd& q, const Vector3& fairlead, Eigen::VectorXd& g) const {
  const int n = line(k).num_events();
  if (n == 0) return;
  line(k).events(evaluation(k), part(q, k), fairlead, g.segment(event_offsets_[static_cast<size_t>(k)], n));
}

bool LineAssembly::handle_events(const std::vector<int>& which, const std::vector<int>& direction, Eigen::VectorXd& q,
                                 Eigen::VectorXd& v) {
  bool changed = false;
  for (size_t m = 0; m < which.size(); ++m)
    for (int k = count() - 1; k >= 0; --k) {
      const int first = event_offsets_[static_cast<size_t>(k)];
      if (which[m] < first) continue;
      const int node = which[m] - first + line(k).first_free_node();  // events are per free node
      changed = line(k).handle_event(node, direction[m], part(q, k), part(v, k)) || changed;
      break;
    }
  return changed;
}

std::string LineAssembly::coordinate_name(int i) const {
  for (int k = count() - 1; k >= 0; --k)
    if (i >= offset(k) && i < offset(k) + coordinates(k)) {
      const int local = i - offset(k);
      if (beam(k) && local >= beam(k)->translations()) {  // rotation vectors of nodes 0..N (1..N: clamped anchor)
        const int r = local - beam(k)->translations();
        return name(k) + ".node" + std::to_string(r / 3 + beam(k)->first_rotation_node()) + ".psi_" + axes[r % 3];
      }
      if (!beam(k) && local >= line(k).node_coordinates()) {  // stick-slip bristles, 2 per free node
        const int b = local - line(k).node_coordinates();
        return name(k) + ".node" + std::to_string(b / 2 + line(k).first_free_node()) + ".bristle_" +
               std::to_string(b % 2 + 1);
      }
      const int first = line(k).first_free_node();  // node 0 is free only on a free-ended line
      return name(k) + ".node" + std::to_string(local / 3 + first) + "." + axes[local % 3];
    }
  return {};
}

void LineAssembly::place_on_catenary(int k, const Vector3& fairlead, double rho, double g, Eigen::VectorXd& q) const {
  part(q, k) = beam(k) ? beam(k)->initial_positions(fairlead, rho, g) : line(k).initial_positions(fairlead, rho, g);
}

void LineAssembly::hold_nodes_near_seabed(int k, const Eigen::VectorXd& q, const Vector3& fairlead) {
  if (line(k).seabed().contact() == SeabedContact::constraint)
    line(k).hold_nodes_near_seabed(part(q, k), fairlead, contact_tolerance);
}

bool LineAssembly::update_contacts(int k, const Eigen::VectorXd& q, const Vector3& fairlead) {
  DynamicLine& l = line(k);
  if (l.seabed().contact() != SeabedContact::constraint) return false;
  const LineEvaluation& ev = evaluation(k);
  double scale = 1.0;
  for (double f : ev.normal_force) scale = std::max(scale, std::abs(f));
  bool changed = false;
  for (int i = 1; i < l.elements(); ++i) {
    if (l.contacts().held(i) && ev.normal_force[static_cast<size_t>(i)] < -1e-9 * scale) {
      l.release(i);
      changed = true;
    } else if (!l.contacts().held(i) &&
               l.seabed().plane().distance(l.node_position(i, part(q, k), fairlead)) < -contact_tolerance) {
      l.hold(i);
      changed = true;
    }
  }
  return changed;
}

void LineAssembly::copy_contacts_from(const LineAssembly& other) {
  for (int k = 0; k < count() && k < other.count(); ++k)
    for (int i = 1; i < line(k).elements(); ++i) {
      if (other.line(k).contacts().held(i))
        line(k).hold(i);
      else
        line(k).release(i);
    }
}

}  // namespace floatdyn

namespace floatdyn {

bool LineAssembly::has_bristles() const {
  for (int k = 0; k < count(); ++k)
    if (!beam(k) && line(k).has_bristles()) return true;
  return false;
}

std::vector<int> LineAssembly::bristle_coordinates() const {
  std::vector<int> out;
  for (int k = 0; k < count(); ++k)
    if (!beam(k) && line(k).has_bristles())
      for (int i = line(k).node_coordinates(); i < line(k).coordinates(); ++i) out.push_back(offset(k) + i);
  return out;
}

void LineAssembly::anchor_bristles(const Eigen::VectorXd& q) {
  for (int k = 0; k < count(); ++k)
    if (!beam(k)) line(k).anchor_bristles(part(q, k));
}

void LineAssembly::release_bristle_anchors() {
  for (int k = 0; k < count(); ++k) line(k).release_bristle_anchors();
}

void LineAssembly::write_anchored_bristles(const Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  for (int k = 0; k < count(); ++k)
    if (!beam(k) && line(k).has_bristles()) {
      const Eigen::VectorXd z = line(k).anchored_bristles(part(q, k));
      v.segment(offset(k) + line(k).node_coordinates(), z.size()) = z;
    }
}

}  // namespace floatdyn
