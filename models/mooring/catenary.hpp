// Elastic catenary with seabed contact and seabed friction (MODEL §4 and §7): the quasi-static shape
// of a mooring line between an anchor on a flat, horizontal seabed and a fairlead above it.
//
// The line is described by its fairlead tension components (H, V); the profile equations of MODEL §7
// give the fairlead position (x, z) relative to the anchor from (H, V), and solve_catenary inverts them
// by Newton's method. Regimes:
//   touching   V <= w L: L_B = L - V/w rests on the seabed, the anchor carries no vertical load;
//   suspended  V >  w L: the anchor is lifted (the line leaves the anchor upwards);
//   slack      H = 0:    the line hangs vertically from the fairlead down to the seabed.
#pragma once

#include <stdexcept>

#include <Eigen/Core>

namespace floatdyn {

struct CatenaryLine {
  double length;                 // m, unstretched length L (> 0)
  double axial_stiffness;        // N, EA (> 0)
  double weight;                 // N/m, weight per unit length in water w (> 0)
  double seabed_friction = 0.0;  // -, CB (>= 0)
};

struct CatenarySolution {
  double fairlead_h, fairlead_v;  // N: H >= 0 horizontal and V vertical tension component at the
                                  // fairlead (V > 0 when the line pulls the fairlead down)
  double anchor_h, anchor_v;      // N, tension components at the anchor (anchor_v = 0 while touching)
  double seabed_length;           // m, length resting on the seabed (0 when the anchor is lifted)
  int iterations;                 // Newton iterations used
};

class CatenaryError : public std::runtime_error {
  using runtime_error::runtime_error;
};

// Largest strain accepted in a solution. Chain, wire and polyester fail or leave their linear range
// well below 10 %: a solution beyond it means the line cannot reach the fairlead.
inline constexpr double catenary_max_strain = 0.1;

// Throws CatenaryError naming the first property that is not finite or out of range.
void check_catenary_line(const CatenaryLine& line);

// Solve for the fairlead (H, V) given span x >= 0 (horizontal anchor-to-fairlead distance, m) and
// height z > 0 (fairlead above anchor, m). Newton on the two MODEL §7 equations with the analytic 2x2
// Jacobian, a damped step and, for a cold start, the Peyrot & Goulois initial estimate (an asymptotic
// one close to the slack or vertical limits); converges to |dx|, |dz| below 1e-10 L. `guess`
// (optional) is a previous solution to warm-start from (cold restart if that fails).
// Throws CatenaryError when the inputs are invalid, when the line cannot reach the fairlead within
// catenary_max_strain, or when it is longer than the span plus the hanging length (slack beyond the
// anchor) -- unless `piled` is SlackLine::piles: then the excess lies piled on the seabed, which is what a
// chain does when a platform moves towards its anchor: H = 0, V = w h_s, the H = 0 solution continued.
enum class SlackLine { error, piles };
CatenarySolution solve_catenary(const CatenaryLine& line, double span, double height,
                                const CatenarySolution* guess = nullptr, SlackLine slack = SlackLine::error);

// d(H, V)/d(span, height) at a solution, by the implicit function theorem (inverse of the analytic
// Jacobian of (x, z) with respect to (H, V)): [[dH/dx, dH/dz], [dV/dx, dV/dz]], in N/m.
// At a slack solution (H = 0 on the seabed) dx/dH is infinite and the limit [[0, 0], [0, dV/dz]] is
// returned.
Eigen::Matrix2d catenary_sensitivity(const CatenaryLine& line, const CatenarySolution& solution);

}  // namespace floatdyn
