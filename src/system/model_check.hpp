// What `floatdyn check` reports about a model at its static equilibrium in still water: mass properties,
// displaced volume and hydrostatic stiffness, the linearised mooring stiffness, the rigid-body mass with
// Morison added mass, the uncoupled natural periods T_i = 2 pi sqrt((M + A)_ii / K_ii) and the coupled rigid-body
// modes of K phi = w^2 (M + A) phi.
#pragma once

#include <string>
#include <vector>

#include "models/common/vec.hpp"
#include "src/io/model_description.hpp"
#include "src/system/structure_modes.hpp"

namespace floatdyn {

struct LineCheck {
  std::string name;
  double fairlead_tension = 0.0;  // N
  double anchor_tension = 0.0;    // N
  double seabed_length = 0.0;     // m
  // Dynamic lines (elements > 0): the element length L_e = L / N, the resolved axial damping BA (an input
  // -zeta resolved for this line's L_e), its fraction of critical damping zeta = BA / (L_e sqrt(EA w)) and the
  // frequency (2 / L_e) sqrt(EA / w) / (2 pi) of the element's axial mode (models/mooring/line_type.hpp).
  int elements = 0;
  double element_length = 0.0;        // m
  double axial_damping = 0.0;         // N s
  double axial_damping_ratio = 0.0;   // -
  double axial_mode_frequency = 0.0;  // Hz
  // Beam lines (bending_stiffness > 0): EI (N m^2), how each end holds the line ("pinned" or "clamped") and the
  // moment a clamped end takes at rest (N m, the norm of the world moment; 0 when pinned).
  double bending_stiffness = 0.0;
  std::string anchor_end, fairlead_end;
  double anchor_moment = 0.0, fairlead_moment = 0.0;
};

// One undamped rigid-body mode of K phi = w^2 (M + A) phi at equilibrium.
struct CoupledMode {
  double period = 0.0;     // s, 2 pi / w (0 if w^2 <= 0: statically unstable; infinite if unrestrained)
  int dominant_dof = 0;    // the DOF with the largest share of the mode's kinetic energy phi_i (M + A)_ii phi_i
  Vector6 shape = Vector6::Zero();  // phi, scaled so that its dominant component is 1
};

struct ModelCheck {
  double mass = 0.0;                          // kg, all rigid masses
  Vector3 centre_of_gravity = Vector3::Zero(); // m
  Vector6 equilibrium = Vector6::Zero();      // m, rad
  double displaced_volume = 0.0;              // m^3 at equilibrium
  int strips = 0, faces = 0;
  // With potential flow: the radiation memory in one line (its kind, pairs, states and the state-space fit's
  // largest error), empty without.
  std::string radiation_memory;
  Matrix6 mass_matrix = Matrix6::Zero();      // dR/da at equilibrium: M + Morison added mass
  Matrix6 hydrostatic_stiffness = Matrix6::Zero();  // -dQ_hydro/dq
  Matrix6 gravity_stiffness = Matrix6::Zero();      // -dQ_gravity/dq
  Matrix6 mooring_stiffness = Matrix6::Zero();      // -dQ_mooring/dq
  Matrix6 total_stiffness = Matrix6::Zero();        // dR/dq
  std::vector<int> unrestrained;                    // coordinates without restoring stiffness (no mooring)
  Vector6 natural_periods = Vector6::Zero();        // s, uncoupled estimates (0 where K_ii <= 0, infinite
                                                    // for an unrestrained coordinate)
  std::vector<CoupledMode> coupled_modes;           // six, in the order of their dominant DOF
  Vector6 radiation_damping = Vector6::Zero();      // kg/s, N m s/rad (hydro.radiation_damping)
  std::vector<std::string> radiation_source;        // "given", "band average of <file>", or empty
  Matrix6 rayleigh_damping = Matrix6::Zero();       // hydro.rayleigh_damping at equilibrium
  std::vector<LineCheck> lines;
  // With a flexible structure: its mass (kg; `mass` is the rigid body's) and the first modes of the platform with
  // the structure (structure_modes.hpp), rigid-body modes included.
  double structure_mass = 0.0;
  double structure_displaced_volume = 0.0;  // m^3, of its hydrodynamic elements in still water (structure_hydrodynamics.hpp)
  int structure_submerged_elements = 0;     // its elements with hydrodynamic loads (Cd or Ca), surface-piercing included
  int structure_piercing_elements = 0;      // of those, the ones cut at the surface
  std::vector<StructureMode> structure_modes;
};

ModelCheck check_model(const ModelDescription& model);

}  // namespace floatdyn
