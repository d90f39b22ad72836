#include "models/structure/beam_element.hpp"

#include <cmath>
#include <stdexcept>

namespace floatdyn {

BeamElement::BeamElement(const Vector3& position_a, const Matrix3& frame_a, const Vector3& position_b,
                         const Matrix3& frame_b, const Vector3& section_axis_2, const BeamSection& section,
                         double stiffness_proportional)
    : length_((position_b - position_a).norm()),
      section_(section),
      force_stiffness_(section.force_stiffness()),
      moment_stiffness_(section.moment_stiffness()),
      beta_(stiffness_proportional) {
  check_beam_section(section);
  if (!(length_ > 0.0) || !std::isfinite(length_)) throw std::invalid_argument("beam element: the two nodes coincide");
  if (!(beta_ >= 0.0) || !std::isfinite(beta_))
    throw std::invalid_argument("beam element: stiffness-proportional damping must be >= 0");
  const Vector3 e1 = (position_b - position_a) / length_;
  Vector3 e2 = section_axis_2 - section_axis_2.dot(e1) * e1;
  if (!(e2.norm() > 1e-6 * section_axis_2.norm()))
    throw std::invalid_argument("beam element: the section's axis 2 is along the element's axis");
  e2.normalize();
  reference_frame_.col(0) = e1;
  reference_frame_.col(1) = e2;
  reference_frame_.col(2) = e1.cross(e2);
  q_a_ = frame_a.transpose() * reference_frame_;
  q_b_ = frame_b.transpose() * reference_frame_;
}

BeamResultants BeamElement::resultants(const BeamNodeState<double>& a, const BeamNodeState<double>& b) const {
  BeamResultants r;
  forces_and_resultants(a, b, r.force, r.moment, &r.frame);
  return r;
}

}  // namespace floatdyn
