#include "models/structure/beam_structure.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatdyn {

namespace {

using Vec12d = Eigen::Matrix<double, 12, 1>;
template <class T>
using Vec12 = Eigen::Matrix<T, 12, 1>;

}  // namespace

BeamStructure::BeamStructure(std::vector<BeamNode> nodes, const std::vector<BeamElementSpec>& elements,
                             BeamMassModel mass, const Vector3& gravity, const std::vector<BeamSpringSpec>& springs)
    : nodes_(std::move(nodes)), specs_(elements), spring_specs_(springs), mass_model_(mass), gravity_(gravity) {
  const size_t n = nodes_.size();
  reference_rotation_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Matrix3& frame = nodes_[i].frame;
    if (!frame.allFinite() || (frame.transpose() * frame - Matrix3::Identity()).norm() > 1e-9 || frame.determinant() < 0.0)
      throw std::invalid_argument("beam node " + std::to_string(i) + ": the frame is not a rotation");
    reference_rotation_[i] = frame;
  }
  node_mass_.assign(n, 0.0);
  node_lumped_mass_.assign(n, 0.0);
  node_damped_mass_.assign(n, 0.0);
  node_inertia_.assign(n, Matrix3::Zero());
  node_damped_inertia_.assign(n, Matrix3::Zero());
  std::vector<bool> used(n, false);
  for (size_t e = 0; e < specs_.size(); ++e) {
    const BeamElementSpec& s = specs_[e];
    const std::string where = "beam element " + std::to_string(e);
    if (s.node_a < 0 || s.node_b < 0 || s.node_a >= static_cast<int>(n) || s.node_b >= static_cast<int>(n))
      throw std::invalid_argument(where + ": node index out of range");
    if (s.node_a == s.node_b) throw std::invalid_argument(where + ": joins a node to itself");
    if (!(s.damping.alpha >= 0.0) || !std::isfinite(s.damping.alpha))
      throw std::invalid_argument(where + ": mass-proportional damping must be >= 0");
    const BeamNode& a = nodes_[static_cast<size_t>(s.node_a)];
    const BeamNode& b = nodes_[static_cast<size_t>(s.node_b)];
    try {
      elements_.emplace_back(a.position, a.frame, b.position, b.frame, s.section_axis_2, s.section, s.damping.beta);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where + ": " + error.what());
    }
    const BeamElement& element = elements_.back();
    const double half_mass = 0.5 * s.section.mass_per_length * element.length();
    // Rotary inertia share of each node, from the section axes to the node frame: Q diag(rho J, rho I) Q^T L / 2.
    const Matrix3 section_inertia = (0.5 * element.length()) * s.section.rotary_inertia().asDiagonal().toDenseMatrix();
    for (const auto& [node, q] : {std::pair{s.node_a, element.section_in_node_a()}, std::pair{s.node_b, element.section_in_node_b()}}) {
      const auto i = static_cast<size_t>(node);
      used[i] = true;
      node_mass_[i] += half_mass;
      if (mass_model_ == BeamMassModel::lumped) {
        node_lumped_mass_[i] += half_mass;
        node_damped_mass_[i] += s.damping.alpha * half_mass;
      }
      const Matrix3 inertia = q * section_inertia * q.transpose();
      node_inertia_[i] += inertia;
      node_damped_inertia_[i] += s.damping.alpha * inertia;
    }
  }
  for (size_t k = 0; k < spring_specs_.size(); ++k) {
    const BeamSpringSpec& s = spring_specs_[k];
    const std::string where = "spring " + std::to_string(k);
    if (s.node_a < -1 || s.node_b < 0 || s.node_a >= static_cast<int>(n) || s.node_b >= static_cast<int>(n))
      throw std::invalid_argument(where + ": node index out of range");
    if (s.node_a == s.node_b) throw std::invalid_argument(where + ": joins a node to itself");
    const BeamNode& b = nodes_[static_cast<size_t>(s.node_b)];
    const BeamNode& a = s.node_a < 0 ? b : nodes_[static_cast<size_t>(s.node_a)];
    try {
      springs_.emplace_back(a.position, a.frame, b.position, b.frame, s.stiffness, s.damping);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where + ": " + error.what());
    }
    used[static_cast<size_t>(s.node_b)] = true;
    if (s.node_a >= 0) used[static_cast<size_t>(s.node_a)] = true;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!used[i]) throw std::invalid_argument("beam node " + std::to_string(i) + ": no element or spring uses it");
  }
}

void BeamStructure::add_point_mass(const BeamPointMass& point) {
  if (point.node < 0 || point.node >= nodes()) throw std::invalid_argument("beam point mass: node index out of range");
  if (!(point.mass >= 0.0) || !std::isfinite(point.mass) || !point.inertia.allFinite())
    throw std::invalid_argument("beam point mass: mass must be >= 0 and the inertia finite");
  if (!point.offset.allFinite()) throw std::invalid_argument("beam point mass: the offset must be finite");
  const auto i = static_cast<size_t>(point.node);
  node_mass_[i] += point.mass;
  if (!point.offset.isZero()) {
    offset_masses_.push_back(point);
    return;
  }
  node_lumped_mass_[i] += point.mass;
  node_inertia_[i] += point.inertia;
}

void BeamStructure::add_nodal_load(const BeamNodalLoad& load) {
  if (load.node < 0 || load.node >= nodes()) throw std::invalid_argument("beam nodal load: node index out of range");
  loads_.push_back(load);
}

Eigen::VectorXd BeamStructure::reference_coordinates() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(coordinates());
  for (int i = 0; i < nodes(); ++i) q.segment<3>(6 * i) = nodes_[static_cast<size_t>(i)].position;
  return q;
}

template <class T>
BeamNodeState<T> BeamStructure::state(int i, const Vec6<T>& q, const Vec6<T>& v) const {
  const Vec3<T> psi = q.template tail<3>();
  BeamNodeState<T> s;
  s.position = q.template head<3>();
  s.velocity = v.template head<3>();
  s.rotation = rotation_from_vector<T>(psi) * reference_rotation_[static_cast<size_t>(i)].cast<T>();
  s.angular_velocity = rotation_tangent<T>(psi) * Vec3<T>(v.template tail<3>());
  return s;
}

Matrix3 BeamStructure::node_rotation(int i, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return rotation_from_vector<double>(q.segment<3>(6 * i + 3)) * reference_rotation_[static_cast<size_t>(i)];
}

BeamNodeState<double> BeamStructure::node_state(int i, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& v) const {
  return state<double>(i, q.segment<6>(6 * i), v.segment<6>(6 * i));
}

template <class T>
Eigen::Matrix<T, 12, 1> BeamStructure::element_rows(int e, const Vec12<T>& q, const Vec12<T>& v,
                                                    const Vec12<T>& a, BeamResultants* resultants) const {
  const BeamElementSpec& s = specs_[static_cast<size_t>(e)];
  const BeamElement& element = elements_[static_cast<size_t>(e)];
  const Vec6<T> q_a = q.template head<6>(), q_b = q.template tail<6>();
  const Vec6<T> v_a = v.template head<6>(), v_b = v.template tail<6>();
  const BeamNodeState<T> state_a = state<T>(s.node_a, q_a, v_a);
  const BeamNodeState<T> state_b = state<T>(s.node_b, q_b, v_b);
  BeamElementForces<T> f;
  if constexpr (std::is_same_v<T, double>) {
    if (resultants)
      f = element.forces_and_resultants(state_a, state_b, resultants->force, resultants->moment, &resultants->frame);
    else
      f = element.internal_forces(state_a, state_b);
  } else {
    f = element.internal_forces(state_a, state_b);
  }
  Vec12<T> r;
  r.template segment<3>(0) = f.force_a;
  r.template segment<3>(3) = rotation_tangent<T>(Vec3<T>(q_a.template tail<3>())).transpose() * f.moment_a;
  r.template segment<3>(6) = f.force_b;
  r.template segment<3>(9) = rotation_tangent<T>(Vec3<T>(q_b.template tail<3>())).transpose() * f.moment_b;
  if (mass_model_ == BeamMassModel::consistent) {
    // m L / 6 [2 1; 1 2] on (a + alpha v) per direction.
    const double m6 = s.section.mass_per_length * element.length() / 6.0;
    const Vec3<T> u_a = a.template segment<3>(0) + s.damping.alpha * v.template segment<3>(0);
    const Vec3<T> u_b = a.template segment<3>(6) + s.damping.alpha * v.template segment<3>(6);
    r.template segment<3>(0) += m6 * (2.0 * u_a + u_b);
    r.template segment<3>(6) += m6 * (u_a + 2.0 * u_b);
  }
  return r;
}

template <class T>
Eigen::Matrix<T, 12, 1> BeamStructure::spring_rows(int k, const Vec12<T>& q, const Vec12<T>& v) const {
  const BeamSpringSpec& s = spring_specs_[static_cast<size_t>(k)];
  const Vec6<T> q_b = q.template tail<6>(), v_b = v.template tail<6>();
  const BeamNodeState<T> state_b = state<T>(s.node_b, q_b, v_b);
  BeamNodeState<T> state_a;
  if (s.node_a >= 0) {
    state_a = state<T>(s.node_a, Vec6<T>(q.template head<6>()), Vec6<T>(v.template head<6>()));
  } else {  // the ground: fixed at node B's reference
    const BeamNode& b = nodes_[static_cast<size_t>(s.node_b)];
    state_a = {b.position.cast<T>(), Vec3<T>::Zero(), b.frame.cast<T>(), Vec3<T>::Zero()};
  }
  const BeamElementForces<T> f = springs_[static_cast<size_t>(k)].internal_forces(state_a, state_b);
  Vec12<T> r = Vec12<T>::Zero();
  if (s.node_a >= 0) {
    r.template segment<3>(0) = f.force_a;
    r.template segment<3>(3) = rotation_tangent<T>(Vec3<T>(q.template segment<3>(3))).transpose() * f.moment_a;
  }
  r.template segment<3>(6) = f.force_b;
  r.template segment<3>(9) = rotation_tangent<T>(Vec3<T>(q_b.template tail<3>())).transpose() * f.moment_b;
  return r;
}

template <class T>
Vec6<T> BeamStructure::node_rows(int i, const Vec6<T>& q, const Vec6<T>& v, const Vec6<T>& a) const {
  const auto k = static_cast<size_t>(i);
  const Vec3<T> psi = q.template tail<3>();
  const Vec3<T> rate = v.template tail<3>();
  const Mat3<T> tangent = rotation_tangent<T>(psi);
  const Mat3<T> rotation = rotation_from_vector<T>(psi) * reference_rotation_[k].cast<T>();
  const Vec3<T> omega = tangent * rate;
  const Vec3<T> alpha = tangent * Vec3<T>(a.template tail<3>()) + rotation_tangent_rate_times<T>(psi, rate);
  const Mat3<T> inertia = rotation * node_inertia_[k].cast<T>() * rotation.transpose();
  const Mat3<T> damped_inertia = rotation * node_damped_inertia_[k].cast<T>() * rotation.transpose();
  double centred_mass = node_mass_[k];  // the node's mass without its offset point masses
  for (const BeamPointMass& p : offset_masses_)
    if (p.node == i) centred_mass -= p.mass;
  Vec3<T> force = node_lumped_mass_[k] * Vec3<T>(a.template head<3>()) +
                  node_damped_mass_[k] * Vec3<T>(v.template head<3>()) - (centred_mass * gravity_).cast<T>();
  Vec3<T> moment = inertia * alpha + omega.cross(inertia * omega) + damped_inertia * omega;
  for (const BeamPointMass& p : offset_masses_) {  // see BeamPointMass
    if (p.node != i) continue;
    const Vec3<T> r = rotation * p.offset.cast<T>();
    const Vec3<T> f = p.mass * (Vec3<T>(a.template head<3>()) + alpha.cross(r) + omega.cross(omega.cross(r)) -
                                gravity_.cast<T>());
    const Mat3<T> inertia_cg = rotation * p.inertia.cast<T>() * rotation.transpose();
    force += f;
    moment += r.cross(f) + inertia_cg * alpha + omega.cross(inertia_cg * omega);
  }
  for (const BeamNodalLoad& load : loads_) {
    if (load.node != i) continue;
    force -= (load_factor_ * load.force).cast<T>();
    moment -= (load_factor_ * load.moment).cast<T>();
  }
  Vec6<T> r;
  r.template head<3>() = force;
  r.template tail<3>() = tangent.transpose() * moment;
  return r;
}

void BeamStructure::residual(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                             const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::VectorXd& r,
                             std::vector<BeamResultants>* resultants) const {
  r.setZero(coordinates());
  if (resultants) resultants->resize(static_cast<size_t>(elements()));
  for (int i = 0; i < nodes(); ++i) {
    r.segment<6>(6 * i) += node_rows<double>(i, q.segment<6>(6 * i), v.segment<6>(6 * i), a.segment<6>(6 * i));
  }
  for (int e = 0; e < elements(); ++e) {
    const BeamElementSpec& s = specs_[static_cast<size_t>(e)];
    Vec12d qe, ve, ae;
    qe << q.segment<6>(6 * s.node_a), q.segment<6>(6 * s.node_b);
    ve << v.segment<6>(6 * s.node_a), v.segment<6>(6 * s.node_b);
    ae << a.segment<6>(6 * s.node_a), a.segment<6>(6 * s.node_b);
    const Vec12d re =
        element_rows<double>(e, qe, ve, ae, resultants ? &(*resultants)[static_cast<size_t>(e)] : nullptr);
    r.segment<6>(6 * s.node_a) += re.head<6>();
    r.segment<6>(6 * s.node_b) += re.tail<6>();
  }
  for (int k = 0; k < springs(); ++k) {
    const BeamSpringSpec& s = spring_specs_[static_cast<size_t>(k)];
    Vec12d qe = Vec12d::Zero(), ve = Vec12d::Zero();
    if (s.node_a >= 0) {
      qe.head<6>() = q.segment<6>(6 * s.node_a);
      ve.head<6>() = v.segment<6>(6 * s.node_a);
    }
    qe.tail<6>() = q.segment<6>(6 * s.node_b);
    ve.tail<6>() = v.segment<6>(6 * s.node_b);
    const Vec12d re = spring_rows<double>(k, qe, ve);
    if (s.node_a >= 0) r.segment<6>(6 * s.node_a) += re.head<6>();
    r.segment<6>(6 * s.node_b) += re.tail<6>();
  }
}

Eigen::SparseMatrix<double> BeamStructure::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                    const Eigen::Ref<const Eigen::VectorXd>& v,
                                                    const Eigen::Ref<const Eigen::VectorXd>& a, double c_q,
                                                    double c_v, double c_a) const {
  return jacobian_of_terms(-1, q, v, a, c_q, c_v, c_a);
}

Eigen::SparseMatrix<double> BeamStructure::node_jacobian(int i, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                         const Eigen::Ref<const Eigen::VectorXd>& v,
                                                         const Eigen::Ref<const Eigen::VectorXd>& a, double c_q,
                                                         double c_v, double c_a) const {
  if (i < 0 || i >= nodes()) throw std::invalid_argument("beam structure: node_jacobian of a node out of range");
  return jacobian_of_terms(i, q, v, a, c_q, c_v, c_a);
}

Eigen::SparseMatrix<double> BeamStructure::jacobian_of_terms(int only, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                             const Eigen::Ref<const Eigen::VectorXd>& v,
                                                             const Eigen::Ref<const Eigen::VectorXd>& a, double c_q,
                                                             double c_v, double c_a) const {
  const auto wanted = [only](int node_a, int node_b) { return only < 0 || node_a == only || node_b == only; };
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(36 * nodes() + 144 * elements()));
  // Seeding coordinate j with (c_q, c_v, c_a) in (q_j, v_j, a_j) gives column j of J.
  using D6 = Dual<6>;
  for (int i = 0; i < nodes(); ++i) {
    if (!wanted(i, i)) continue;
    Vec6<D6> qd, vd, ad;
    for (int j = 0; j < 6; ++j) {
      qd[j] = D6(q[6 * i + j]);
      vd[j] = D6(v[6 * i + j]);
      ad[j] = D6(a[6 * i + j]);
      qd[j].d[j] = c_q;
      vd[j].d[j] = c_v;
      ad[j].d[j] = c_a;
    }
    const Vec6<D6> r = node_rows<D6>(i, qd, vd, ad);
    for (int row = 0; row < 6; ++row)
      for (int col = 0; col < 6; ++col) entries.emplace_back(6 * i + row, 6 * i + col, r[row].d[col]);
  }
  using D12 = Dual<12>;
  for (int e = 0; e < elements(); ++e) {
    const BeamElementSpec& s = specs_[static_cast<size_t>(e)];
    if (!wanted(s.node_a, s.node_b)) continue;
    const int offset[2] = {6 * s.node_a, 6 * s.node_b};
    Vec12<D12> qd, vd, ad;
    for (int j = 0; j < 12; ++j) {
      const int global = offset[j / 6] + j % 6;
      qd[j] = D12(q[global]);
      vd[j] = D12(v[global]);
      ad[j] = D12(a[global]);
      qd[j].d[j] = c_q;
      vd[j].d[j] = c_v;
      ad[j].d[j] = c_a;
    }
    const Vec12<D12> r = element_rows<D12>(e, qd, vd, ad);
    for (int row = 0; row < 12; ++row)
      for (int col = 0; col < 12; ++col)
        entries.emplace_back(offset[row / 6] + row % 6, offset[col / 6] + col % 6, r[row].d[col]);
  }
  for (int k = 0; k < springs(); ++k) {
    const BeamSpringSpec& s = spring_specs_[static_cast<size_t>(k)];
    if (!wanted(s.node_a, s.node_b)) continue;
    const int first = s.node_a >= 0 ? 0 : 6;  // a ground spring has only node B's coordinates
    const int offset[2] = {6 * std::max(s.node_a, 0), 6 * s.node_b};
    Vec12<D12> qd = Vec12<D12>::Zero(), vd = Vec12<D12>::Zero();
    for (int j = first; j < 12; ++j) {
      const int global = offset[j / 6] + j % 6;
      qd[j] = D12(q[global]);
      vd[j] = D12(v[global]);
      qd[j].d[j] = c_q;
      vd[j].d[j] = c_v;
    }
    const Vec12<D12> r = spring_rows<D12>(k, qd, vd);
    for (int row = first; row < 12; ++row)
      for (int col = first; col < 12; ++col)
        entries.emplace_back(offset[row / 6] + row % 6, offset[col / 6] + col % 6, r[row].d[col]);
  }
  Eigen::SparseMatrix<double> J(coordinates(), coordinates());
  J.setFromTriplets(entries.begin(), entries.end());
  return J;
}

BeamEnergy BeamStructure::energy(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& v) const {
  BeamEnergy energy;
  for (int i = 0; i < nodes(); ++i) {
    const auto k = static_cast<size_t>(i);
    const BeamNodeState<double> s = node_state(i, q, v);
    const Matrix3 inertia = s.rotation * node_inertia_[k] * s.rotation.transpose();
    energy.kinetic += 0.5 * node_lumped_mass_[k] * s.velocity.squaredNorm() +
                      0.5 * s.angular_velocity.dot(inertia * s.angular_velocity);
    energy.gravity -= node_mass_[k] * gravity_.dot(s.position);
    for (const BeamPointMass& p : offset_masses_) {
      if (p.node != i) continue;
      const Vector3 r = s.rotation * p.offset;
      const Matrix3 inertia_cg = s.rotation * p.inertia * s.rotation.transpose();
      energy.kinetic += 0.5 * p.mass * (s.velocity + s.angular_velocity.cross(r)).squaredNorm() +
                        0.5 * s.angular_velocity.dot(inertia_cg * s.angular_velocity);
      energy.gravity -= p.mass * gravity_.dot(r);
    }
  }
  for (int e = 0; e < elements(); ++e) {
    const BeamElementSpec& spec = specs_[static_cast<size_t>(e)];
    const BeamNodeState<double> a = node_state(spec.node_a, q, v);
    const BeamNodeState<double> b = node_state(spec.node_b, q, v);
    energy.strain += elements_[static_cast<size_t>(e)].strain_energy(a, b);
    if (mass_model_ == BeamMassModel::consistent) {
      const double m6 = spec.section.mass_per_length * elements_[static_cast<size_t>(e)].length() / 6.0;
      energy.kinetic += m6 * (a.velocity.squaredNorm() + a.velocity.dot(b.velocity) + b.velocity.squaredNorm());
    }
  }
  for (int k = 0; k < springs(); ++k) {
    const BeamSpringSpec& spec = spring_specs_[static_cast<size_t>(k)];
    const BeamNodeState<double> b = node_state(spec.node_b, q, v);
    const BeamNode& node_b = nodes_[static_cast<size_t>(spec.node_b)];
    const BeamNodeState<double> a = spec.node_a >= 0
                                        ? node_state(spec.node_a, q, v)
                                        : BeamNodeState<double>{node_b.position, Vector3::Zero(), node_b.frame, Vector3::Zero()};
    energy.strain += springs_[static_cast<size_t>(k)].energy(a, b);
  }
  return energy;
}

BeamResultants BeamStructure::resultants(int e, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v) const {
  const BeamElementSpec& spec = specs_[static_cast<size_t>(e)];
  return elements_[static_cast<size_t>(e)].resultants(node_state(spec.node_a, q, v), node_state(spec.node_b, q, v));
}

double BeamStructure::largest_rotation(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  double largest = 0.0;
  for (int i = 0; i < nodes(); ++i) largest = std::max(largest, q.segment<3>(6 * i + 3).norm());
  return largest;
}

void BeamStructure::rebase_rotations(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) {
  for (int i = 0; i < nodes(); ++i) {
    const Vector3 psi = q.segment<3>(6 * i + 3);
    const auto k = static_cast<size_t>(i);
    reference_rotation_[k] = rotation_from_vector<double>(psi) * reference_rotation_[k];
    // Re-orthonormalise against the drift of many products.
    const Eigen::JacobiSVD<Matrix3> svd(reference_rotation_[k], Eigen::ComputeFullU | Eigen::ComputeFullV);
    reference_rotation_[k] = svd.matrixU() * svd.matrixV().transpose();
    v.segment<3>(6 * i + 3) = rotation_tangent<double>(psi) * Vector3(v.segment<3>(6 * i + 3));
    q.segment<3>(6 * i + 3).setZero();
  }
}

}  // namespace floatdyn
