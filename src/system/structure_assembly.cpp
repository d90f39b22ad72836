#include "src/system/structure_assembly.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/structure/rotation_vector.hpp"
#include "src/system/clamp_kinematics.hpp"

namespace floatdyn {

namespace {

constexpr const char* coordinate_labels[6] = {"x", "y", "z", "psi_x", "psi_y", "psi_z"};

// The structure's nodes' reference frames are the world's at rest: the clamp's frame is the identity.
const Matrix3 clamp_frame = Matrix3::Identity();

BodyMotion<double> body_motion_of(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  return BodyMotion<double>::from_coordinates(q.head<6>(), v.head<6>(), a.head<6>());
}

}  // namespace

StructureAssembly::StructureAssembly(ClampedStructure structure, int first_coordinate,
                                     std::shared_ptr<const SeaState> sea)
    : spec_(std::move(structure)), sea_(std::move(sea)), first_(first_coordinate) {
  const BeamStructure& s = spec_->structure;
  if (!spec_->hydrodynamics.empty() && !sea_)
    throw std::invalid_argument("structure: submerged elements need the sea");
  const int c = spec_->clamp_node;
  if (c < 0 || c >= s.nodes()) throw std::invalid_argument("structure: the clamped node is out of range");
  if (static_cast<int>(spec_->node_names.size()) != s.nodes())
    throw std::invalid_argument("structure: one name per node expected");
  clamp_point_ = s.node(c).position;
  coordinate_.assign(static_cast<size_t>(s.nodes()), -1);
  int next = first_;
  for (int i = 0; i < s.nodes(); ++i) {
    if (i == c) continue;
    coordinate_[static_cast<size_t>(i)] = next;
    next += 6;
  }
  size_ = next - first_;
  // The nodes that an element or a two-node spring joins to the clamped one couple to the body's coordinates.
  for (const auto& [a, b] : joined_pairs()) {
    const int other = a == c ? b : b == c ? a : -1;
    if (other < 0) continue;
    for (int k = 0; k < 6; ++k) coupled_.push_back(node_coordinate(other) + k);
  }
  std::sort(coupled_.begin(), coupled_.end());
  coupled_.erase(std::unique(coupled_.begin(), coupled_.end()), coupled_.end());
}

std::vector<std::pair<int, int>> StructureAssembly::joined_pairs() const {
  const BeamStructure& s = spec_->structure;
  std::vector<std::pair<int, int>> out;
  for (int e = 0; e < s.elements(); ++e) out.emplace_back(s.element_spec(e).node_a, s.element_spec(e).node_b);
  for (int k = 0; k < s.springs(); ++k)
    if (s.spring_spec(k).node_a >= 0) out.emplace_back(s.spring_spec(k).node_a, s.spring_spec(k).node_b);
  return out;
}

std::vector<Index> StructureAssembly::coordinates() const {
  std::vector<Index> out;
  for (int i = first_; i < first_ + size_; ++i) out.push_back(i);
  return out;
}

bool StructureAssembly::is_rotation(int global) const {
  return present() && global >= first_ && global < first_ + size_ && (global - first_) % 6 >= 3;
}

std::string StructureAssembly::coordinate_name(int global) const {
  if (!present() || global < first_ || global >= first_ + size_) return {};
  for (int i = 0; i < structure().nodes(); ++i) {
    const int o = node_coordinate(i);
    if (o >= 0 && global >= o && global < o + 6) return "structure." + node_name(i) + "." + coordinate_labels[global - o];
  }
  return {};
}

void StructureAssembly::add_pattern_entries(std::vector<std::pair<Index, Index>>& entries) const {
  if (!present()) return;
  const auto block = [&](int a, int b) {
    const int ra = node_coordinate(a), cb = node_coordinate(b);
    if (ra < 0 || cb < 0) return;
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 6; ++k) entries.emplace_back(ra + r, cb + k);
  };
  for (int i = 0; i < structure().nodes(); ++i) block(i, i);  // a ground spring's too
  for (const auto& [a, b] : joined_pairs()) {
    block(a, b);
    block(b, a);
  }
  for (Index n : coupled_)
    for (Index b = 0; b < body_dofs; ++b) {
      entries.emplace_back(n, b);
      entries.emplace_back(b, n);
    }
}

void StructureAssembly::structure_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                        Eigen::VectorXd& qs, Eigen::VectorXd& vs, Eigen::VectorXd& as) const {
  const int n = structure().coordinates();
  qs.resize(n);
  vs.resize(n);
  as.resize(n);
  for (int i = 0; i < structure().nodes(); ++i) {
    const int o = node_coordinate(i);
    if (o < 0) continue;
    qs.segment<6>(6 * i) = q.segment<6>(o);
    vs.segment<6>(6 * i) = v.segment<6>(o);
    as.segment<6>(6 * i) = a.segment<6>(o);
  }
  Vector6 qc, vc, ac;
  clamp_coordinates<double>(body_motion_of(q, v, a), clamp_point_, clamp_frame, qc, vc, ac);
  const int c = 6 * clamp_node();
  qs.segment<6>(c) = qc;
  vs.segment<6>(c) = vc;
  as.segment<6>(c) = ac;
}

void StructureAssembly::structure_residual(double t, const Eigen::VectorXd& qs, const Eigen::VectorXd& vs,
                                           const Eigen::VectorXd& as, Eigen::VectorXd& rs) const {
  structure().residual(qs, vs, as, rs);
  hydrodynamics().add_residual(structure(), *sea_, t, qs, vs, as, rs);
}

Vector6 StructureAssembly::residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& a, Eigen::VectorXd& r) const {
  Eigen::VectorXd qs, vs, as, rs;
  structure_state(q, v, a, qs, vs, as);
  structure_residual(t, qs, vs, as, rs);
  for (int i = 0; i < structure().nodes(); ++i)
    if (const int o = node_coordinate(i); o >= 0) r.segment<6>(o) = rs.segment<6>(6 * i);
  return clamp_generalized_force<double>(body_motion_of(q, v, a), clamp_point_, clamp_frame,
                                         Vector6(rs.segment<6>(6 * clamp_node())));
}

Vec6<BodyDual> StructureAssembly::jacobian(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                           double c_q, double c_v, double c_a, const Vec6<BodyDual>& qd,
                                           const Vec6<BodyDual>& vd, const Vec6<BodyDual>& ad, SparseMatrix& J) const {
  const BeamStructure& s = structure();
  const int c = clamp_node();
  Eigen::VectorXd qs, vs, as, rs;
  structure_state(q, v, a, qs, vs, as);
  structure_residual(t, qs, vs, as, rs);
  const BodyMotion<double> m = body_motion_of(q, v, a);
  const StructureHydrodynamics& h = hydrodynamics();
  std::optional<StructureHydrodynamics::Partials> hydro;  // the submerged elements' dR/dq, dR/dv, dR/da
  if (!h.empty()) hydro = h.partials(s, *sea_, t, qs, vs, as);
  Matrix6 phi_t;  // columns: Phi^T e_k
  for (int k = 0; k < 6; ++k) phi_t.col(k) = clamp_generalized_force<double>(m, clamp_point_, clamp_frame, Vector6::Unit(k));
  // Free rows x free columns, and the clamped rows x free columns carried to the body rows by Phi^T.
  Eigen::SparseMatrix<double> Js = s.jacobian(qs, vs, as, c_q, c_v, c_a);
  if (hydro) Js += c_q * hydro->position + c_v * hydro->velocity + c_a * hydro->acceleration;
  for (int k = 0; k < Js.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Js, k); it; ++it) {
      const int row = static_cast<int>(it.row()), col = static_cast<int>(it.col());
      if (col / 6 == c) continue;
      const Index column = node_coordinate(col / 6) + col % 6;
      if (row / 6 == c) {
        for (int i = 0; i < body_dofs; ++i) add_to_pattern(J, i, column, phi_t(i, row % 6) * it.value());
      } else {
        add_to_pattern(J, node_coordinate(row / 6) + row % 6, column, it.value());
      }
    }
  // The clamped columns: the structure's partials in the clamp's coordinates composed with their dual motion.
  const BodyMotion<BodyDual> md = BodyMotion<BodyDual>::from_coordinates(qd, vd, ad);
  Vec6<BodyDual> qc, vc, ac;
  clamp_coordinates<BodyDual>(md, clamp_point_, clamp_frame, qc, vc, ac);
  Vec6<BodyDual> rc;
  for (int r = 0; r < 6; ++r) rc[r] = BodyDual(rs[6 * c + r]);
  const auto compose = [&](const Eigen::SparseMatrix<double>& partials, const Vec6<BodyDual>& x) {
    for (int k = 6 * c; k < 6 * c + 6; ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(partials, k); it; ++it) {
        const int row = static_cast<int>(it.row());
        if (row / 6 == c) {
          for (int j = 0; j < body_dofs; ++j) rc[row % 6].d[j] += it.value() * x[k % 6].d[j];
        } else {
          for (int j = 0; j < body_dofs; ++j)
            add_to_pattern(J, node_coordinate(row / 6) + row % 6, j, it.value() * x[k % 6].d[j]);
        }
      }
  };
  compose(s.node_jacobian(c, qs, vs, as, 1.0, 0.0, 0.0), qc);
  compose(s.node_jacobian(c, qs, vs, as, 0.0, 1.0, 0.0), vc);
  compose(s.node_jacobian(c, qs, vs, as, 0.0, 0.0, 1.0), ac);
  if (hydro) {  // compose reads only the clamped node's columns
    compose(hydro->position, qc);
    compose(hydro->velocity, vc);
    compose(hydro->acceleration, ac);
  }
  return clamp_generalized_force<BodyDual>(md, clamp_point_, clamp_frame, rc);
}

Vector6 StructureAssembly::clamp_load(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                      const Eigen::VectorXd& a) const {
  Eigen::VectorXd qs, vs, as, rs;
  structure_state(q, v, a, qs, vs, as);
  structure_residual(t, qs, vs, as, rs);
  const int c = 6 * clamp_node();
  const Vector3 psi = qs.segment<3>(c + 3);
  Vector6 out;
  out << rs.segment<3>(c), rotation_tangent_inverse<double>(psi).transpose() * Vector3(rs.segment<3>(c + 3));
  return out;
}

void StructureAssembly::place_rigidly(const Vector6& q_body, Eigen::VectorXd& q) const {
  if (!present()) return;
  const BodyMotion<double> m = BodyMotion<double>::from_coordinates(q_body, Vector6::Zero(), Vector6::Zero());
  const Vector3 psi = rotation_vector_of<double>(m.rotation);
  for (int i = 0; i < structure().nodes(); ++i) {
    const int o = node_coordinate(i);
    if (o < 0) continue;
    q.segment<3>(o) = m.point_position(structure().node(i).position);
    q.segment<3>(o + 3) = psi;
  }
}

}  // namespace floatdyn
