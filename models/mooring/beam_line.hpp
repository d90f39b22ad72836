// A dynamic mooring line with bending stiffness (issue 13): a power cable, a riser, a jumper. The line of
// dynamic_line.hpp with its truss elements replaced by geometrically exact beam elements (beam_element.hpp,
// assembled by beam_structure.hpp); the loads on the line are the truss line's, through the same functions:
// Morison per element (line_hydrodynamics.hpp, morison_element_load), weight in water per element
// (LineType::weight_in_water, half to each node), point masses and volumes at the section joints, and the
// seabed penalty contact and friction on the free nodes (seabed.hpp, seabed_penalty_node_load).
//
// Nodes 0..N along the line, node 0 the anchor, node N the fairlead. Every node has a rotation vector
// psi_i (rad, on a reference rotation: beam_structure.hpp); the free nodes 1..N-1 also their positions.
// Coordinates x = [x_1; ...; x_{N-1}; psi_0; ...; psi_N], 3 (N - 1) + 3 (N + 1) of them (without psi_0 when the
// anchor is clamped, without psi_N when the fairlead is); the translations come first and in the same order as
// the truss line's, so node_position is the same.
// Ends. The anchor's position is fixed, the fairlead's is the body point's (PointMotion). The fairlead is pinned
// (the default: its rotation free, no moment) or clamped (FairleadEnd): psi_N is then no coordinate either, the
// caller gives it with its rates (FairleadRotation: a clamp on a body turns with the body), and the line's
// moment on the body is BeamLineEvaluation::fairlead_moment. The anchor is pinned (the default) or clamped
// (AnchorEnd):
//   pinned:  psi_0 is a coordinate (no moment); with the fairlead pinned too the anchor holds the line's twist
//            about the reference axis through a torsional spring GJ / L_1 to the ground (L_1 the first element):
//            with both ends free in rotation a uniform twist of an isotropic line costs no energy and the static
//            Jacobian would be singular;
//   clamped: psi_0 = 0, no coordinate: the anchor node's frame is its reference frame, so the line leaves the
//            anchor along the horizontal reference axis (towards the fairlead), untwisted, as a cable held by a
//            buried or clamped end; the clamp takes the moment BeamLineEvaluation::anchor_moment.
//
// Section of the elements of a LineType (beam_section.hpp): EA, EI_y = EI_z = EI, GJ (EI / 1.3 if not
// given), shear stiffness GA_y = GA_z = EA (a cable's shear deformation is negligible; one-point
// integration does not lock), mass m, rotary inertia m d^2 / 16 about the bending axes and m d^2 / 8 about
// the axis (a solid circle of diameter d). The axial damping BA becomes the elements' stiffness-proportional
// damping beta = BA / EA on every strain (beam_element.hpp). Unlike the truss, the beam takes compression.
// The stress-free shape is straight: the structure's reference state is the line laid straight from the
// anchor along the horizontal direction to the fairlead given at construction.
//
// Residual rows (N for translations, N m for rotations): the beam structure's rows
//   R = M a + f_int(x, R, x', omega)  (translations),  T^T (J alpha + omega x J omega + m_int)  (rotations)
// minus the loads above on the translations. Jacobian J = c_q dR/dx + c_v dR/dx' + c_a dR/dx'': the beam
// structure's exact one (dual numbers) plus the loads' hand-written blocks.
//
// Fairlead coupling: the partials of the fairlead node's rows and of the rows next to the fairlead that a body
// carrying the fairlead needs for an exact coupled Jacobian (BeamLineEvaluation, fairlead_neighbours). The
// fairlead's prescribed coordinates E are its position (pinned) or its position and rotation vector (clamped).
//
// Free end (DynamicLineSettings::free_end): node 0 is no anchor but a free node, its position a coordinate as
// the others' (3 N translations) and its rotation vector psi_0 too; the fairlead must then be clamped (a free end
// and a pinned fairlead leave the line's twist free). The anchor point only sets the layout (dynamic_line.hpp).
//
// Not yet: the constraint seabed mode, rebasing of the rotations (the rotation vectors
// stay below 2 pi for a line that turns by less than that from its straight reference).
#pragma once

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "models/common/vec.hpp"
#include "models/mooring/dynamic_line.hpp"
#include "models/mooring/seabed.hpp"
#include "models/structure/beam_structure.hpp"
#include "models/structure/body_motion.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

// How a beam line's anchor holds it, and its fairlead (see the header).
enum class AnchorEnd { pinned, clamped };
enum class FairleadEnd { pinned, clamped };

// A clamped fairlead node's rotation vector psi_N (rad, on the node's reference frame: R_N = exp(psi_N), the
// reference being the straight line's) and its first and second time derivatives.
struct FairleadRotation {
  Vector3 psi = Vector3::Zero();
  Vector3 rate = Vector3::Zero();
  Vector3 acceleration = Vector3::Zero();
};

struct BeamLineEvaluation {
  Eigen::VectorXd residual;      // coordinates() rows
  std::vector<double> jacobian;  // values in BeamLine::pattern_entries() order (if requested)
  Vector3 fairlead_force = Vector3::Zero();  // N, by the line on the fairlead, -R_N (translation rows)
  Vector3 anchor_force = Vector3::Zero();    // N, by the line on the anchor, -R_0
  Vector3 anchor_moment = Vector3::Zero();   // N m, world axes, by the line on a clamped anchor (0 when pinned)
  Vector3 fairlead_moment = Vector3::Zero(); // N m, world axes, by the line on a clamped fairlead (0 when pinned)
  std::vector<double> tension;               // N, axial section force at each element's midpoint
  std::vector<double> bending_moment;        // N m, |M_2, M_3| at each element's midpoint
  std::vector<BeamResultants> section_forces;  // per element, at its midpoint (the two above are read from these)
  std::vector<Vector3> hydrodynamic_force;   // N, per node 0..N
  std::vector<Vector3> seabed_force;         // N, per node (0 for nodes 0 and N)

  // The fairlead node's residual rows r_E (structure order: 3 translation rows, N; then, clamped, 3 rotation
  // rows T(psi_N)^T m, N m), so that fairlead_force = -r_E's first three.
  Eigen::VectorXd fairlead_rows;
  // The fairlead coupling (filled with the Jacobian), as DynamicLine's (dynamic_line.hpp), with E the fairlead's
  // prescribed coordinates (its position; clamped, also psi_N) and x_c = BeamLine::fairlead_neighbours() (node
  // N-1's position and rotation vector, and psi_N when pinned): the partial derivatives of the "force" -r_E with
  // respect to E, E' and E'' (|E| x |E|) and to x_c, x_c', x_c'' (|E| x |x_c|), and of x_c's residual rows with
  // respect to E, E', E'' (|x_c| x |E|). Pinned, the first are those of fairlead_force in the fairlead's position,
  // velocity and acceleration (N/m, N s/m, kg).
  Eigen::MatrixXd force_d_fairlead_position, force_d_fairlead_velocity, force_d_fairlead_acceleration;
  Eigen::MatrixXd force_d_neighbour_position, force_d_neighbour_velocity, force_d_neighbour_acceleration;
  Eigen::MatrixXd neighbour_rows_d_fairlead_position, neighbour_rows_d_fairlead_velocity,
      neighbour_rows_d_fairlead_acceleration;

  double fairlead_tension() const { return fairlead_force.norm(); }
};

class BeamLine {
 public:
  // std::invalid_argument as DynamicLine, and for a section whose type has no EI > 0, a constraint-mode
  // seabed, or a fairlead (reference direction) on the anchor's vertical.
  BeamLine(std::vector<LineSection> sections, const Vector3& anchor, const Vector3& fairlead, Seabed seabed = {},
           DynamicLineSettings settings = {}, std::vector<LineJoint> joints = {},
           AnchorEnd anchor_end = AnchorEnd::pinned, FairleadEnd fairlead_end = FairleadEnd::pinned);

  int elements() const { return truss_.elements(); }
  int nodes() const { return truss_.nodes(); }
  int translations() const { return truss_.coordinates(); }       // 3 (N - 1), 3 N with a free end
  // 3 (N - 1) + 3 (N + 1), without psi_0 when the anchor is clamped and without psi_N when the fairlead is.
  int coordinates() const { return translations() + 3 * (last_rotation_node() + 1 - first_rotation_node()); }
  AnchorEnd anchor_end() const { return anchor_end_; }
  FairleadEnd fairlead_end() const { return fairlead_end_; }
  // The fairlead's prescribed coordinates: 3 (position) or 6 (position and rotation vector, clamped).
  int fairlead_coordinates() const { return fairlead_end_ == FairleadEnd::clamped ? 6 : 3; }
  // The last node with a rotation coordinate (N, or N - 1 when the fairlead is clamped).
  int last_rotation_node() const { return fairlead_end_ == FairleadEnd::clamped ? elements() - 1 : elements(); }
  // The first node with a rotation coordinate (0, or 1 when the anchor is clamped); node i's rotation vector is
  // at translations() + 3 (i - first_rotation_node()).
  int first_rotation_node() const { return anchor_end_ == AnchorEnd::clamped ? 1 : 0; }
  const Vector3& anchor() const { return truss_.anchor(); }
  double unstretched_length() const { return truss_.unstretched_length(); }
  double arclength(int node) const { return truss_.arclength(node); }
  // The truss line of the same sections, anchor, seabed and joints (its geometry and initial profile).
  const DynamicLine& truss() const { return truss_; }
  const BeamStructure& structure() const { return structure_; }

  Vector3 node_position(int i, const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const {
    return truss_.node_position(i, x, fairlead);
  }
  // The truss line's initial positions (DynamicLine::initial_positions) and every node's frame turned from
  // the reference axis onto the local chord direction (the mean of the adjacent elements').
  Eigen::VectorXd initial_positions(const Vector3& fairlead, double rho, double g) const;
  // The rotation vector psi_N of the fairlead node at rest on that initial profile: the reference axis turned
  // onto the profile's tangent at the fairlead (a clamp set to the line's departure direction at rest; from the
  // last three nodes, exact to second order in the element length).
  Vector3 fairlead_rotation_at_rest(const Vector3& fairlead, double rho, double g) const;

  // rotation: the clamped fairlead node's (the default: psi_N = 0, at rest, along the reference axis); ignored
  // when the fairlead is pinned.
  void evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                const PointMotion<double>& fairlead, BeamLineEvaluation& out,
                const FairleadRotation& rotation = {}) const;
  void evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                const PointMotion<double>& fairlead, double c_q, double c_v, double c_a,
                BeamLineEvaluation& out, const FairleadRotation& rotation = {}) const;

  // (row, column) of every Jacobian entry (local): all coordinates of node pairs (i, j), |i - j| <= 1.
  const std::vector<std::pair<int, int>>& pattern_entries() const { return entries_; }
  // The local coordinates coupled to the fairlead (BeamLineEvaluation's partials): node N-1's position (x, y,
  // z), then the rotation vectors of node N-1 and, pinned, of node N (9 or 6). The fairlead's rows depend on no
  // other coordinate, and no other row depends on the fairlead's motion.
  std::vector<int> fairlead_neighbours() const;

 private:
  void evaluate_impl(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                     const PointMotion<double>& fairlead, const FairleadRotation& rotation, bool jacobian,
                     double c_q, double c_v, double c_a, BeamLineEvaluation& out) const;
  // The rotation vector turning the reference axis onto the direction of chord, about axis x chord.
  Vector3 rotation_onto(const Vector3& chord) const;
  // Local coordinate of structure coordinate s = 6 i + c, -1 for the prescribed end positions.
  int local(int s) const;
  // Index in entries_ of the local pair (row, column), which must be in the pattern.
  int entry(int row, int column) const;
  // Structure coordinates of fairlead_neighbours().
  std::vector<int> neighbour_structure_coordinates() const;
  void clear_fairlead_coupling(BeamLineEvaluation& out) const;
  static void add_fairlead_load_block(bool row_is_fairlead, bool column_is_fairlead, const Matrix3& k,
                                      const Matrix3& c, const Matrix3& m, BeamLineEvaluation& out);
  void add_fairlead_structure_blocks(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                     BeamLineEvaluation& out) const;

  DynamicLine truss_;
  AnchorEnd anchor_end_;
  FairleadEnd fairlead_end_;
  Vector3 axis_;  // unit, the reference (straight) direction of the line
  BeamStructure structure_;
  std::vector<std::pair<int, int>> entries_;
  std::vector<int> entry_start_;  // per local row, the first entry of that row (entries_ sorted by row)
  // Per stored entry of the structure's Jacobian (its sparsity does not depend on the state), the index in
  // entries_ it adds to, or -1 for the prescribed ends' rows and columns.
  std::vector<int> structure_entries_;
};

}  // namespace floatdyn
