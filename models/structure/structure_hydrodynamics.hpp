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
// The loads act on the nodes' translation rows, R -= F; the rotation rows get none (the chord carries them).
#pragma once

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
};

class StructureHydrodynamics {
 public:
  StructureHydrodynamics() = default;
  // Throws std::invalid_argument for an element index outside the structure or a diameter <= 0.
  StructureHydrodynamics(const BeamStructure& structure, std::vector<SubmergedElement> elements);

  bool empty() const { return elements_.empty(); }
  const std::vector<SubmergedElement>& elements() const { return elements_; }
  // The submerged elements' displaced volume, sum of pi D^2 / 4 L (m^3): their buoyancy is rho g times it.
  double displaced_volume() const;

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
  // The loads on every node (N, world; structure-sized, zero on the rotation rows): what add_residual subtracts.
  Eigen::VectorXd nodal_forces(const BeamStructure& structure, const SeaState& sea, double t, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, const Eigen::VectorXd& a) const;

 private:
  void evaluate(const BeamStructure& structure, const SeaState& sea, double t, const SubmergedElement& element,
                const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, bool derivatives,
                ElementLoad& load) const;

  std::vector<SubmergedElement> elements_;
  std::vector<double> reference_length_;  // m, per element of elements_
  double mass_own_ = 0.5, mass_other_ = 0.0;
};

}  // namespace floatdyn
