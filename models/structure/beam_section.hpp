// Cross-section properties of a beam (issue 13), in the section's own frame: axis 1 along the beam,
// axes 2 and 3 (y, z) the principal axes of the section.
//
// Stress resultants from the material strains (beam_element.hpp): axial and shear force N = C_N Gamma
// with C_N = diag(EA, GA_y, GA_z), moments M = C_M K with C_M = diag(GJ, EI_y, EI_z). GA is the effective
// shear stiffness kappa G A (kappa = 0.5 for a thin-walled tube, 0.9 for a solid circle; Cowper 1966); a
// large GA gives Euler-Bernoulli behaviour (the elements integrate shear at one point, so they do not lock).
// Inertia per unit length: m (kg/m) for translation, rho J, rho I_y, rho I_z (kg m) for rotation about
// the section axes 1, 2, 3.
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "models/common/vec.hpp"

namespace floatdyn {

struct BeamSection {
  double axial_stiffness = 0.0;       // EA, N
  double shear_stiffness_y = 0.0;     // GA_y (effective, kappa G A), N
  double shear_stiffness_z = 0.0;     // GA_z, N
  double torsional_stiffness = 0.0;   // GJ, N m^2
  double bending_stiffness_y = 0.0;   // EI_y, about section axis 2, N m^2
  double bending_stiffness_z = 0.0;   // EI_z, about section axis 3, N m^2
  double mass_per_length = 0.0;       // m, kg/m
  double polar_inertia_per_length = 0.0;  // rho J, kg m
  double inertia_y_per_length = 0.0;      // rho I_y, kg m
  double inertia_z_per_length = 0.0;      // rho I_z, kg m

  Vector3 force_stiffness() const { return {axial_stiffness, shear_stiffness_y, shear_stiffness_z}; }
  Vector3 moment_stiffness() const { return {torsional_stiffness, bending_stiffness_y, bending_stiffness_z}; }
  // Rotary inertia per length about the section axes (kg m), diagonal in the section frame.
  Vector3 rotary_inertia() const { return {polar_inertia_per_length, inertia_y_per_length, inertia_z_per_length}; }
};

// A circular tube of outer diameter D and wall thickness t (m; t = D / 2 for a solid bar) of a material with
// Young's modulus E, shear modulus G (Pa) and density rho (kg/m^3): A = pi (D^2 - d^2) / 4, d = D - 2 t,
// I = pi (D^4 - d^4) / 64, J = 2 I; EA, EI_y = EI_z = E I, GJ = G J, GA = kappa G A with Cowper's kappa for a
// tube, 6 (1 + nu)(1 + c^2)^2 / ((7 + 6 nu)(1 + c^2)^2 + (20 + 12 nu) c^2), c = d / D, nu = E / (2 G) - 1;
// m = rho A, rho J and rho I.
inline BeamSection tubular_section(double E, double G, double rho, double D, double t) {
  const double d = D - 2.0 * t;
  const double A = std::numbers::pi * (D * D - d * d) / 4.0;
  const double I = std::numbers::pi * (D * D * D * D - d * d * d * d) / 64.0;
  const double nu = E / (2.0 * G) - 1.0;
  const double c2 = (d / D) * (d / D);
  const double kappa = 6.0 * (1.0 + nu) * (1.0 + c2) * (1.0 + c2) /
                       ((7.0 + 6.0 * nu) * (1.0 + c2) * (1.0 + c2) + (20.0 + 12.0 * nu) * c2);
  BeamSection s;
  s.axial_stiffness = E * A;
  s.shear_stiffness_y = s.shear_stiffness_z = kappa * G * A;
  s.torsional_stiffness = G * 2.0 * I;
  s.bending_stiffness_y = s.bending_stiffness_z = E * I;
  s.mass_per_length = rho * A;
  s.polar_inertia_per_length = rho * 2.0 * I;
  s.inertia_y_per_length = s.inertia_z_per_length = rho * I;
  return s;
}

// Throws std::invalid_argument naming the first property that is not finite and > 0 (every stiffness and
// the mass per length) or >= 0 (the rotary inertias).
inline void check_beam_section(const BeamSection& s, const std::string& where = "beam section") {
  const auto require = [&](double value, bool positive, const char* what) {
    if (!std::isfinite(value) || (positive ? value <= 0.0 : value < 0.0))
      throw std::invalid_argument(where + ": " + what + (positive ? " must be > 0" : " must be >= 0") + " (got " +
                                  std::to_string(value) + ")");
  };
  require(s.axial_stiffness, true, "EA");
  require(s.shear_stiffness_y, true, "GA_y");
  require(s.shear_stiffness_z, true, "GA_z");
  require(s.torsional_stiffness, true, "GJ");
  require(s.bending_stiffness_y, true, "EI_y");
  require(s.bending_stiffness_z, true, "EI_z");
  require(s.mass_per_length, true, "mass per length");
  require(s.polar_inertia_per_length, false, "polar rotary inertia per length");
  require(s.inertia_y_per_length, false, "rotary inertia per length about y");
  require(s.inertia_z_per_length, false, "rotary inertia per length about z");
}

}  // namespace floatdyn
