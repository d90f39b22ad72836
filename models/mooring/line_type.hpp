// Properties of one kind of mooring line (chain, wire, polyester) for the dynamic line model (MODEL §4).
//
// All loads are per unit UNSTRETCHED length: the material, its mass and its displaced volume are
// conserved when the line stretches (strains stay below 1 % for chain and wire).
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace floatdyn {

struct LineType {
  double diameter = 0.0;         // m, volume-equivalent d: displaced volume per length pi d^2 / 4
  double mass_per_length = 0.0;  // kg/m, in air
  double axial_stiffness = 0.0;  // N, EA
  double axial_damping = 0.0;    // N s, BA: damping tension BA de/dt with e the strain (resolved, >= 0;
                                 // axial_damping_for_ratio gives it from a fraction of critical)

  double added_mass_normal = 0.0;      // -, Can: added mass rho Can V on the normal relative acceleration
  double added_mass_tangential = 0.0;  // -, Cat: on the tangential relative acceleration
  double drag_normal = 0.0;            // -, Cdn, on the projected area d L
  double drag_tangential = 0.0;        // -, Cdt, on the surface area pi d L

  double friction_axial = 0.0;       // -, seabed Coulomb coefficient along the line
  double friction_transverse = 0.0;  // -, seabed Coulomb coefficient across the line

  // Beam lines only (beam_line.hpp): a line type with EI > 0 is made of beam elements.
  double bending_stiffness = 0.0;    // N m^2, EI (0: a truss line, no bending)
  double torsional_stiffness = 0.0;  // N m^2, GJ (0 with EI > 0: EI / (1 + nu), nu = 0.3, an isotropic section)

  // Displaced volume per unit length, pi d^2 / 4 (m^2).
  double area() const { return std::numbers::pi * diameter * diameter / 4.0; }
  // Weight per unit length in water, (m - rho pi d^2 / 4) g (N/m); rho in kg/m^3, g in m/s^2.
  double weight_in_water(double rho, double g) const { return (mass_per_length - rho * area()) * g; }
};

// Axial damping as a fraction of critical damping of the element's axial mode (MoorDyn's convention, where an
// input BA < 0 means -zeta; MoorDyn documentation, "Model Stability and Segment Damping",
// https://moordyn.readthedocs.io, troubleshooting page). In the highest axial mode of a lumped-mass chain of
// elements of unstretched length L_e = L / N, adjacent nodes move in opposition and each element's midpoint
// stands still; a node then has mass m = w L_e, stiffness k = 2 EA / (L_e / 2) = 4 EA / L_e and damping
// c = 4 BA / L_e (the damping tension BA de/dt acts like the elastic one with EA -> BA), so
//   omega_n = sqrt(k / m) = (2 / L_e) sqrt(EA / w)                                       rad/s
//   zeta = c / (2 sqrt(k m)) = BA / (L_e sqrt(EA w)),   BA = zeta L_e sqrt(EA w)          N s
// with w the mass per unstretched length (kg/m, in air, as MoorDyn's MassDen). The damping matrix is then
// BA / EA times the axial stiffness matrix (stiffness-proportional), so in a chain with fixed ends the axial
// mode j of N - 1 (lumped mass, omega_j = omega_n sin(j pi / (2 N))) has zeta_j = zeta sin(j pi / (2 N)):
// the highest resolved mode gets nearly zeta, the slow modes of interest little.
inline double axial_damping_for_ratio(double zeta, double element_length, const LineType& t) {
  return zeta * element_length * std::sqrt(t.axial_stiffness * t.mass_per_length);
}
// The inverse: the fraction of critical damping of the element's axial mode for t.axial_damping (-).
inline double axial_damping_ratio(const LineType& t, double element_length) {
  return t.axial_damping / (element_length * std::sqrt(t.axial_stiffness * t.mass_per_length));
}

// Throws std::invalid_argument naming the first property that is not finite or out of range
// (diameter, mass and EA must be > 0, every coefficient >= 0).
inline void check_line_type(const LineType& t, const std::string& where = "line type") {
  const auto require = [&](bool ok, const char* what, double value) {
    if (!ok) throw std::invalid_argument(where + ": " + what + " (got " + std::to_string(value) + ")");
  };
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  require(positive(t.diameter), "diameter must be > 0 m", t.diameter);
  require(positive(t.mass_per_length), "mass per length must be > 0 kg/m", t.mass_per_length);
  require(positive(t.axial_stiffness), "axial stiffness EA must be > 0 N", t.axial_stiffness);
  require(non_negative(t.axial_damping), "axial damping must be >= 0 N s", t.axial_damping);
  require(non_negative(t.added_mass_normal), "normal added-mass coefficient must be >= 0", t.added_mass_normal);
  require(non_negative(t.added_mass_tangential), "tangential added-mass coefficient must be >= 0",
          t.added_mass_tangential);
  require(non_negative(t.drag_normal), "normal drag coefficient must be >= 0", t.drag_normal);
  require(non_negative(t.drag_tangential), "tangential drag coefficient must be >= 0", t.drag_tangential);
  require(non_negative(t.friction_axial), "axial seabed friction coefficient must be >= 0", t.friction_axial);
  require(non_negative(t.friction_transverse), "transverse seabed friction coefficient must be >= 0",
          t.friction_transverse);
  require(non_negative(t.bending_stiffness), "bending stiffness EI must be >= 0 N m^2", t.bending_stiffness);
  require(non_negative(t.torsional_stiffness), "torsional stiffness GJ must be >= 0 N m^2", t.torsional_stiffness);
}

}  // namespace floatdyn
