// A dynamic mooring line (MODEL §4): geometrically nonlinear truss elements between an anchor fixed in
// the world and a fairlead that moves with a body, with the line's mass, weight in water, Morison loads
// (line_hydrodynamics.hpp), seabed contact and friction (seabed.hpp).
//
// Nodes 0..N along the line: node 0 the anchor, node N the fairlead. The fairlead node IS the body's
// point, given by the caller (PointMotion: position, velocity, acceleration); the unknowns are the
// coordinates of the free nodes 1..N-1, x = [x_1; ...; x_{N-1}] (world frame, m), 3 (N - 1) of them.
// With a free end (DynamicLineSettings::free_end: a cable hanging from the body, a trailing line) node 0 is no
// anchor but a free node as the others: x = [x_0; ...; x_{N-1}], 3 N coordinates, no anchor force; the
// `anchor` given at construction is then only the direction in which a part on the seabed is laid out at first
// (initial_positions).
// Below, "free nodes" are 1..N-1, or 0..N-1 with a free end; first_free_node() is 1 or 0.
// The line is one or more sections in series, each of one LineType, an unstretched length and a number
// of elements of equal length; a joint node between two sections may carry a point mass m_p (kg) and a
// volume V_p (m^3), a clump weight or a buoy, with weight (m_p - rho V_p) g and no hydrodynamic load.
//
// Element from node A to node B, unstretched length L, current length l = |x_B - x_A| (Total
// Lagrangian, strain measured on the reference length):
//   strain       e = (l - L) / L,   strain rate e' = (x_B - x_A) . (x'_B - x'_A) / (l L)
//   tension      T = EA f(e) + BA e' g(e)                                               N
//   no compression: f(e) = e for e >= e0, (e + e0)^2 / (4 e0) for |e| < e0, 0 for e <= -e0 (C1: T and
//   dT/de are continuous; above e0 the tension is exact, below -e0 the element is slack). The damping
//   is gated by the smoothstep g(e) = s^2 (3 - 2 s), s = (e + e0) / (2 e0) clipped to [0, 1], so it
//   vanishes on slack elements; it may still give T < 0 when a nearly slack element shortens fast.
//   The strain energy is EA L phi(e), phi' = f: phi = e^2/2 + e0^2/6 (e >= e0), (e + e0)^3 / (12 e0).
//   force        T e_AB on A, -T e_AB on B (e_AB the unit vector from A to B)
// Mass: m L per element with m the mass per unstretched length, lumped (half to each node) or
// consistent (m L [[1/3, 1/6], [1/6, 1/3]] per coordinate direction). Weight in water per element
// (m - rho pi d^2/4) g L, half to each node, along -z.
//
// Residual of free node i (N): R_i = sum_j M_ij a_j - f_i(t, x, x', x'') with f_i every force on the
// node (tension, weight, Morison, seabed). In constraint mode a node held on the seabed has the rows
//   [t1 . (R_i - F_f); t2 . (R_i - F_f); n . (x_i - p)]
// (t1, t2, n the seabed's frame, so x, y, z rows for a flat seabed): the third is algebraic (m), and
// its reaction is lambda_i = n . R_i. The Jacobian rows of the free nodes are 3 x 3 blocks, tridiagonal
// in the nodes, written by hand; J = c_q dR/dx + c_v dR/dx' + c_a dR/dx''.
//
// Stick-slip seabed friction (a penalty seabed with Seabed::with_stick_slip, stick_slip_friction.hpp): each
// free node i also has a bristle z_i (2 components in the seabed plane), carried as the velocity of an
// auxiliary coordinate p_i (p_i' = z_i; p_i itself enters nothing), as the potential-flow radiation states are.
// Those 2 (N - 1) coordinates follow the nodes' 3 (N - 1), node i's at 3 (N - 1) + 2 (i - 1), with the rows
//   R_p,i = p_i'' - z_i'(z_i, T^T x_i')          (m/s; dR/da = I, so every integrator takes them as they are)
// and the friction -(F_n / d_s) A T (z_i + tau z_i') on the node rows. At rest the rows vanish identically, so
// statics holds p where it starts (StaticSettings::held). For the settling of a free decay's offset the
// bristles can be anchored (anchor_bristles): each z_i is then the static bristle of the node's displacement
// from the anchor point (stick_slip_friction.hpp), a function of x_i, and friction holds the lying chain
// where it lay; anchored_bristles gives the z_i to start the run from.
//
// Not thread-safe for one object: the constraint-mode contact set and the bristle anchors are state.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "models/common/vec.hpp"
#include "models/mooring/line_type.hpp"
#include "models/mooring/seabed.hpp"
#include "models/structure/body_motion.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

enum class MassModel {
  lumped,      // half of each element's mass (and added mass) on each node
  consistent,  // the consistent mass matrix of a 2-node bar
};

struct LineSection {
  LineType type;
  double length = 0.0;  // m, unstretched
  int elements = 1;     // equal elements
};

struct LineJoint {      // on the node between section k and section k + 1
  double mass = 0.0;    // kg, point mass
  double volume = 0.0;  // m^3, displaced volume
};

struct DynamicLineSettings {
  MassModel mass = MassModel::lumped;
  double slack_strain = 1e-6;  // -, e0 of the no-compression smoothing
  bool free_end = false;       // node 0 is a free end, not an anchor (see above)
};

// Mechanical energy of the line (J): kinetic 1/2 x'^T M x' of all nodes (the fairlead's share moving
// with the fairlead; structural mass only), strain sum EA L phi(e), potential of the weight in water
// sum W_i z_i. Seabed penalty springs and added mass are not included.
struct LineEnergy {
  double kinetic = 0.0;
  double strain = 0.0;
  double potential = 0.0;
  double total() const { return kinetic + strain + potential; }
};

// Power flows into the line (W); d(LineEnergy)/dt = total() along a solution.
struct LinePower {
  double fairlead = 0.0;       // by the body on the line: -F . r', F the line's force on the fairlead
  double hydrodynamic = 0.0;   // Morison loads (drag, Froude-Krylov, added mass) on all nodes
  double axial_damping = 0.0;  // -sum T_d l'
  double seabed = 0.0;         // penalty (elastic and damping) and friction forces
  double total() const { return fairlead + hydrodynamic + axial_damping + seabed; }
};

// Everything one evaluation of a line computes. Reused between calls (allocates only on the first).
class LineEvaluation {
 public:
  Eigen::VectorXd residual;    // 3 rows per free node (N, or m for algebraic rows), then the bristles' rows
  std::vector<double> jacobian;  // values of J in DynamicLine::pattern_entries() order (if requested)

  // Force by the line on the fairlead point (N): tension of the last element plus the fairlead node's
  // share of weight, Morison loads and inertia (-m_end r'' ...), i.e. -R_N.
  Vector3 fairlead_force = Vector3::Zero();
  // Its partial derivatives with respect to the fairlead's position, velocity and acceleration
  // (N/m, N s/m, kg) and to those of the last free node N-1 (filled with the Jacobian).
  Matrix3 force_d_fairlead_position, force_d_fairlead_velocity, force_d_fairlead_acceleration;
  Matrix3 force_d_node_position, force_d_node_velocity, force_d_node_acceleration;
  // Partial derivatives of the last free node's three residual rows with respect to the fairlead's
  // position, velocity and acceleration.
  Matrix3 rows_d_fairlead_position, rows_d_fairlead_velocity, rows_d_fairlead_acceleration;

  // Force by the line on the anchor (N), -R_0: tension of the first element plus the anchor node's share
  // of weight and Morison loads; zero for a free end.
  Vector3 anchor_force = Vector3::Zero();
  std::vector<double> tension;          // N, per element (elastic plus damping)
  std::vector<double> damping_tension;  // N, per element, BA e' g(e)
  std::vector<Vector3> hydrodynamic_force;  // N, per node 0..N
  std::vector<Vector3> seabed_force;        // N, per node: normal plus friction (0 for nodes 0 and N)
  std::vector<double> normal_force;         // N, per node: penalty force or reaction lambda

  double anchor_tension() const { return tension.front(); }  // N, first element
  double fairlead_tension() const { return fairlead_force.norm(); }

 private:
  friend class DynamicLine;
  std::vector<Vector3> x_, v_, a_;  // all nodes 0..N
  std::vector<Vector3> r_;          // R_i for all nodes, before the constraint rows
  std::vector<Matrix3> k_, c_, m_;  // dR_i/dx_j, dR_i/dx'_j, dR_i/dx''_j at 3 i + (j - i + 1)
  // Stick-slip, per node i: dR_i/dz_i (c_v), dR_p,i/dx_i (c_q), dR_p,i/dx'_i (c_v), dR_p,i/dz_i (c_v).
  std::vector<Eigen::Matrix<double, 3, 2>> node_d_bristle_;
  std::vector<Eigen::Matrix<double, 2, 3>> bristle_d_position_, bristle_d_velocity_;
  std::vector<Eigen::Matrix2d> bristle_d_bristle_;
};

class DynamicLine {
 public:
  // Throws std::invalid_argument for no section, a bad LineType, length or element count, fewer than
  // two elements in all, more joints than section boundaries, or a non-finite anchor.
  DynamicLine(std::vector<LineSection> sections, const Vector3& anchor, Seabed seabed = {},
              DynamicLineSettings settings = {}, std::vector<LineJoint> joints = {});

  int elements() const { return static_cast<int>(element_length_.size()); }  // N
  int nodes() const { return elements() + 1; }                               // N + 1
  // 3 node coordinates per free node, then 2 bristle coordinates per free node with stick-slip friction.
  int coordinates() const { return node_coordinates() + (has_bristles() ? 2 * free_nodes() : 0); }
  int node_coordinates() const { return 3 * free_nodes(); }                  // 3 (N - 1), or 3 N with a free end
  bool free_end() const { return settings_.free_end; }
  int first_free_node() const { return free_end() ? 0 : 1; }
  int free_nodes() const { return elements() - first_free_node(); }
  int node_coordinate(int node) const { return 3 * (node - first_free_node()); }  // first of a free node's three
  // The node behind node i in the chord x_{i+1} - x_behind that gives the seabed friction its axial direction:
  // i - 1, or i itself at a free end (node 0), where the chord is one-sided.
  static int behind_node(int i) { return i > 0 ? i - 1 : i; }
  bool has_bristles() const { return seabed_.stick_slip() != nullptr; }
  int bristle_coordinate(int node) const { return node_coordinates() + 2 * (node - first_free_node()); }
  const Vector3& anchor() const { return anchor_; }
  const Seabed& seabed() const { return seabed_; }
  const DynamicLineSettings& settings() const { return settings_; }
  const std::vector<LineSection>& sections() const { return sections_; }
  double unstretched_length() const { return arclength_.back(); }
  double arclength(int node) const { return arclength_[static_cast<size_t>(node)]; }  // m, from the anchor
  double element_length(int e) const { return element_length_[static_cast<size_t>(e)]; }
  const LineType& element_type(int e) const;
  // Per node 0..N: tributary length (L_{i-1} + L_i) / 2 (m), its length-weighted seabed friction
  // coefficients, point mass (kg) and volume (m^3) of a joint.
  double tributary_length(int node) const { return tributary_[static_cast<size_t>(node)]; }
  double friction_axial(int node) const { return friction_axial_[static_cast<size_t>(node)]; }
  double friction_transverse(int node) const { return friction_transverse_[static_cast<size_t>(node)]; }
  double point_mass(int node) const { return point_mass_[static_cast<size_t>(node)]; }
  double point_volume(int node) const { return point_volume_[static_cast<size_t>(node)]; }

  // World position of node i (0..N) for free-node coordinates x and the fairlead position.
  Vector3 node_position(int i, const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const;

  // With a free end: the line hanging straight down from the fairlead and, where it reaches the seabed, lying on
  // it towards the anchor point, every node at its unstretched arclength (statics then settles it). Otherwise:
  // free-node coordinates on the elastic catenary (catenary.hpp, no seabed friction) from the anchor to
  // the fairlead, each node at its unstretched arclength: the part on the seabed straight, the
  // suspended part along the catenary. A line of several sections uses one equivalent catenary (mean
  // weight, series EA). Without a seabed, or where no seabed catenary exists (fairlead not above the
  // anchor, line too short), a slack line hangs on the free inextensible catenary through both ends;
  // a taut, buoyant or vertical one is placed on the straight chord. rho, g of the water.
  Eigen::VectorXd initial_positions(const Vector3& fairlead, double rho, double g) const;

  // Residual and outputs at (t, x, x', x'') with the fairlead motion.
  void evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                const PointMotion<double>& fairlead, LineEvaluation& out) const;
  // The same, plus the Jacobian J = c_q dR/dx + c_v dR/dx' + c_a dR/dx'' and the fairlead partials.
  void evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                const PointMotion<double>& fairlead, double c_q, double c_v, double c_a,
                LineEvaluation& out) const;

  // Only what a line's outputs need, for an output instant: every element's tension (and its damping part) and
  // the forces on the fairlead and the anchor, equal to those evaluate computes; about the cost of the
  // truss forces alone (the Morison loads of the two end elements, no seabed). The residual, the per-node
  // forces and the Jacobian of out are left stale.
  void evaluate_end_forces(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                           const PointMotion<double>& fairlead, LineEvaluation& out) const;

  // (row, column) of every Jacobian entry, local indices, blocks of 3 x 3 for node pairs (i, i-1),
  // (i, i), (i, i+1); row-major inside a block. Includes every entry any contact state may fill.
  const std::vector<std::pair<int, int>>& pattern_entries() const { return entries_; }
  // Rows that are algebraic constraints now (constraint mode: the normal row of each held node).
  std::vector<bool> algebraic_rows() const;

  // Constraint mode: the nodes held on the seabed.
  const ContactSet& contacts() const { return contacts_; }
  void hold(int node) { contacts_.hold(node); }
  void release(int node) { contacts_.release(node); }
  // Holds every free node within tolerance (m) of the seabed or below it, releases the others.
  void hold_nodes_near_seabed(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead,
                              double tolerance);

  // Event functions (constraint mode, one per free node, g[i - first_free_node()] for node i): the height above the
  // seabed (m) of a free node, touchdown when it falls through zero; the reaction lambda (N) of a held
  // node, lift-off when it falls through zero (the seabed would pull). None in the other modes.
  int num_events() const;
  void events(const LineEvaluation& evaluation, const Eigen::Ref<const Eigen::VectorXd>& x,
              const Vector3& fairlead, Eigen::Ref<Eigen::VectorXd> g) const;
  // Handles event g[node - 1] crossing in direction (+1 rising, -1 falling): at touchdown the node is
  // held, put on the plane and its normal velocity set to zero (inelastic); at lift-off it is released.
  // Returns true if the contact set changed (the integrator must reinitialise).
  bool handle_event(int node, int direction, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd);

  // Stick-slip friction, statics: anchors every free node's bristle at its position in x (a settled line), so
  // that later evaluations take z_i = d_s Y(|u_i|) u_hat_i, u_i = T^T (x_i - a_i) / d_s, instead of the state;
  // release_bristle_anchors returns to the state. anchored_bristles: those z_i (2 (N - 1), the bristle part of
  // the velocity to start from) at x. No-ops without bristles.
  void anchor_bristles(const Eigen::Ref<const Eigen::VectorXd>& x);
  void release_bristle_anchors() { bristle_anchors_.clear(); }
  bool bristles_anchored() const { return !bristle_anchors_.empty(); }
  Eigen::VectorXd anchored_bristles(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  // Nodes in contact: held (constraint) or with d(x) < 0 (penalty); 0 without seabed.
  int nodes_in_contact(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const;
  // Unstretched length from the anchor to the last node of the run of contact nodes that starts at the
  // anchor (m).
  double seabed_length(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const;

  LineEnergy energy(const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                    const Eigen::Ref<const Eigen::VectorXd>& xd, const PointMotion<double>& fairlead) const;
  // From an evaluation at (x, x') with the fairlead motion.
  LinePower power(const LineEvaluation& evaluation, const Eigen::Ref<const Eigen::VectorXd>& xd,
                  const PointMotion<double>& fairlead) const;

 private:
  enum class Fill { residual, jacobian, end_forces };
  void evaluate_impl(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                     const PointMotion<double>& fairlead, Fill fill, double c_q, double c_v, double c_a,
                     LineEvaluation& out) const;
  void add_stick_slip_node(const StickSlipFriction& law, const Eigen::Matrix<double, 3, 2>& plane_basis, int i,
                           const Vector3& chord, const Eigen::Ref<const Eigen::VectorXd>& xd,
                           const Eigen::Ref<const Eigen::VectorXd>& xdd, bool jacobian, LineEvaluation& out) const;
  bool in_contact(int node, const Vector3& position) const;
  Eigen::VectorXd hanging_free_end(const Vector3& fairlead) const;
  double mass_own() const;
  double mass_other() const;

  std::vector<LineSection> sections_;
  Vector3 anchor_;
  Seabed seabed_;
  DynamicLineSettings settings_;
  std::vector<int> element_section_;    // section of each element
  std::vector<double> element_length_;  // m, L
  std::vector<double> inverse_element_length_;  // 1/m, 1 / L
  std::vector<double> arclength_;       // m, s of nodes 0..N
  std::vector<double> point_mass_;      // kg, per node
  std::vector<double> point_volume_;    // m^3, per node
  std::vector<double> tributary_;       // m, (L_{i-1} + L_i) / 2 per node
  std::vector<double> friction_axial_, friction_transverse_;  // per node, length-weighted
  std::vector<std::pair<int, int>> entries_;
  ContactSet contacts_;
  std::vector<Vector3> bristle_anchors_;  // m, per node 0..N when anchored (stick-slip statics)
};

}  // namespace floatdyn
