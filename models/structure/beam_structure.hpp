// An assembly of geometrically exact beam elements (beam_element.hpp) on nodes with six coordinates each,
// with their mass, structural damping, gravity, point masses and dead nodal loads (issue 13).
//
// Coordinates of node i, q[6i .. 6i+5] = [x; psi] (m, rad): the world position and a rotation vector on
// top of a reference rotation kept by the structure, R_i = exp(skew(psi_i)) Rref_i (rotation_vector.hpp).
// v = q' and a = q'' are their rates, so the second-order form R(t, q, v, a) holds for rotations as for
// positions: omega_i = T(psi_i) psi_i', alpha_i = T psi_i'' + T'(psi_i, psi_i') psi_i', and a spin
// dtheta = T dpsi makes a world moment m the generalised force T^T m, as G^T does for the rigid body's
// angles (body_motion.hpp). T is singular only at |psi| = 2 pi; rebase_rotations() moves every node's
// rotation into Rref and sets psi = 0 (psi' = omega) without changing the motion, so a caller that re-bases
// whenever largest_rotation() grows past, say, pi (a load step, an event with re-initialisation) never
// approaches the singularity, whatever the size of the rotations (a beam rolled into a circle).
//
// Residual (N for the translation rows, N m for the rotation rows, rows 6i .. 6i+5):
//     R = M_t a_x + alpha M_t v_x + f_int(x, R, x', omega) - m g - F          (translations)
//     R = T^T (J alpha + omega x J omega + alpha_d J omega + m_int - M)         (rotations)
// with M_t the elements' translational mass (lumped: m L / 2 on each node; consistent: m L / 6 [2 1; 1 2])
// plus point masses; J = R_i J_i R_i^T the node's rotary inertia (always lumped: rho J, rho I_y, rho I_z
// times L / 2 of each element in its section axes, plus point inertias); f_int, m_int the elements'
// internal forces (elastic and stiffness-proportional damping); alpha, alpha_d the elements'
// mass-proportional damping coefficients on their share of mass and rotary inertia (Rayleigh damping per
// element set, MODEL Eq. 5-6: alpha M + beta K with K the elements' stiffness in the strain-rate form of
// beam_element.hpp), and the forces of the linear 6-DOF springs and dampers (spring_element.hpp) between
// two nodes or a node and the ground; F, M the dead nodal loads (world), times a load factor.
//
// The Jacobian J = c_q dR/dq + c_v dR/dv + c_a dR/da is the exact derivative by dual numbers: Dual<12>
// per element and per spring (their two nodes), Dual<6> per node.
//
// Not thread-safe for one object: the reference rotations are state (rebase_rotations).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "models/common/vec.hpp"
#include "models/structure/beam_element.hpp"
#include "models/structure/rayleigh_damping.hpp"
#include "models/structure/spring_element.hpp"

namespace floatdyn {

enum class BeamMassModel {
  lumped,      // half of each element's mass on each node
  consistent,  // m L / 6 [2 1; 1 2] per direction (linear shape functions); rotary inertia lumped
};

struct BeamNode {
  Vector3 position = Vector3::Zero();      // m, reference (world)
  Matrix3 frame = Matrix3::Identity();     // node frame to world in the reference state
};

struct BeamElementSpec {
  int node_a = 0;
  int node_b = 0;
  BeamSection section;
  Vector3 section_axis_2 = Vector3::UnitY();   // world direction of the section's axis 2 (made normal to the chord)
  RayleighCoefficients damping{0.0, 0.0};      // alpha (1/s) on the element's mass, beta (s) on its stiffness
};

// A rigid mass on a node. Without an offset: mass and inertia about the node (node frame). With an offset d
// (node frame) its centre of gravity is at x + R d, rigidly carried by the node, and its inertia is about that
// centre (a rotor-nacelle assembly on a tower-top node): the node rows get its d'Alembert force and moment
//     F = m (x'' + alpha x r + omega x (omega x r) - g),   r = R d                       (N)
//     M = r x F + I_w alpha + omega x (I_w omega),         I_w = R I R^T                  (N m)
struct BeamPointMass {
  int node = 0;
  double mass = 0.0;                       // kg
  Matrix3 inertia = Matrix3::Zero();       // kg m^2, about the node (no offset) or about its centre of gravity
  Vector3 offset = Vector3::Zero();        // m, centre of gravity from the node, node frame
};

// A dead load (fixed in the world) on a node.
struct BeamNodalLoad {
  int node = 0;
  Vector3 force = Vector3::Zero();   // N
  Vector3 moment = Vector3::Zero();  // N m
};

// Mechanical energy (J): kinetic 1/2 v_x^T M_t v_x + 1/2 omega^T J omega, strain sum U_e (and the springs'
// 1/2 Delta^T K Delta), potential of
// gravity -sum m_i g . x_i. The dead nodal loads' work is not included.
struct BeamEnergy {
  double kinetic = 0.0;
  double strain = 0.0;
  double gravity = 0.0;
  double total() const { return kinetic + strain + gravity; }
};

class BeamStructure {
 public:
  // std::invalid_argument for a node frame that is not a rotation, a node index out of range, an element or
  // spring joining a node to itself, a bad section or damping (beam_element.hpp), or a node that no element
  // and no spring uses.
  BeamStructure(std::vector<BeamNode> nodes, const std::vector<BeamElementSpec>& elements,
                BeamMassModel mass = BeamMassModel::lumped, const Vector3& gravity = Vector3::Zero(),
                const std::vector<BeamSpringSpec>& springs = {});

  void add_point_mass(const BeamPointMass& point);
  void add_nodal_load(const BeamNodalLoad& load);
  void set_load_factor(double factor) { load_factor_ = factor; }
  double load_factor() const { return load_factor_; }

  int nodes() const { return static_cast<int>(nodes_.size()); }
  int elements() const { return static_cast<int>(elements_.size()); }
  int springs() const { return static_cast<int>(springs_.size()); }
  int coordinates() const { return 6 * nodes(); }
  BeamMassModel mass_model() const { return mass_model_; }
  const BeamElement& element(int e) const { return elements_[static_cast<size_t>(e)]; }
  const BeamElementSpec& element_spec(int e) const { return specs_[static_cast<size_t>(e)]; }
  const BeamSpringSpec& spring_spec(int k) const { return spring_specs_[static_cast<size_t>(k)]; }
  const BeamNode& node(int i) const { return nodes_[static_cast<size_t>(i)]; }

  // q of the reference state for the current reference rotations (positions, psi = 0).
  Eigen::VectorXd reference_coordinates() const;
  // R_i = exp(psi_i) Rref_i.
  Matrix3 node_rotation(int i, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  BeamNodeState<double> node_state(int i, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v) const;

  // With `resultants`, also every element's section forces (resultants(e, q, v), elements() of them) from the
  // same evaluation of its internal forces.
  void residual(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                const Eigen::Ref<const Eigen::VectorXd>& a, Eigen::VectorXd& r,
                std::vector<BeamResultants>* resultants = nullptr) const;
  // J = c_q dR/dq + c_v dR/dv + c_a dR/da (coordinates() square).
  Eigen::SparseMatrix<double> jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const Eigen::Ref<const Eigen::VectorXd>& a, double c_q, double c_v,
                                       double c_a) const;
  // The part of jacobian() from the terms on node i (its node rows, the elements and springs that join it):
  // every entry of J in node i's rows and in its columns, exactly; other entries partly. For the coupling of
  // one node to something outside the structure (a mooring line's fairlead on a body).
  Eigen::SparseMatrix<double> node_jacobian(int i, const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& v,
                                            const Eigen::Ref<const Eigen::VectorXd>& a, double c_q, double c_v,
                                            double c_a) const;

  BeamEnergy energy(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const;
  // Section forces at the midpoint of element e (beam_element.hpp).
  BeamResultants resultants(int e, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v) const;

  // max_i |psi_i| (rad).
  double largest_rotation(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  // Rref_i <- exp(psi_i) Rref_i, psi_i <- 0, psi_i' <- omega_i = T(psi_i) psi_i' (the motion is unchanged;
  // accelerations must be re-computed by the caller, e.g. an integrator's re-initialisation).
  void rebase_rotations(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v);

  // Translational mass of node i (kg): its share of the elements' mass plus point masses (offset ones included).
  double node_mass(int i) const { return node_mass_[static_cast<size_t>(i)]; }

 private:
  template <class T>
  BeamNodeState<T> state(int i, const Vec6<T>& q, const Vec6<T>& v) const;
  // The 12 residual rows of element e's internal forces and consistent-mass terms.
  // With `resultants` (double only), also the element's section forces.
  template <class T>
  Eigen::Matrix<T, 12, 1> element_rows(int e, const Eigen::Matrix<T, 12, 1>& q, const Eigen::Matrix<T, 12, 1>& v,
                                       const Eigen::Matrix<T, 12, 1>& a,
                                       BeamResultants* resultants = nullptr) const;
  // The 12 rows of spring k's forces on (node_a, node_b); for a ground spring the first six are unused.
  template <class T>
  Eigen::Matrix<T, 12, 1> spring_rows(int k, const Eigen::Matrix<T, 12, 1>& q, const Eigen::Matrix<T, 12, 1>& v) const;
  // The 6 rows of node i's lumped inertia, mass-proportional damping, gravity and loads.
  template <class T>
  Vec6<T> node_rows(int i, const Vec6<T>& q, const Vec6<T>& v, const Vec6<T>& a) const;
  // jacobian() from the terms on node `only` (every term if only < 0).
  Eigen::SparseMatrix<double> jacobian_of_terms(int only, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& v,
                                                const Eigen::Ref<const Eigen::VectorXd>& a, double c_q, double c_v,
                                                double c_a) const;

  std::vector<BeamNode> nodes_;
  std::vector<BeamElementSpec> specs_;
  std::vector<BeamElement> elements_;
  std::vector<BeamSpringSpec> spring_specs_;
  std::vector<SpringElement> springs_;
  BeamMassModel mass_model_;
  Vector3 gravity_;
  std::vector<Matrix3> reference_rotation_;      // Rref_i
  std::vector<double> node_mass_;                // kg, total translational mass on the node
  std::vector<double> node_lumped_mass_;         // kg, what the node rows carry (lumped shares, point masses)
  std::vector<double> node_damped_mass_;         // kg/s, alpha-weighted lumped shares
  std::vector<Matrix3> node_inertia_;            // kg m^2, node frame
  std::vector<Matrix3> node_damped_inertia_;     // kg m^2 / s, node frame
  std::vector<BeamNodalLoad> loads_;
  std::vector<BeamPointMass> offset_masses_;     // point masses with an offset (the others are in node_*)
  double load_factor_ = 1.0;
};

}  // namespace floatdyn
