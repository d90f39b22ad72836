#include "models/structure/structure_hydrodynamics.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "models/structure/rotation_vector.hpp"
#include "models/structure/surface_piercing_element.hpp"

namespace floatdyn {

StructureHydrodynamics::StructureHydrodynamics(const BeamStructure& structure, std::vector<SubmergedElement> elements)
    : elements_(std::move(elements)) {
  for (const SubmergedElement& e : elements_) {
    if (e.element < 0 || e.element >= structure.elements())
      throw std::invalid_argument("StructureHydrodynamics: element " + std::to_string(e.element) +
                                  " is not one of the structure's " + std::to_string(structure.elements()));
    if (!(e.coefficients.diameter > 0.0))
      throw std::invalid_argument("StructureHydrodynamics: element " + std::to_string(e.element) +
                                  " needs a diameter > 0");
    const BeamElementSpec& spec = structure.element_spec(e.element);
    reference_length_.push_back((structure.node(spec.node_b).position - structure.node(spec.node_a).position).norm());
  }
  // The added mass is distributed as the structural translational mass (line_hydrodynamics.hpp).
  if (structure.mass_model() == BeamMassModel::consistent) {
    mass_own_ = 1.0 / 3.0;
    mass_other_ = 1.0 / 6.0;
  }
}

double StructureHydrodynamics::displaced_volume(const BeamStructure& structure) const {
  double volume = 0.0;
  for (size_t k = 0; k < elements_.size(); ++k) {
    double below = 1.0;  // the part of the chord below z = 0
    if (elements_[k].surface_piercing) {
      const BeamElementSpec& spec = structure.element_spec(elements_[k].element);
      const double za = structure.node(spec.node_a).position.z(), zb = structure.node(spec.node_b).position.z();
      const double low = std::min(za, zb), high = std::max(za, zb);
      below = high <= 0.0 ? 1.0 : low >= 0.0 ? 0.0 : -low / (high - low);
    }
    volume += elements_[k].coefficients.area() * reference_length_[k] * below;
  }
  return volume;
}

void StructureHydrodynamics::evaluate_piercing(const SeaState& sea, double t, const SubmergedElement& element,
                                               double L, const Vector3 x[2], const Vector3 v[2], const Vector3 a[2],
                                               bool derivatives, ElementLoad& load, NodeMoments& moments) const {
  if (!derivatives) {
    const PiercingElementLoad<double> p =
        surface_piercing_element_load<double>(element.coefficients, L, sea, t, x[0], x[1], v[0], v[1], a[0], a[1]);
    load.force = {p.force_a, p.force_b};
    moments.moment = {p.moment_a, p.moment_b};
    return;
  }
  using D6 = Dual<6>;
  // Node n's three values as duals: variables 3 n .. 3 n + 2 when `vary`, else constants.
  const auto lift = [](const Vector3& y, int n, bool vary) {
    Vec3<D6> out;
    for (int k = 0; k < 3; ++k) out[k] = vary ? D6::variable(y[k], 3 * n + k) : D6(y[k]);
    return out;
  };
  std::array<std::array<Matrix3, 2>, 2>* partials[3] = {&load.d_position, &load.d_velocity, &load.d_acceleration};
  for (int kind = 0; kind < 3; ++kind) {  // 0: positions vary, 1: velocities, 2: accelerations
    const PiercingElementLoad<D6> p = surface_piercing_element_load<D6>(
        element.coefficients, L, sea, t, lift(x[0], 0, kind == 0), lift(x[1], 1, kind == 0), lift(v[0], 0, kind == 1),
        lift(v[1], 1, kind == 1), lift(a[0], 0, kind == 2), lift(a[1], 1, kind == 2));
    const Vec3<D6>* forces[2] = {&p.force_a, &p.force_b};
    const Vec3<D6>* node_moments[2] = {&p.moment_a, &p.moment_b};
    for (int i = 0; i < 2; ++i) {
      const size_t ui = static_cast<size_t>(i);
      if (kind == 0) {
        load.force[ui] = values_of(*forces[i]);
        moments.moment[ui] = values_of(*node_moments[i]);
      }
      for (int j = 0; j < 2; ++j)
        for (int r = 0; r < 3; ++r)
          for (int col = 0; col < 3; ++col) {
            (*partials[kind])[ui][static_cast<size_t>(j)](r, col) = (*forces[i])[r].d[3 * j + col];
            if (kind == 0) moments.d_position[ui][static_cast<size_t>(j)](r, col) = (*node_moments[i])[r].d[3 * j + col];
          }
    }
  }
}

void StructureHydrodynamics::evaluate_all(const BeamStructure& structure, const SeaState& sea, double t,
                                          const SubmergedElement& element, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool derivatives,
                                          ElementLoad& load, NodeMoments& moments) const {
  moments.moment = {Vector3::Zero(), Vector3::Zero()};
  if (!element.surface_piercing) {
    evaluate(structure, sea, t, element, q, v, a, derivatives, load);
    return;
  }
  const BeamElementSpec& spec = structure.element_spec(element.element);
  const int ia = 6 * spec.node_a, ib = 6 * spec.node_b;
  const double L = reference_length_[static_cast<size_t>(&element - elements_.data())];
  const Vector3 x[2] = {q.segment<3>(ia), q.segment<3>(ib)}, vel[2] = {v.segment<3>(ia), v.segment<3>(ib)},
                acc[2] = {a.segment<3>(ia), a.segment<3>(ib)};
  evaluate_piercing(sea, t, element, L, x, vel, acc, derivatives, load, moments);
}

void StructureHydrodynamics::evaluate(const BeamStructure& structure, const SeaState& sea, double t,
                                      const SubmergedElement& element, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool derivatives,
                                      ElementLoad& load) const {
  const BeamElementSpec& spec = structure.element_spec(element.element);
  const int ia = 6 * spec.node_a, ib = 6 * spec.node_b;
  const Vector3 xa = q.segment<3>(ia), xb = q.segment<3>(ib);
  const double L = reference_length_[static_cast<size_t>(&element - elements_.data())];
  const ElementFlow flow = sample_element_flow(sea, 0.5 * (xa + xb), t, derivatives);
  morison_element_load(element.coefficients, L, sea.rho(), flow, xa, xb, v.segment<3>(ia), v.segment<3>(ib),
                       a.segment<3>(ia), a.segment<3>(ib), mass_own_, mass_other_, derivatives, load);
  const double half_buoyancy = 0.5 * sea.rho() * sea.g() * element.coefficients.area() * L;  // N
  load.force[0].z() += half_buoyancy;
  load.force[1].z() += half_buoyancy;
}

Eigen::VectorXd StructureHydrodynamics::nodal_forces(const BeamStructure& structure, const SeaState& sea, double t,
                                                     const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                     const Eigen::VectorXd& a) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(structure.coordinates());
  ElementLoad load;
  NodeMoments moments;
  for (const SubmergedElement& e : elements_) {
    evaluate_all(structure, sea, t, e, q, v, a, false, load, moments);
    const BeamElementSpec& spec = structure.element_spec(e.element);
    const int node[2] = {spec.node_a, spec.node_b};
    for (int i = 0; i < 2; ++i) {
      f.segment<3>(6 * node[i]) += load.force[static_cast<size_t>(i)];
      if (!e.surface_piercing) continue;
      const Vector3 psi = q.segment<3>(6 * node[i] + 3);
      f.segment<3>(6 * node[i] + 3) += rotation_tangent<double>(psi).transpose() * moments.moment[static_cast<size_t>(i)];
    }
  }
  return f;
}

void StructureHydrodynamics::add_residual(const BeamStructure& structure, const SeaState& sea, double t,
                                          const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                          const Eigen::VectorXd& a, Eigen::VectorXd& r) const {
  if (!empty()) r -= nodal_forces(structure, sea, t, q, v, a);
}

namespace {

// The rotation rows' partials of R_i = -T(psi_i)^T M_i (M_i a world moment on node i, depending on the element's two
// node positions): -T_i^T dM_i/dx_j in the translation columns, -d(T(psi)^T M_i)/dpsi_i in node i's rotation ones.
void add_moment_partials(const Eigen::VectorXd& q, const int node[2],
                         const StructureHydrodynamics::NodeMoments& moments,
                         std::vector<Eigen::Triplet<double>>& entries) {
  using D3 = Dual<3>;
  for (int i = 0; i < 2; ++i) {
    const size_t ui = static_cast<size_t>(i);
    const Vector3 psi = q.segment<3>(6 * node[i] + 3);
    const Matrix3 Tt = rotation_tangent<double>(psi).transpose();
    for (int j = 0; j < 2; ++j) {
      const Matrix3 block = -Tt * moments.d_position[ui][static_cast<size_t>(j)];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) entries.emplace_back(6 * node[i] + 3 + r, 6 * node[j] + c, block(r, c));
    }
    Vec3<D3> psi_d;
    for (int k = 0; k < 3; ++k) psi_d[k] = D3::variable(psi[k], k);
    const Vec3<D3> generalised = rotation_tangent<D3>(psi_d).transpose() * moments.moment[ui].cast<D3>();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) entries.emplace_back(6 * node[i] + 3 + r, 6 * node[i] + 3 + c, -generalised[r].d[c]);
  }
}

}  // namespace

StructureHydrodynamics::Partials StructureHydrodynamics::partials(const BeamStructure& structure, const SeaState& sea,
                                                                  double t, const Eigen::VectorXd& q,
                                                                  const Eigen::VectorXd& v,
                                                                  const Eigen::VectorXd& a) const {
  std::vector<Eigen::Triplet<double>> entries[3];  // position, velocity, acceleration
  ElementLoad load;
  NodeMoments moments;
  for (const SubmergedElement& e : elements_) {
    evaluate_all(structure, sea, t, e, q, v, a, true, load, moments);
    const BeamElementSpec& spec = structure.element_spec(e.element);
    const int node[2] = {spec.node_a, spec.node_b};
    if (e.surface_piercing) add_moment_partials(q, node, moments, entries[0]);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {  // dR_i / d(.)_j = -dF_i / d(.)_j
        const size_t ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
        const Matrix3* blocks[3] = {&load.d_position[ui][uj], &load.d_velocity[ui][uj], &load.d_acceleration[ui][uj]};
        for (int kind = 0; kind < 3; ++kind)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) entries[kind].emplace_back(6 * node[i] + r, 6 * node[j] + c, -(*blocks[kind])(r, c));
      }
  }
  const int n = structure.coordinates();
  Partials out{Eigen::SparseMatrix<double>(n, n), Eigen::SparseMatrix<double>(n, n), Eigen::SparseMatrix<double>(n, n)};
  out.position.setFromTriplets(entries[0].begin(), entries[0].end());
  out.velocity.setFromTriplets(entries[1].begin(), entries[1].end());
  out.acceleration.setFromTriplets(entries[2].begin(), entries[2].end());
  return out;
}

Eigen::SparseMatrix<double> StructureHydrodynamics::jacobian(const BeamStructure& structure, const SeaState& sea,
                                                             double t, const Eigen::VectorXd& q,
                                                             const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                                             double c_q, double c_v, double c_a) const {
  const Partials p = partials(structure, sea, t, q, v, a);
  return c_q * p.position + c_v * p.velocity + c_a * p.acceleration;
}

}  // namespace floatdyn
