// A linear 6-DOF spring and damper between two nodes, or between a node and the ground (the paper's spring
// elements, issue 13): a bushing, a flexible joint, a foundation's stiffness.
//
// Its deformation, in world axes, from the reference state (node positions X, node frames R0):
//     Delta = [x_B - x_A - (X_B - X_A); phi],   phi = log(D),  D = S_B S_A^T,  S = R R0^T   (m, rad)
// with S the rotation of each node from its reference (identity and x = X for the ground). Generalised force
//     sigma = K Delta + C Delta',   Delta' = [x'_B - x'_A; phi'],  phi' = T(phi)^-1 (omega_B - D omega_A)
// with K, C given 6 x 6 (N/m, N/rad, N m/m, N m/rad; and N s/m, ... for C) in world axes. From the variation
// dphi = T(phi)^-1 (dtheta_B - D dtheta_A) (rotation_vector.hpp), the forces on the nodes (the internal forces
// of the residual, dU = sigma . dDelta for the elastic part U = 1/2 Delta^T K Delta when K is symmetric):
//     f_xB = sigma_t,  f_xA = -sigma_t,  m_B = T(phi)^-T sigma_r,  m_A = -D^T T(phi)^-T sigma_r
// For small relative rotations these are the linear spring's K and C exactly. The translational force acts at
// the nodes, so between two distinct points it carries no moment of its own: the element is meant for
// coincident nodes (or a node and the ground); join distinct points by a beam. Relative rotations < pi.
#pragma once

#include <stdexcept>

#include "models/common/vec.hpp"
#include "models/structure/beam_element.hpp"
#include "models/structure/rotation_vector.hpp"

namespace floatdyn {

struct BeamSpringSpec {
  int node_a = -1;                    // -1: the ground
  int node_b = 0;
  Matrix6 stiffness = Matrix6::Zero();  // K, world axes
  Matrix6 damping = Matrix6::Zero();    // C, world axes
};

class SpringElement {
 public:
  // Reference positions and frames of both ends (for the ground: any fixed point and frame, usually the
  // node's own). std::invalid_argument for non-finite matrices.
  SpringElement(const Vector3& position_a, const Matrix3& frame_a, const Vector3& position_b, const Matrix3& frame_b,
                const Matrix6& stiffness, const Matrix6& damping)
      : offset_(position_b - position_a), frame_a_(frame_a), frame_b_(frame_b), stiffness_(stiffness), damping_(damping) {
    if (!stiffness.allFinite() || !damping.allFinite() || !offset_.allFinite())
      throw std::invalid_argument("spring element: stiffness, damping and positions must be finite");
  }

  const Matrix6& stiffness() const { return stiffness_; }
  const Matrix6& damping() const { return damping_; }

  // Delta (m, rad).
  template <class T>
  Vec6<T> deformation(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    const Mat3<T> d = relative(a, b);
    Vec6<T> delta;
    delta.template head<3>() = b.position - a.position - offset_.cast<T>();
    delta.template tail<3>() = rotation_vector_of<T>(d);
    return delta;
  }

  // U = 1/2 Delta^T K Delta (J).
  template <class T>
  T energy(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    const Vec6<T> delta = deformation(a, b);
    return 0.5 * delta.dot(stiffness_.cast<T>() * delta);
  }

  // Forces on both ends (see above), world frame.
  template <class T>
  BeamElementForces<T> internal_forces(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    const Mat3<T> d = relative(a, b);
    const Vec3<T> phi = rotation_vector_of<T>(d);
    const Mat3<T> t_inverse = rotation_tangent_inverse<T>(phi);
    Vec6<T> delta, rate;
    delta.template head<3>() = b.position - a.position - offset_.cast<T>();
    delta.template tail<3>() = phi;
    rate.template head<3>() = b.velocity - a.velocity;
    rate.template tail<3>() = t_inverse * (b.angular_velocity - d * a.angular_velocity);
    const Vec6<T> sigma = stiffness_.cast<T>() * delta + damping_.cast<T>() * rate;
    const Vec3<T> moment = t_inverse.transpose() * Vec3<T>(sigma.template tail<3>());
    BeamElementForces<T> f;
    f.force_b = sigma.template head<3>();
    f.force_a = -f.force_b;
    f.moment_b = moment;
    f.moment_a = -(d.transpose() * moment);
    return f;
  }

 private:
  template <class T>
  Mat3<T> relative(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    return (b.rotation * frame_b_.transpose().cast<T>()) * (a.rotation * frame_a_.transpose().cast<T>()).transpose();
  }

  Vector3 offset_;
  Matrix3 frame_a_, frame_b_;
  Matrix6 stiffness_, damping_;
};

}  // namespace floatdyn
