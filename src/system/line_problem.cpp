#include "src/system/line_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace floatdyn {

namespace {

constexpr const char* axes[3] = {"x", "y", "z"};

// Distance (m) within which a catenary node counts as resting on the seabed for the first contact set.
constexpr double contact_tolerance = 1e-6;
constexpr int max_contact_updates = 50;

}  // namespace

LineProblem::LineProblem(std::vector<DrivenLine> lines, SeaState sea) : lines_(std::move(lines)), sea_(std::move(sea)) {
  if (lines_.empty()) throw std::invalid_argument("LineProblem needs at least one line");
  std::vector<std::pair<Index, Index>> entries;
  for (size_t k = 0; k < lines_.size(); ++k) {
    if (lines_[k].name.empty()) lines_[k].name = "line" + std::to_string(k + 1);
    offsets_.push_back(size_);
    event_offsets_.push_back(events_);
    for (const auto& [r, c] : lines_[k].line.pattern_entries()) entries.emplace_back(size_ + r, size_ + c);
    size_ += lines_[k].line.coordinates();
    events_ += lines_[k].line.num_events();
  }
  pattern_ = SparsePattern(size_, std::move(entries));
  positions_.resize(lines_.size());
  for (size_t k = 0; k < lines_.size(); ++k)
    for (const auto& [r, c] : lines_[k].line.pattern_entries())
      positions_[k].push_back(pattern_.position(offsets_[k] + r, offsets_[k] + c));
  evaluations_.resize(lines_.size());
}

Eigen::Ref<const Eigen::VectorXd> LineProblem::part(const Eigen::VectorXd& y, int k) const {
  return y.segment(offset(k), line(k).coordinates());
}

std::string LineProblem::coordinate_name(int i) const {
  for (int k = lines() - 1; k >= 0; --k)
    if (i >= offset(k) && i < offset(k) + line(k).coordinates()) {
      const int local = i - offset(k);
      return line_name(k) + ".node" + std::to_string(local / 3 + 1) + "." + axes[local % 3];
    }
  return SecondOrderProblem::coordinate_name(i);
}

Status LineProblem::evaluate_all(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 const Eigen::VectorXd& a, bool jacobian, double c_q, double c_v, double c_a) {
  for (int k = 0; k < lines(); ++k) {
    PointMotion<double> motion;
    try {
      motion = fairlead(k).at(t);
    } catch (const std::exception& e) {
      last_error_ = line_name(k) + " fairlead: " + e.what();
      return Status::fatal;
    }
    LineEvaluation& ev = evaluations_[static_cast<size_t>(k)];
    if (jacobian)
      line(k).evaluate(t, sea_, part(q, k), part(v, k), part(a, k), motion, c_q, c_v, c_a, ev);
    else
      line(k).evaluate(t, sea_, part(q, k), part(v, k), part(a, k), motion, ev);
  }
  return Status::ok;
}

Status LineProblem::residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                             Eigen::VectorXd& r) {
  const Status status = evaluate_all(t, q, v, a, false, 0.0, 0.0, 0.0);
  if (status != Status::ok) return status;
  for (int k = 0; k < lines(); ++k) {
    const Eigen::VectorXd& rk = evaluations_[static_cast<size_t>(k)].residual;
    if (!rk.allFinite()) {
      last_error_ = line_name(k) + ": the residual is not finite (a zero-length element?)";
      return Status::recoverable;
    }
    r.segment(offset(k), rk.size()) = rk;
  }
  return Status::ok;
}

Status LineProblem::jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                             double c_q, double c_v, double c_a, SparseMatrix& J) {
  const Status status = evaluate_all(t, q, v, a, true, c_q, c_v, c_a);
  if (status != Status::ok) return status;
  const bool same_structure = J.nonZeros() == pattern_.nonzeros();
  for (int k = 0; k < lines(); ++k) {
    const std::vector<double>& values = evaluations_[static_cast<size_t>(k)].jacobian;
    const auto& entries = line(k).pattern_entries();
    const auto& positions = positions_[static_cast<size_t>(k)];
    for (size_t e = 0; e < values.size(); ++e) {
      if (!std::isfinite(values[e])) {
        last_error_ = "the Jacobian entry (" + coordinate_name(offset(k) + entries[e].first) + ", " +
                      coordinate_name(offset(k) + entries[e].second) + ") is not finite";
        return Status::recoverable;
      }
      if (same_structure)
        J.valuePtr()[positions[e]] += values[e];
      else
        add_to_pattern(J, offset(k) + entries[e].first, offset(k) + entries[e].second, values[e]);
    }
  }
  return Status::ok;
}

std::vector<bool> LineProblem::algebraic_rows() const {
  std::vector<bool> rows;
  bool any = false;
  for (int k = 0; k < lines(); ++k) {
    const std::vector<bool> local = line(k).algebraic_rows();
    for (bool b : local) any = any || b;
    rows.insert(rows.end(), local.begin(), local.end());
  }
  return any ? rows : std::vector<bool>{};
}

int LineProblem::num_events() const { return events_; }

Status LineProblem::events(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                           Eigen::VectorXd& g) {
  if (events_ == 0) return Status::ok;
  const Status status = evaluate_all(t, q, v, a, false, 0.0, 0.0, 0.0);
  if (status != Status::ok) return status;
  for (int k = 0; k < lines(); ++k) {
    const int count = line(k).num_events();
    if (count == 0) continue;
    line(k).events(evaluations_[static_cast<size_t>(k)], part(q, k), fairlead(k).at(t).position,
                   g.segment(event_offsets_[static_cast<size_t>(k)], count));
  }
  return Status::ok;
}

EventAction LineProblem::handle_events(double /*t*/, const std::vector<int>& which, const std::vector<int>& direction,
                                       Eigen::VectorXd& q, Eigen::VectorXd& v) {
  bool changed = false;
  for (size_t m = 0; m < which.size(); ++m) {
    for (int k = lines() - 1; k >= 0; --k) {
      const int first = event_offsets_[static_cast<size_t>(k)];
      if (which[m] < first) continue;
      const int n = line(k).coordinates();
      changed = line(k).handle_event(which[m] - first + 1, direction[m], q.segment(offset(k), n),
                                     v.segment(offset(k), n)) ||
                changed;
      break;
    }
  }
  return changed ? EventAction::reinitialise : EventAction::continue_integration;
}

Eigen::VectorXd LineProblem::catenary_positions(double t) const {
  Eigen::VectorXd q(size_);
  for (int k = 0; k < lines(); ++k)
    q.segment(offset(k), line(k).coordinates()) =
        line(k).initial_positions(fairlead(k).at(t).position, sea_.rho(), sea_.g());
  return q;
}

StaticResult LineProblem::solve_static(const StaticSettings& settings) {
  Eigen::VectorXd q = catenary_positions(settings.time);
  for (int k = 0; k < lines(); ++k)
    if (line(k).seabed().contact() == SeabedContact::constraint)
      line(k).hold_nodes_near_seabed(part(q, k), fairlead(k).at(settings.time).position, contact_tolerance);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(size_);
  for (int update = 0; update < max_contact_updates; ++update) {
    StaticResult result = solve_static_equilibrium(*this, q, settings);
    q = result.q;
    // Active set: release held nodes the seabed pulls (lambda < 0), hold free nodes below the plane.
    evaluate_all(settings.time, q, zero, zero, false, 0.0, 0.0, 0.0);
    // Tolerances keep a node that just touches from switching back and forth on rounding.
    bool changed = false;
    for (int k = 0; k < lines(); ++k) {
      DynamicLine& l = line(k);
      if (l.seabed().contact() != SeabedContact::constraint) continue;
      const Vector3 end = fairlead(k).at(settings.time).position;
      const LineEvaluation& ev = evaluations_[static_cast<size_t>(k)];
      double scale = 1.0;
      for (double f : ev.normal_force) scale = std::max(scale, std::abs(f));
      for (int i = 1; i < l.elements(); ++i) {
        if (l.contacts().held(i) && ev.normal_force[static_cast<size_t>(i)] < -1e-9 * scale) {
          l.release(i);
          changed = true;
        } else if (!l.contacts().held(i) &&
                   l.seabed().plane().distance(l.node_position(i, part(q, k), end)) < -contact_tolerance) {
          l.hold(i);
          changed = true;
        }
      }
    }
    if (!changed) return result;
  }
  throw std::runtime_error("line static equilibrium: the seabed contact set did not settle after " +
                           std::to_string(max_contact_updates) + " updates");
}

}  // namespace floatdyn
