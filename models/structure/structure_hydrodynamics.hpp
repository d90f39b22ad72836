// Hydrodynamic loads on the submerged elements of a BeamStructure (issue 13): a flexible brace, pontoon, keel
// extension or riser below the water, in the same residual as the structure's elastic and inertial forces.
//
// Each such element is a sealed cylinder of outer diameter D (m) and reference length L = |X_B - X_A| (m), taken as
// fully submerged, with the Morison loads of a dynamic line's element (line_hydrodynamics.hpp) on the chord between
// its two nodes: Froude-Krylov with the fluid part of the added mass, rho V [(1 + Ca) P u' + (1 + CaAx) E u'];
// drag 1/2 rho Cd D L |w_n| w_n normal and 1/2 rho CdAx pi D L |w_t| w_t axial; added mass -rho V (Ca P + CaAx E)
// on the nodes' accelerations, distributed as the structural mass (lumped: half to each node; consistent:
// 1/3, 1/6); V = pi D^2 / 4 L; the flow at the chord's midpoint. And its buoyancy, half on each node:
//     F_A = F_B += rho g V / 2 e_z                                                                    (N)
// (MODEL §2.1, the closed-element accounting of §2.4: the element's weight is the structure's own gravity load).
// A surface-piercing element (SubmergedElement::surface_piercing) instead has the loads of
// surface_piercing_element.hpp on its wetted part, cut at the instantaneous surface, shared by the lever rule.
// The loads act on the nodes' translation rows, R -= F; the rotation rows get none (the chord carries them), but for
// a surface-piercing element's waterplane moment M_i, a world moment: R -= T(psi_i)^T M_i (beam_structure.hpp).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "models/mooring/line_hydrodynamics.hpp"
#include "models/mooring/line_type.hpp"
#include "models/structure/beam_structure.hpp"
#include "models/waves/sea_state.hpp"

namespace floatdyn {

struct SubmergedElement {
  int element = 0;     // in the BeamStructure
  // diameter D (m), added_mass_normal Ca, added_mass_tangential CaAx, drag_normal Cd, drag_tangential CdAx
  LineType coefficients;
  // Cut at the instantaneous surface (surface_piercing_element.hpp: the wetted part, its centre, the waterplane
  // moment) instead of taken as fully submerged; for an element near or across the still-water level.
  bool surface_piercing = false;
};

class StructureHydrodynamics {
 public:
  StructureHydrodynamics() = default;
  // Throws std::invalid_argument for an element index outside the structure or a diameter <= 0.
  StructureHydrodynamics(const BeamStructure& structure, std::vector<SubmergedElement> elements);

  bool empty() const { return elements_.empty(); }
  const std::vector<SubmergedElement>& elements() const { return elements_; }
  // The elements' displaced volume in still water at the reference geometry, sum of pi D^2 / 4 L times the part of
  // the chord below z = 0 (all of it for a submerged element) (m^3): their buoyancy is rho g times it.
  double displaced_volume(const BeamStructure& structure) const;

  // r -= the loads at time t (r, q, v, a: the structure's coordinates, 6 a node).
  void add_residual(const BeamStructure& structure, const SeaState& sea, double t, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& v, const Eigen::VectorXd& a, Eigen::VectorXd& r) const;
  // dR/dq, dR/dv and dR/da of the loads' terms (the translation blocks of each element's two nodes), structure-sized
  // matrices, from one evaluation.
  struct Partials {
    Eigen::SparseMatrix<double> position, velocity, acceleration;
  };
  Partials partials(const BeamStructure& structure, const SeaState& sea, double t, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& v, const Eigen::VectorXd& a) const;
  // c_q dR/dq + c_v dR/dv + c_a dR/da of the same.
  Eigen::SparseMatrix<double> jacobian(const BeamStructure& structure, const SeaState& sea, double t,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                       double c_q, double c_v, double c_a) const;
  // The loads on every node (N and N m, world forces on the translation rows, the generalised T^T M of the waterplane
  // moments on the rotation rows; structure-sized): what add_residual subtracts.
  Eigen::VectorXd nodal_forces(const BeamStructure& structure, const SeaState& sea, double t, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, const Eigen::VectorXd& a) const;

 private:
  void evaluate(const BeamStructure& structure, const SeaState& sea, double t, const SubmergedElement& element,
                const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool derivatives,
                ElementLoad& load) const;
 public:
  // The world moments on an element's two nodes (a surface-piercing element's waterplane moment) and their
  // partials in the two nodes' positions, d_position[i][j] = dM_i / dx_j.
  struct NodeMoments {
    std::array<Vector3, 2> moment{Vector3::Zero(), Vector3::Zero()};
    std::array<std::array<Matrix3, 2>, 2> d_position{{{Matrix3::Zero(), Matrix3::Zero()}, {Matrix3::Zero(), Matrix3::Zero()}}};
  };

 private:
  // The same for a surface-piercing element: the forces and moments, and with derivatives their partials from three
  // dual evaluations (in the positions, the velocities, the accelerations).
  void evaluate_piercing(const SeaState& sea, double t, const SubmergedElement& element, double L, const Vector3 x[2],
                         const Vector3 v[2], const Vector3 a[2], bool derivatives, ElementLoad& load,
                         NodeMoments& moments) const;
  // evaluate() and, for a surface-piercing element, its moments (zero otherwise).
  void evaluate_all(const BeamStructure& structure, const SeaState& sea, double t, const SubmergedElement& element,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool derivatives,
                    ElementLoad& load, NodeMoments& moments) const;

  std::vector<SubmergedElement> elements_;
  std::vector<double> reference_length_;  // m, per element of elements_
  double mass_own_ = 0.5, mass_other_ = 0.0;
};

}  // namespace floatdyn
