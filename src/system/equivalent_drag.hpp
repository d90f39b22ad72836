// The paper's equivalent drag of the mooring lines for the quasi-static model (MODEL §2.7, Eq. 9-11): when the
// lines are quasi-static their current drag is lumped into the platform's drag coefficient,
//
//   C_d^Q = C_d^D + F_D,lines / (1/2 rho U^2 S),    F_D,lines = sum_i 1/2 rho C_D U_i^2 D L_i,
//
// with U the current at the surface, U_i at the depth of line segment i (the model's current profile, or the
// paper's 1/7 power law when the model has none), L_i the segment's projected vertical length, C_D and D the
// line type's normal drag coefficient Cdn and diameter, S the wetted members' area projected on the plane
// normal to the current, and C_d^D (the platform's own coefficient) the members' drag coefficients averaged
// over that area. The lines lie on their catenaries at the still-water equilibrium.
#pragma once

#include "src/io/model_description.hpp"

namespace floatdyn {

struct EquivalentDrag {
  double current = 0.0;           // m/s, U at the surface
  double projected_area = 0.0;    // m^2, S
  double platform_cd = 0.0;       // C_d^D
  double line_force = 0.0;        // N, F_D,lines
  double mooring_cd = 0.0;        // C_D^Mooring = F_D,lines / (1/2 rho U^2 S)
  double quasi_static_cd = 0.0;   // C_d^Q = C_d^D + C_D^Mooring
};

EquivalentDrag equivalent_drag(const ModelDescription& model, double current_speed);

}  // namespace floatdyn
