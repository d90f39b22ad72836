#include "src/system/coupled_system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "src/system/clamp_kinematics.hpp"
#include "src/system/static_equilibrium.hpp"

namespace floatdyn {

namespace {

constexpr std::array<const char*, body_dofs> labels = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr int max_contact_updates = 50;

LineAssembly assemble(std::vector<AttachedLine>& lines, std::vector<Vector3>& fairleads) {
  std::vector<NamedLine> named;
  for (AttachedLine& l : lines) {
    fairleads.push_back(l.fairlead);
    named.push_back(std::move(l.line));
  }
  return LineAssembly(std::move(named), body_dofs, 0);
}

BodyMotion<double> body_motion(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  return BodyMotion<double>::from_coordinates(q.head<6>(), v.head<6>(), a.head<6>());
}

// The fairlead's prescribed coordinates E (its position, and for a clamped beam line its node's rotation vector)
// and their rates as dual functions of the body's coordinates.
struct EndMotion {
  Eigen::Matrix<BodyDual, Eigen::Dynamic, 1> q, v, a;
};

EndMotion end_motion(const BodyMotion<BodyDual>& md, const Vector3& fairlead, const FairleadCoupling& coupling) {
  EndMotion e;
  if (coupling.clamped) {
    Vec6<BodyDual> qc, vc, ac;
    clamp_coordinates<BodyDual>(md, fairlead, coupling.frame, qc, vc, ac);
    e.q = qc;
    e.v = vc;
    e.a = ac;
  } else {
    const PointMotion<BodyDual> p = md.point(fairlead);
    e.q = p.position;
    e.v = p.velocity;
    e.a = p.acceleration;
  }
  return e;
}

// value_i + sum_j (d_q(i, j) E_j.d + d_v(i, j) E'_j.d + d_a(i, j) E''_j.d): the quantity whose partials in E, E'
// and E'' are d_q, d_v, d_a (|value| x |E|), composed with E's dual motion in the body's coordinates.
template <class Partials>
BodyDual composed_end_entry(double value, const Partials& d_q, const Partials& d_v, const Partials& d_a, Eigen::Index i,
                            const EndMotion& end) {
  BodyDual out(value);
  for (Eigen::Index j = 0; j < end.q.size(); ++j)
    out.d += d_q(i, j) * end.q[j].d + d_v(i, j) * end.v[j].d + d_a(i, j) * end.a[j].d;
  return out;
}

template <int Rows, class Partials>
Eigen::Matrix<BodyDual, Rows, 1> composed_end(const Eigen::Matrix<double, Rows, 1>& value, const Partials& d_q,
                                              const Partials& d_v, const Partials& d_a, const EndMotion& end) {
  Eigen::Matrix<BodyDual, Rows, 1> out;
  for (Eigen::Index i = 0; i < Rows; ++i) out[i] = composed_end_entry(value[i], d_q, d_v, d_a, i, end);
  return out;
}

}  // namespace

CoupledSystem::CoupledSystem(std::shared_ptr<const RigidBody> body, std::shared_ptr<const SeaState> sea,
                             std::vector<AttachedLine> lines, PlatformRadiation radiation,
                             std::optional<ClampedStructure> structure)
    : body_(std::move(body)), sea_(std::move(sea)), radiation_(std::move(radiation)) {
  if (!lines.empty() && !sea_) throw std::invalid_argument("CoupledSystem: dynamic lines need a sea state");
  lines_ = assemble(lines, fairleads_);
  // A clamped fairlead holds the line's departure direction at rest (the body at its reference pose).
  const BodyMotion<double> rest = BodyMotion<double>::from_coordinates(Vector6::Zero(), Vector6::Zero(), Vector6::Zero());
  for (int k = 0; k < lines_.count(); ++k)
    if (lines_.clamped_fairlead(k))
      lines_.set_fairlead_frame(k, rotation_from_vector<double>(lines_.beam(k)->fairlead_rotation_at_rest(
                                       rest.point_position(fairleads_[static_cast<size_t>(k)]), sea_->rho(), sea_->g())));
  if (structure) structure_ = StructureAssembly(std::move(*structure), body_dofs + lines_.size(), sea_);
  radiation_offset_ = body_dofs + lines_.size() + structure_.size();
  size_ = radiation_offset_ + radiation_.state_count();
  std::vector<std::pair<Index, Index>> entries;
  for (Index r = 0; r < body_dofs; ++r)
    for (Index c = 0; c < body_dofs; ++c) entries.emplace_back(r, c);
  lines_.add_pattern_entries(entries);
  structure_.add_pattern_entries(entries);
  for (int k = 0; k < lines_.count(); ++k)
    for (Index n : lines_.fairlead_coupling(k).coordinates)
      for (Index b = 0; b < body_dofs; ++b) {
        entries.emplace_back(n, b);
        entries.emplace_back(b, n);
      }
  add_radiation_pattern(entries);
  pattern_ = SparsePattern(size_, std::move(entries));
  lines_.locate(pattern_);
}

std::vector<bool> CoupledSystem::angle_coordinates() const {
  std::vector<bool> angle(static_cast<size_t>(size()), false);
  for (int i = 3; i < body_dofs; ++i) angle[static_cast<size_t>(i)] = true;
  for (int i = body_dofs; i < radiation_offset_; ++i)
    angle[static_cast<size_t>(i)] = lines_.is_rotation(i) || structure_.is_rotation(i);
  if (radiation_.states)  // a state of pair (i, j) is v_j times seconds (with_unit_input): an angle for j >= 3
    for (std::size_t p = 0; p < radiation_.states->pairs().size(); ++p) {
      const RadiationMemoryPair& pair = radiation_.states->pairs()[p];
      for (int k = 0; k < pair.fit.order(); ++k)
        angle[static_cast<size_t>(radiation_offset_ + radiation_.states->offset(p) + k)] = pair.j >= 3;
    }
  return angle;
}

void CoupledSystem::add_radiation_pattern(std::vector<std::pair<Index, Index>>& entries) const {
  if (!radiation_.states) return;
  const RadiationStateSpace& ss = *radiation_.states;
  for (std::size_t p = 0; p < ss.pairs().size(); ++p) {
    const RadiationMemoryPair& pair = ss.pairs()[p];
    const Index o = radiation_offset_ + ss.offset(p), n = pair.fit.order();
    for (Index r = o; r < o + n; ++r) {
      for (Index c = o; c < o + n; ++c) entries.emplace_back(r, c);
      entries.emplace_back(r, pair.j);  // z' = A z + B v_j
      entries.emplace_back(pair.i, r);  // F_i = -C z
    }
  }
}

Vector6 CoupledSystem::radiation_force(double t, const Eigen::VectorXd& v) const {
  Vector6 f = Vector6::Zero();
  if (radiation_.states) f += radiation_.states->force(v.segment(radiation_offset_, radiation_.state_count()));
  if (radiation_.convolution) f += radiation_.convolution->force(t, v.head<6>());
  return f;
}

// The radiation memory's entries of J: rows p: c_a I - c_v A (p columns), -c_v B (v_j column); body row i: +c_v C
// (p columns); the convolution's -c_v dF/dv in the body block.
void CoupledSystem::add_radiation_jacobian(double t, double c_v, double c_a, SparseMatrix& J) const {
  if (radiation_.states) {
    const RadiationStateSpace& ss = *radiation_.states;
    for (std::size_t p = 0; p < ss.pairs().size(); ++p) {
      const RadiationMemoryPair& pair = ss.pairs()[p];
      const Index o = radiation_offset_ + ss.offset(p), n = pair.fit.order();
      for (Index r = 0; r < n; ++r) {
        for (Index c = 0; c < n; ++c) add_to_pattern(J, o + r, o + c, (r == c ? c_a : 0.0) - c_v * pair.fit.A(r, c));
        add_to_pattern(J, o + r, pair.j, -c_v * pair.fit.B[r]);
        add_to_pattern(J, pair.i, o + r, c_v * pair.fit.C[r]);
      }
    }
  }
  if (radiation_.convolution) {
    const Matrix6 dF = radiation_.convolution->velocity_jacobian(t);
    for (int i = 0; i < body_dofs; ++i)
      for (int j = 0; j < body_dofs; ++j)
        if (dF(i, j) != 0.0) add_to_pattern(J, i, j, -c_v * dF(i, j));
  }
}

void CoupledSystem::accept_state(double t, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& v,
                                 const Eigen::VectorXd& /*a*/) {
  if (radiation_.convolution) radiation_.convolution->commit(t, v.head<6>());
}

const char* CoupledSystem::coordinate_label(int i) { return labels.at(static_cast<size_t>(i)); }

std::string CoupledSystem::coordinate_name(int i) const {
  if (i >= 0 && i < body_dofs) return std::string("platform.") + labels[static_cast<size_t>(i)];
  if (radiation_.states && i >= radiation_offset_ && i < size_) {  // platform.radiation.<i>_<j>.<k>
    const RadiationStateSpace& ss = *radiation_.states;
    for (std::size_t p = ss.pairs().size(); p-- > 0;)
      if (i - radiation_offset_ >= ss.offset(p))
        return std::string("platform.radiation.") + labels[static_cast<size_t>(ss.pairs()[p].i)] + "_" +
               labels[static_cast<size_t>(ss.pairs()[p].j)] + "." + std::to_string(i - radiation_offset_ - ss.offset(p));
  }
  if (const std::string part = structure_.coordinate_name(i); !part.empty()) return part;
  const std::string line = lines_.coordinate_name(i);
  return line.empty() ? SecondOrderProblem::coordinate_name(i) : line;
}

Status CoupledSystem::fail(const std::exception& e) {
  last_error_ = e.what();
  return Status::recoverable;
}

PointMotion<double> CoupledSystem::fairlead_motion(int k, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                   const Eigen::VectorXd& a) const {
  return body_motion(q, v, a).point(fairleads_[static_cast<size_t>(k)]);
}

FairleadRotation CoupledSystem::fairlead_rotation(int k, const BodyMotion<double>& m) const {
  if (!lines_.clamped_fairlead(k)) return {};
  Vector6 qc, vc, ac;
  clamp_coordinates<double>(m, fairleads_[static_cast<size_t>(k)], lines_.fairlead_coupling(k).frame, qc, vc, ac);
  return {qc.tail<3>(), vc.tail<3>(), ac.tail<3>()};
}

Status CoupledSystem::evaluate_all_lines(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                         const Eigen::VectorXd& a, bool jacobian, double c_q, double c_v,
                                         double c_a) {
  try {
    const BodyMotion<double> m = body_motion(q, v, a);
    for (int k = 0; k < lines_.count(); ++k)
      lines_.evaluate(k, t, *sea_, q, v, a, m.point(fairleads_[static_cast<size_t>(k)]), jacobian, c_q, c_v, c_a,
                      fairlead_rotation(k, m));
  } catch (const std::exception& e) {
    return fail(e);
  }
  return Status::ok;
}

Status CoupledSystem::evaluate_lines(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     const Eigen::VectorXd& a) {
  return evaluate_all_lines(t, q, v, a, false, 0.0, 0.0, 0.0);
}

Status CoupledSystem::evaluate_line_end_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                               const Eigen::VectorXd& a) {
  try {
    const BodyMotion<double> m = body_motion(q, v, a);
    for (int k = 0; k < lines_.count(); ++k)
      lines_.evaluate_end_forces(k, t, *sea_, q, v, a, m.point(fairleads_[static_cast<size_t>(k)]),
                                 fairlead_rotation(k, m));
  } catch (const std::exception& e) {
    return fail(e);
  }
  return Status::ok;
}

Status CoupledSystem::residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& a, Eigen::VectorXd& r) {
  Vector6 rb;
  try {
    rb = body_->residual<double>(t, q.head<6>(), v.head<6>(), a.head<6>());
  } catch (const std::exception& e) {
    return fail(e);
  }
  if (lines_.count() > 0) {
    if (const Status s = evaluate_all_lines(t, q, v, a, false, 0.0, 0.0, 0.0); s != Status::ok) return s;
    const BodyMotion<double> m = body_motion(q, v, a);
    for (int k = 0; k < lines_.count(); ++k) {
      const Vector3& fairlead = fairleads_[static_cast<size_t>(k)];
      if (const FairleadCoupling& c = lines_.fairlead_coupling(k); c.clamped)  // body rows += Phi^T r_E
        rb += clamp_generalized_force<double>(m, fairlead, c.frame, c.rows);
      else
        rb -= m.generalized_force(m.point_position(fairlead), lines_.evaluation(k).fairlead_force);
      if (const Status s = lines_.write_residual(k, r, last_error_); s != Status::ok) return s;
    }
  }
  if (structure_.present()) {
    try {
      rb += structure_.residual(t, q, v, a, r);
    } catch (const std::exception& e) {
      return fail(e);
    }
  }
  if (radiation_.states || radiation_.convolution) {
    rb -= radiation_force(t, v);
    if (radiation_.states) {
      const int n = radiation_.state_count(), o = radiation_offset_;
      r.segment(o, n) = a.segment(o, n) - radiation_.states->state_rate(v.segment(o, n), v.head<6>());
    }
  }
  r.head<6>() = rb;
  if (!r.allFinite()) {
    last_error_ = "the residual is not finite";
    return Status::recoverable;
  }
  return Status::ok;
}

Status CoupledSystem::jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               const Eigen::VectorXd& a, double c_q, double c_v, double c_a,
                               SparseMatrix& J) {
  if (lines_.count() > 0)
    if (const Status s = evaluate_all_lines(t, q, v, a, true, c_q, c_v, c_a); s != Status::ok) return s;
  Vec6<BodyDual> qd, vd, ad;
  for (int j = 0; j < body_dofs; ++j) {
    qd[j] = BodyDual(q[j]);
    vd[j] = BodyDual(v[j]);
    ad[j] = BodyDual(a[j]);
    qd[j].d[j] = c_q;
    vd[j].d[j] = c_v;
    ad[j].d[j] = c_a;
  }
  Vec6<BodyDual> rd;
  try {
    rd = body_->residual<BodyDual>(t, qd, vd, ad);
  } catch (const std::exception& e) {
    return fail(e);
  }
  const BodyMotion<BodyDual> md = BodyMotion<BodyDual>::from_coordinates(qd, vd, ad);
  const BodyMotion<double> m = body_motion(q, v, a);
  for (int k = 0; k < lines_.count(); ++k) {
    const LineEvaluation& ev = lines_.evaluation(k);
    const Vector3& fairlead = fairleads_[static_cast<size_t>(k)];
    const FairleadCoupling& coupling = lines_.fairlead_coupling(k);
    const EndMotion end = end_motion(md, fairlead, coupling);
    // Body rows x body columns: the line's force (and a clamp's moment) on the body through the fairlead's motion.
    if (coupling.clamped) {  // rd += Phi^T r_E, r_E = -F
      const Vec6<BodyDual> F = composed_end<6>(Vector6(-coupling.rows), coupling.force_d_end_position,
                                               coupling.force_d_end_velocity, coupling.force_d_end_acceleration, end);
      rd += clamp_generalized_force<BodyDual>(md, fairlead, coupling.frame, Vec6<BodyDual>(-F));
    } else {
      const Vec3<BodyDual> F = composed_end<3>(ev.fairlead_force, ev.force_d_fairlead_position,
                                               ev.force_d_fairlead_velocity, ev.force_d_fairlead_acceleration, end);
      rd -= md.generalized_force(md.point_position(fairlead), F);
    }
    const Vector3 r_f = m.point_position(fairlead);
    for (size_t c = 0; c < coupling.coordinates.size(); ++c) {
      const Index column = coupling.coordinates[c];
      const auto e = static_cast<Eigen::Index>(c);
      // Line rows x body columns: the rows next to the fairlead through the fairlead's motion.
      const BodyDual row = composed_end_entry(0.0, coupling.rows_d_fairlead_position, coupling.rows_d_fairlead_velocity,
                                              coupling.rows_d_fairlead_acceleration, e, end);
      for (int j = 0; j < body_dofs; ++j) add_to_pattern(J, column, j, row.d[j]);
      // Body rows x those coordinates' columns: the force's partials, projected like the force (and a clamp's
      // moment rows like a moment: Phi^T, linear in the rows).
      const Eigen::VectorXd dF = c_q * coupling.force_d_position.col(e) + c_v * coupling.force_d_velocity.col(e) +
                                 c_a * coupling.force_d_acceleration.col(e);
      const Vector6 dQ = coupling.clamped ? clamp_generalized_force<double>(m, fairlead, coupling.frame, Vector6(dF))
                                          : m.generalized_force(r_f, Vector3(dF));
      for (int i = 0; i < body_dofs; ++i) add_to_pattern(J, i, column, -dQ[i]);
    }
    if (const Status s = lines_.write_jacobian(k, J, last_error_); s != Status::ok) return s;
  }
  if (structure_.present()) {
    try {
      rd += structure_.jacobian(t, q, v, a, c_q, c_v, c_a, qd, vd, ad, J);
    } catch (const std::exception& e) {
      return fail(e);
    }
  }
  for (int i = 0; i < body_dofs; ++i)
    for (int j = 0; j < body_dofs; ++j) {
      const double value = rd[i].d[j];
      if (!std::isfinite(value)) {
        last_error_ = "the Jacobian entry (" + coordinate_name(i) + ", " + coordinate_name(j) + ") is not finite";
        return Status::recoverable;
      }
      add_to_pattern(J, i, j, value);
    }
  add_radiation_jacobian(t, c_v, c_a, J);
  return Status::ok;
}

std::vector<bool> CoupledSystem::algebraic_rows() const {
  std::vector<bool> rows(static_cast<size_t>(size_), false);
  return lines_.mark_algebraic_rows(rows) ? rows : std::vector<bool>{};
}

Status CoupledSystem::events(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                             Eigen::VectorXd& g) {
  if (lines_.events() == 0) return Status::ok;
  if (const Status s = evaluate_all_lines(t, q, v, a, false, 0.0, 0.0, 0.0); s != Status::ok) return s;
  const BodyMotion<double> m = body_motion(q, v, a);
  for (int k = 0; k < lines_.count(); ++k) lines_.events(k, q, m.point_position(fairleads_[static_cast<size_t>(k)]), g);
  return Status::ok;
}

EventAction CoupledSystem::handle_events(double /*t*/, const std::vector<int>& which, const std::vector<int>& direction,
                                         Eigen::VectorXd& q, Eigen::VectorXd& v) {
  return lines_.handle_events(which, direction, q, v) ? EventAction::reinitialise : EventAction::continue_integration;
}

Eigen::VectorXd CoupledSystem::initial_state(const Vector6& q_body) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(size_);
  q.head<6>() = q_body;
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q_body, Vector6::Zero(), Vector6::Zero());
  for (int k = 0; k < lines_.count(); ++k) {
    const Vector3 fairlead = m.point_position(fairleads_[static_cast<size_t>(k)]);
    lines_.place_on_catenary(k, fairlead, sea_->rho(), sea_->g(), q);
    lines_.hold_nodes_near_seabed(k, q, fairlead);
  }
  structure_.place_rigidly(q_body, q);
  return q;
}

Eigen::VectorXd CoupledSystem::solve_equilibrium(const Vector6& q_body) { return equilibrium_from(q_body, 0); }

Eigen::VectorXd CoupledSystem::solve_lines_equilibrium(const Vector6& q_body) {
  return equilibrium_from(q_body, body_dofs);
}

bool CoupledSystem::has_beam_lines() const {
  for (int k = 0; k < lines_.count(); ++k)
    if (lines_.beam(k)) return true;
  return false;
}

// A beam line's rotations are tied to its chords by the shear stiffness (GA = EA) and, with a small EI, held
// in little else: from the catenary guess a Newton step of the whole system moves the body and the nodes and
// leaves the rotations far from the new chords (OC4, EI = 10 N m^2: no convergence in 100 iterations). The lines
// settle first with the body held at its guess (penalty seabed only, so no contact set to update).
Eigen::VectorXd CoupledSystem::settled_beam_lines(const Eigen::VectorXd& q) {
  StaticSettings settings;
  settings.held_leading = body_dofs;
  settings.held = lines_.bristle_coordinates();
  return solve_static_equilibrium(*this, q, settings).q;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> CoupledSystem::solve_lines_equilibrium_held_by_friction(
    const Eigen::VectorXd& settled, const Vector6& q_body) {
  StaticSettings settings;
  settings.held_leading = body_dofs;
  settings.held_trailing = radiation_.state_count();
  settings.held = lines_.bristle_coordinates();
  const Vector6 start = settled.head<6>();
  Eigen::VectorXd q = settled;
  lines_.anchor_bristles(settled);
  // Load steps: the fraction `done` of the move is solved; a step Newton cannot take is halved (to 1/64).
  double done = 0.0, step = 1.0;
  try {
    while (done < 1.0) {
      Eigen::VectorXd trial = q;
      trial.head<6>() = start + (done + step) * (q_body - start);
      try {
        q = solve_static_equilibrium(*this, trial, settings).q;
      } catch (const std::runtime_error&) {
        if (step <= 1.0 / 64.0) throw;
        step *= 0.5;
        continue;
      }
      done += step;
      step = std::min(2.0 * step, 1.0 - done);
    }
  } catch (...) {
    lines_.release_bristle_anchors();
    throw;
  }
  Eigen::VectorXd v = Eigen::VectorXd::Zero(size_);
  lines_.write_anchored_bristles(q, v);
  lines_.release_bristle_anchors();
  return {q, v};
}

Eigen::VectorXd CoupledSystem::equilibrium_from(const Vector6& q_body, int held_leading) {
  Eigen::VectorXd q = initial_state(q_body);
  if (held_leading + radiation_.state_count() >= size_) return q;  // everything held (the body, and no dynamic lines): nothing to solve
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(size_);
  if (held_leading < body_dofs && has_beam_lines()) q = settled_beam_lines(q);
  StaticSettings settings;
  settings.held_leading = held_leading;
  settings.held_trailing = radiation_.state_count();  // their rows vanish at rest: p stays where it starts
  settings.held = lines_.bristle_coordinates();       // so do those of the lines' bristles
  settings.free_candidates = held_leading == 0 ? body_dofs : 0;
  for (int update = 0; update < max_contact_updates; ++update) {
    const StaticResult result = solve_static_equilibrium(*this, q, settings);
    q = result.q;
    if (held_leading == 0) unrestrained_ = result.unrestrained;
    if (lines_.count() == 0) return q;
    evaluate_lines(0.0, q, zero, zero);
    bool changed = false;
    for (int k = 0; k < lines_.count(); ++k)
      changed = lines_.update_contacts(k, q, fairlead_motion(k, q, zero, zero).position) || changed;
    if (!changed) return q;
  }
  throw std::runtime_error("static equilibrium: the seabed contact set did not settle after " +
                           std::to_string(max_contact_updates) + " updates");
}

}  // namespace floatdyn
