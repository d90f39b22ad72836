#include "models/structure/structure_hydrodynamics.hpp"

#include <stdexcept>
#include <utility>
#include <string>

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

double StructureHydrodynamics::displaced_volume() const {
  double volume = 0.0;
  for (size_t k = 0; k < elements_.size(); ++k) volume += elements_[k].coefficients.area() * reference_length_[k];
  return volume;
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
  for (const SubmergedElement& e : elements_) {
    evaluate(structure, sea, t, e, q, v, a, false, load);
    const BeamElementSpec& spec = structure.element_spec(e.element);
    f.segment<3>(6 * spec.node_a) += load.force[0];
    f.segment<3>(6 * spec.node_b) += load.force[1];
  }
  return f;
}

void StructureHydrodynamics::add_residual(const BeamStructure& structure, const SeaState& sea, double t,
                                          const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                          const Eigen::VectorXd& a, Eigen::VectorXd& r) const {
  if (!empty()) r -= nodal_forces(structure, sea, t, q, v, a);
}

StructureHydrodynamics::Partials StructureHydrodynamics::partials(const BeamStructure& structure, const SeaState& sea,
                                                                  double t, const Eigen::VectorXd& q,
                                                                  const Eigen::VectorXd& v,
                                                                  const Eigen::VectorXd& a) const {
  std::vector<Eigen::Triplet<double>> entries[3];  // position, velocity, acceleration
  ElementLoad load;
  for (const SubmergedElement& e : elements_) {
    evaluate(structure, sea, t, e, q, v, a, true, load);
    const BeamElementSpec& spec = structure.element_spec(e.element);
    const int node[2] = {spec.node_a, spec.node_b};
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
