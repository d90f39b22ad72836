// A geometrically exact 3-D beam element (Simo-Reissner, issue 13): two nodes A, B, each with a world
// position x and a rotation R (node frame to world), linear interpolation of the position and the
// relative rotation interpolated on the rotation group (Crisfield & Jelenic 1999, objective and
// path-independent), strains at the element midpoint (one-point integration: no shear locking).
//
// Section frames S_A = R_A Q_A, S_B = R_B Q_B (Q the constant section frame in each node's frame; both
// equal to the element's reference frame [e1 e2 e3] in the reference state, e1 along the chord).
// Relative rotation and midpoint frame:
//     phi = log(S_A^T S_B)  (rad, material),     R_m = S_A exp(phi / 2)
// Material strains, exact for any size of rotation (L0 the reference length, d = x_B - x_A):
//     Gamma = R_m^T d / L0 - e1    (axial strain, two shear strains; -)
//     K     = phi / L0             (twist, two bending curvatures; 1/m)
// Strain energy U = L0 / 2 (Gamma . C_N Gamma + K . C_M K) (J, beam_section.hpp).
//
// Variations under spatial spins dtheta_A, dtheta_B (dS = skew(dtheta) S) and position variations:
//     dphi     = T(phi)^-1 S_A^T (dtheta_B - dtheta_A)                       (rotation_vector.hpp)
//     dTheta_m = R_m^T dtheta_A + T(phi/2)^T dphi / 2                        (material spin of R_m)
//     dGamma   = R_m^T (dx_B - dx_A) / L0 + skew(g) dTheta_m,  g = Gamma + e1
//     dK       = dphi / L0
// so that the internal forces dU = f_xA.dx_A + f_xB.dx_B + f_tA.dtheta_A + f_tB.dtheta_B are
//     n = R_m N,  f_xB = n,  f_xA = -n                                       (N)
//     c = L0 N x g,  mu = M + T(phi/2) c / 2,  s = S_A T(phi)^-T mu
//     f_tA = R_m c - s,  f_tB = s                                            (N m)
// with the resultants N = C_N Gamma, M = C_M K. They balance (sum of forces and of moments about any point
// zero). Stiffness-proportional damping: the same map applied to C (Gamma + beta Gamma'), C (K + beta K'),
// with the strain rates from the same relations with the velocities x', angular velocities omega:
//     phi' = T(phi)^-1 S_A^T (omega_B - omega_A),  Theta_m' = R_m^T omega_A + T(phi/2)^T phi' / 2
//     Gamma' = R_m^T (x'_B - x'_A) / L0 + skew(g) Theta_m',  K' = phi' / L0
// a damping that does no work on rigid motions (the strain rates vanish there).
//
// Templated on the scalar: the element's Jacobian is the derivative of these expressions by dual numbers.
// Valid for relative rotations |phi| < pi within one element (rotation_vector.hpp).
#pragma once

#include "models/common/vec.hpp"
#include "models/structure/beam_section.hpp"
#include "models/structure/rotation_vector.hpp"

namespace floatdyn {

// The motion of one node: world position and velocity, rotation (node frame to world) and world angular
// velocity.
template <class T>
struct BeamNodeState {
  Vec3<T> position;          // m
  Vec3<T> velocity;          // m/s
  Mat3<T> rotation;          // -
  Vec3<T> angular_velocity;  // rad/s
};

// Internal (resisting) forces of an element on its nodes: dU = sum force . dx + moment . dtheta, so they
// enter a residual M a - f with a plus sign. World frame.
template <class T>
struct BeamElementForces {
  Vec3<T> force_a, moment_a;  // N, N m
  Vec3<T> force_b, moment_b;  // N, N m
};

template <class T>
struct BeamStrains {
  Vec3<T> force_strain;    // Gamma: axial strain, shear strains along section axes 2, 3 (-)
  Vec3<T> curvature;       // K: twist, curvatures about section axes 2, 3 (1/m)
  Vec3<T> relative_rotation;  // phi = L0 K (rad)
  Mat3<T> midpoint_frame;     // R_m (section frame at the midpoint, to world)
};

// Section forces at the element midpoint, in the midpoint section frame (elastic plus damping).
struct BeamResultants {
  Vector3 force = Vector3::Zero();   // N: axial (tension > 0), shear along axes 2, 3
  Vector3 moment = Vector3::Zero();  // N m: torsion, bending about axes 2, 3
  Matrix3 frame = Matrix3::Identity();  // R_m, midpoint section frame to world
};

class BeamElement {
 public:
  // Reference positions and node frames of the two nodes; the section's axis 2 is the component of
  // section_axis_2 (world) normal to the chord (std::invalid_argument if it is nearly along the chord,
  // the nodes coincide or the section is invalid). stiffness_proportional: beta (s) >= 0.
  BeamElement(const Vector3& position_a, const Matrix3& frame_a, const Vector3& position_b, const Matrix3& frame_b,
              const Vector3& section_axis_2, const BeamSection& section, double stiffness_proportional = 0.0);

  double length() const { return length_; }                          // L0, m
  const BeamSection& section() const { return section_; }
  const Matrix3& reference_frame() const { return reference_frame_; }  // [e1 e2 e3] (world)
  const Matrix3& section_in_node_a() const { return q_a_; }           // Q_A
  const Matrix3& section_in_node_b() const { return q_b_; }           // Q_B
  double stiffness_proportional_damping() const { return beta_; }     // s

  template <class T>
  BeamStrains<T> strains(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    BeamStrains<T> e;
    const Mat3<T> s_a = a.rotation * q_a_.cast<T>();
    const Mat3<T> s_b = b.rotation * q_b_.cast<T>();
    e.relative_rotation = rotation_vector_of<T>(s_a.transpose() * s_b);
    e.midpoint_frame = s_a * rotation_from_vector<T>(e.relative_rotation * 0.5);
    e.force_strain = e.midpoint_frame.transpose() * (b.position - a.position) / length_;
    e.force_strain[0] -= 1.0;
    e.curvature = e.relative_rotation / length_;
    return e;
  }

  // U = L0 / 2 (Gamma . C_N Gamma + K . C_M K) (J).
  template <class T>
  T strain_energy(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    const BeamStrains<T> e = strains(a, b);
    T u(0.0);
    for (int i = 0; i < 3; ++i) {
      u += force_stiffness_[i] * e.force_strain[i] * e.force_strain[i] +
           moment_stiffness_[i] * e.curvature[i] * e.curvature[i];
    }
    return 0.5 * length_ * u;
  }

  // Elastic plus stiffness-proportional damping forces (see above).
  template <class T>
  BeamElementForces<T> internal_forces(const BeamNodeState<T>& a, const BeamNodeState<T>& b) const {
    Vec3<T> force_resultant, moment_resultant;
    return forces_and_resultants(a, b, force_resultant, moment_resultant);
  }

  BeamResultants resultants(const BeamNodeState<double>& a, const BeamNodeState<double>& b) const;

  // The map of the header, also returning the material resultants N, M (elastic plus damping) and, if asked,
  // the midpoint section frame R_m they are in.
  template <class T>
  BeamElementForces<T> forces_and_resultants(const BeamNodeState<T>& a, const BeamNodeState<T>& b,
                                             Vec3<T>& force_resultant, Vec3<T>& moment_resultant,
                                             Mat3<T>* midpoint_frame = nullptr) const {
    const Mat3<T> s_a = a.rotation * q_a_.cast<T>();
    const Mat3<T> s_b = b.rotation * q_b_.cast<T>();
    const Vec3<T> phi = rotation_vector_of<T>(s_a.transpose() * s_b);
    const Vec3<T> half = phi * 0.5;
    const Mat3<T> r_m = s_a * rotation_from_vector<T>(half);
    const Mat3<T> t_half = rotation_tangent<T>(half);
    const Mat3<T> t_inverse = rotation_tangent_inverse<T>(phi);
    const Vec3<T> g = r_m.transpose() * (b.position - a.position) / length_;  // Gamma + e1
    Vec3<T> gamma = g;
    gamma[0] -= 1.0;
    Vec3<T> kappa = phi / length_;
    if (beta_ > 0.0) {
      const Vec3<T> phi_rate = t_inverse * (s_a.transpose() * (b.angular_velocity - a.angular_velocity));
      const Vec3<T> spin_rate = r_m.transpose() * a.angular_velocity + 0.5 * (t_half.transpose() * phi_rate);
      const Vec3<T> gamma_rate = r_m.transpose() * (b.velocity - a.velocity) / length_ + g.cross(spin_rate);
      gamma += beta_ * gamma_rate;
      kappa += (beta_ / length_) * phi_rate;
    }
    for (int i = 0; i < 3; ++i) {
      force_resultant[i] = force_stiffness_[i] * gamma[i];
      moment_resultant[i] = moment_stiffness_[i] * kappa[i];
    }
    const Vec3<T> c = force_resultant.cross(g) * length_;
    const Vec3<T> mu = moment_resultant + 0.5 * (t_half * c);
    const Vec3<T> s = s_a * (t_inverse.transpose() * mu);
    BeamElementForces<T> f;
    f.force_b = r_m * force_resultant;
    f.force_a = -f.force_b;
    f.moment_b = s;
    f.moment_a = r_m * c - s;
    if (midpoint_frame) *midpoint_frame = r_m;
    return f;
  }

 private:
  double length_;
  BeamSection section_;
  Matrix3 reference_frame_;
  Matrix3 q_a_, q_b_;
  Vector3 force_stiffness_, moment_stiffness_;
  double beta_;
};

}  // namespace floatdyn
