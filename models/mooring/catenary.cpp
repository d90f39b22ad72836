#include "models/mooring/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include <Eigen/LU>

namespace floatdyn {
namespace {

// Newton stops when both position residuals are below this fraction of the line length.
constexpr double relative_tolerance = 1e-10;
constexpr int max_newton_iterations = 100;
constexpr int max_step_halvings = 40;

// The fairlead position (x, z) relative to the anchor for fairlead tension (H, V), and its Jacobian
// d(x, z)/d(H, V) in m/N.
struct Profile {
  Eigen::Vector2d position;
  Eigen::Matrix2d jacobian;
};

// Stretch of the seabed part added by friction, and its partial derivatives.
struct FrictionStretch {
  double value;  // m
  double d_h;    // m/N, d/dH
  double d_lb;   // -, d/dL_B
};

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

// The parts streamed into one string, numbers with 6 significant digits.
template <class... Parts>
std::string text(const Parts&... parts) {
  std::ostringstream out;
  out.precision(6);
  (out << ... << parts);
  return out.str();
}

// Throws CatenaryError with the message text(parts...) when ok is false (built only then).
template <class... Parts>
void require(bool ok, const Parts&... parts) {
  if (!ok) throw CatenaryError(text(parts...));
}

bool touches_seabed(const CatenaryLine& line, double v) { return v <= line.weight * line.length; }

// H asinh(V/H), N; its limit at H = 0 is 0 (H ln(2V/H) -> 0).
double h_asinh(double h, double v) { return h > 0.0 ? h * std::asinh(v / h) : 0.0; }

// Friction correction of the seabed stretch (MODEL §7), m:
//   dx_f = CB w / (2 EA) [-L_B^2 + (L_B - H/(CB w)) max(L_B - H/(CB w), 0)].
// Split into its two cases so that CB = 0 needs no division by CB:
//   friction takes up part of H (CB w L_B <= H):    dx_f = -CB w L_B^2 / (2 EA);
//   friction takes all of H before the anchor:      dx_f = -H L_B / EA + H^2 / (2 EA CB w).
FrictionStretch friction_stretch(const CatenaryLine& line, double h, double lb) {
  const double cbw = line.seabed_friction * line.weight;
  const double ea = line.axial_stiffness;
  if (cbw * lb > h) return {-h * lb / ea + h * h / (2.0 * ea * cbw), -lb / ea + h / (ea * cbw), -h / ea};
  return {-cbw * lb * lb / (2.0 * ea), 0.0, -cbw * lb / ea};
}

// Touching profile (MODEL §7), valid for H > 0 and 0 < V <= w L, with L_B = L - V/w:
//   x = L_B + H/w asinh(V/H) + H L / EA + dx_f(H, L_B),
//   z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)
// where H [sqrt(1 + (V/H)^2) - 1] = sqrt(H^2 + V^2) - H is evaluated as V^2 / (sqrt(H^2 + V^2) + H).
Profile touching_profile(const CatenaryLine& line, double h, double v) {
  const double w = line.weight, length = line.length, ea = line.axial_stiffness;
  const double tension = std::sqrt(h * h + v * v);
  const double sag = v * v / (tension + h);
  const FrictionStretch friction = friction_stretch(line, h, length - v / w);
  Profile p;
  p.position << length - v / w + h_asinh(h, v) / w + h * length / ea + friction.value,
      sag / w + v * v / (2.0 * ea * w);
  const double dz_dh = -sag / (w * tension);
  p.jacobian << (std::asinh(v / h) - v / tension) / w + length / ea + friction.d_h,
      dz_dh - friction.d_lb / w,
      dz_dh, v / (w * tension) + v / (ea * w);
  return p;
}

// Suspended profile (MODEL §7), valid for H >= 0 and V > w L, with V_a = V - w L:
//   x = H/w [asinh(V/H) - asinh(V_a/H)] + H L / EA,
//   z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + (V_a/H)^2)] + (V L - w L^2 / 2) / EA.
// With T = sqrt(H^2 + V^2), T_a = sqrt(H^2 + V_a^2) the same equations read, finite at H = 0:
//   H [sqrt(1 + (V/H)^2) - sqrt(1 + (V_a/H)^2)] = T - T_a = w L (V + V_a) / (T + T_a),
//   asinh(V/H) - asinh(V_a/H) = ln((V + T) / (V_a + T_a)) = ln(1 + (w L + T - T_a) / (V_a + T_a)),
// the last form through log1p, which keeps its relative accuracy for a taut line (H >> w L).
Profile suspended_profile(const CatenaryLine& line, double h, double v) {
  const double w = line.weight, length = line.length, ea = line.axial_stiffness;
  const double va = v - w * length;
  const double tension = std::sqrt(h * h + v * v);
  const double tension_a = std::sqrt(h * h + va * va);
  const double rise = length * (v + va) / (tension + tension_a);  // (T - T_a) / w, m
  const double log_ratio = std::log1p(w * (length + rise) / (va + tension_a));
  Profile p;
  p.position << h * log_ratio / w + h * length / ea, rise + (v * length - 0.5 * w * length * length) / ea;
  const double dx_dv = (h / tension - h / tension_a) / w;
  p.jacobian << (log_ratio - v / tension + va / tension_a) / w + length / ea, dx_dv,
      dx_dv, (v / tension - va / tension_a) / w + length / ea;
  return p;
}

Profile profile(const CatenaryLine& line, double h, double v) {
  return touches_seabed(line, v) ? touching_profile(line, h, v) : suspended_profile(line, h, v);
}

// Length hanging vertically above the seabed when H = 0 and the fairlead is at height z, m: the
// solution of z = h_s + w h_s^2 / (2 EA) (the hanging part stretched by its own weight),
// h_s = 2 z / (1 + sqrt(1 + 2 w z / EA)).
double hanging_length(const CatenaryLine& line, double height) {
  return 2.0 * height / (1.0 + std::sqrt(1.0 + 2.0 * line.weight * height / line.axial_stiffness));
}

CatenarySolution make_solution(const CatenaryLine& line, double h, double v, int iterations) {
  CatenarySolution s{};
  s.fairlead_h = h;
  s.fairlead_v = v;
  s.iterations = iterations;
  if (touches_seabed(line, v)) {
    s.seabed_length = line.length - v / line.weight;
    s.anchor_h = std::max(h - line.seabed_friction * line.weight * s.seabed_length, 0.0);
    s.anchor_v = 0.0;
  } else {
    s.seabed_length = 0.0;
    s.anchor_h = h;
    s.anchor_v = v - line.weight * line.length;
  }
  return s;
}

// Initial estimate of Peyrot & Goulois (1979), "Analysis of cable structures", Computers & Structures
// 10, as quoted in the MAP++ theory manual (Masciola, NREL):
//   lambda = 1e6 if x = 0;  0.2 if sqrt(x^2 + z^2) >= L;  sqrt(3 ((L^2 - z^2) / x^2 - 1)) otherwise;
//   H = |w x / (2 lambda)|,  V = w/2 [z / tanh(lambda) + L].
// H is floored at 1e-3 w L (N) so that a vertical line does not start Newton at H = 0.
Eigen::Vector2d peyrot_goulois_guess(const CatenaryLine& line, double span, double height) {
  const double length = line.length, w = line.weight;
  double lambda = 0.2;
  if (span == 0.0) {
    lambda = 1e6;
  } else if (std::hypot(span, height) < length) {
    lambda = std::sqrt(3.0 * ((length * length - height * height) / (span * span) - 1.0));
  }
  const double h = std::max(std::abs(w * span / (2.0 * lambda)), 1e-3 * w * length);
  const double v = 0.5 * w * (height / std::tanh(lambda) + length);
  return {h, v};
}

// Near the slack limit (the line hanging over h_s from the fairlead and lying on the seabed beyond),
// to first order in H with z held (V = w h_s + H): x - (L - h_s) = H/w [ln(2V/H) - 1] + H L / EA.
// Solved for H by fixed-point iteration, the log varying slowly.
Eigen::Vector2d slack_guess(const CatenaryLine& line, double span, double hanging) {
  const double w = line.weight;
  const double excess = span - (line.length - hanging);
  const double v = w * hanging;
  double h = w * excess;
  for (int k = 0; k < 4; ++k) {
    h = excess / (std::max(std::log(2.0 * v / h) - 1.0, 1.0) / w + line.length / line.axial_stiffness);
  }
  return {h, v + h};
}

// Near the vertical limit (the line clear of the seabed, small span): V from
// z = L + (V L - w L^2 / 2) / EA, and H from x = H [ln(V / V_a) / w + L / EA] to first order in H.
Eigen::Vector2d vertical_guess(const CatenaryLine& line, double span, double height) {
  const double w = line.weight, length = line.length, ea = line.axial_stiffness;
  const double v = ea * (height - length) / length + 0.5 * w * length;
  const double compliance = std::log(v / (v - w * length)) / w + length / ea;
  return {span / compliance, v};
}

// One of the two limit estimates above when the geometry is within its range (catenary parameter
// H/w below 10 % of the hanging length, or H below 10 % of the anchor's V_a), else nothing. Near
// these limits the touchdown corner at V = w L is sharp and the Peyrot & Goulois start can stall on
// the wrong side of it.
std::optional<Eigen::Vector2d> limit_guess(const CatenaryLine& line, double span, double height, double hanging) {
  if (hanging < line.length) {
    const Eigen::Vector2d g = slack_guess(line, span, hanging);
    if (finite_positive(g[0]) && g[0] < 0.1 * line.weight * hanging) return g;
  } else {
    const Eigen::Vector2d g = vertical_guess(line, span, height);
    if (finite_positive(g[0]) && g[0] < 0.1 * (g[1] - line.weight * line.length)) return g;
  }
  return std::nullopt;
}

struct NewtonResult {
  bool converged;
  double h, v;
  int iterations;
};

// A trial point on the Newton step scaled by alpha, each of H and V kept above 10 % of its current
// value (H > 0 keeps the touching profile's asinh(V/H) finite; V > 0 holds for every fairlead above
// the anchor). Clipping H alone, rather than shortening the whole step, lets V move freely near the
// slack limit, where the linearisation of the log in x(H) overshoots H far below zero.
Eigen::Vector2d projected_trial(double h, double v, const Eigen::Vector2d& step, double alpha) {
  return {std::max(h + alpha * step[0], 0.1 * h), std::max(v + alpha * step[1], 0.1 * v)};
}

// Damped Newton on (x(H, V) - span, z(H, V) - height) = 0: the full step, kept positive, then halved
// until the squared residual decreases (Armijo condition).
NewtonResult newton(const CatenaryLine& line, double span, double height, double h, double v) {
  const Eigen::Vector2d target(span, height);
  const double tolerance = relative_tolerance * line.length;
  Profile p = profile(line, h, v);
  Eigen::Vector2d residual = p.position - target;
  int iteration = 0;
  for (; iteration <= max_newton_iterations; ++iteration) {
    const Eigen::Vector2d step = -p.jacobian.inverse() * residual;
    if (!step.allFinite()) break;
    if (std::abs(residual[0]) < tolerance && std::abs(residual[1]) < tolerance) {
      // One last correction with the Jacobian at hand (no further evaluation): Newton's quadratic
      // convergence makes the result accurate to about the square of the tolerance, so that finite
      // differences of the solution are smooth.
      if (h + step[0] > 0.0 && v + step[1] > 0.0) return {true, h + step[0], v + step[1], iteration};
      return {true, h, v, iteration};
    }
    const double merit = residual.squaredNorm();
    bool accepted = false;
    double alpha = 1.0;
    for (int halving = 0; halving < max_step_halvings && !accepted; ++halving, alpha *= 0.5) {
      const Eigen::Vector2d hv = projected_trial(h, v, step, alpha);
      Profile trial = profile(line, hv[0], hv[1]);
      const Eigen::Vector2d r_trial = trial.position - target;
      if (r_trial.allFinite() && r_trial.squaredNorm() <= (1.0 - 1e-4 * alpha) * merit) {
        h = hv[0];
        v = hv[1];
        p = trial;
        residual = r_trial;
        accepted = true;
      }
    }
    if (!accepted) break;
  }
  return {false, h, v, iteration};
}

void check_geometry(const CatenaryLine& line, double span, double height) {
  require(std::isfinite(span) && span >= 0.0, "catenary span must be finite and >= 0 (got ", span, " m)");
  require(finite_positive(height), "catenary fairlead height above the anchor must be > 0 (got ", height,
          " m): the fairlead is at or below the seabed");
  const double distance = std::hypot(span, height);
  require(distance <= (1.0 + catenary_max_strain) * line.length, "line of length ", line.length,
          " m cannot reach a fairlead ", distance, " m away (span ", span, " m, height ", height,
          " m) without exceeding 10% strain");
}

void check_strain(const CatenaryLine& line, const CatenarySolution& s, double span, double height) {
  const double strain = std::hypot(s.fairlead_h, s.fairlead_v) / line.axial_stiffness;
  require(strain <= catenary_max_strain, "line of length ", line.length, " m cannot reach a fairlead ",
          std::hypot(span, height), " m away (span ", span, " m, height ", height,
          " m) without exceeding 10% strain (fairlead strain ", strain, ")");
}

bool usable_guess(const CatenarySolution* guess) {
  return guess != nullptr && finite_positive(guess->fairlead_h) && finite_positive(guess->fairlead_v);
}

}  // namespace

void check_catenary_line(const CatenaryLine& line) {
  require(finite_positive(line.length), "catenary line length must be > 0 (got ", line.length, " m)");
  require(finite_positive(line.axial_stiffness), "catenary line axial stiffness EA must be > 0 (got ",
          line.axial_stiffness, " N)");
  require(finite_positive(line.weight), "catenary line weight in water per unit length must be > 0 (got ",
          line.weight, " N/m)");
  require(std::isfinite(line.seabed_friction) && line.seabed_friction >= 0.0,
          "catenary seabed friction coefficient must be >= 0 (got ", line.seabed_friction, ")");
}

CatenarySolution solve_catenary(const CatenaryLine& line, double span, double height,
                                const CatenarySolution* guess, SlackLine slack) {
  check_catenary_line(line);
  check_geometry(line, span, height);
  const double tolerance = relative_tolerance * line.length;
  const double w = line.weight, length = line.length, ea = line.axial_stiffness;

  // H = 0 bounds the solutions: a line longer than its hanging length lies on the seabed from the
  // anchor over L - h_s, so no span below that exists with H >= 0; a shorter one hangs clear of
  // the seabed, vertically above the anchor, with z = L + (V L - w L^2/2) / EA.
  const double hanging = hanging_length(line, height);
  if (hanging < length) {
    const double slack_span = length - hanging;
    require(span >= slack_span - tolerance || slack == SlackLine::piles, "line of length ", length,
            " m is longer than span + height allows (span ", span, " m, height ", height,
            " m, hanging length ", hanging, " m): it would lie on the seabed beyond the anchor");
    if (span <= slack_span + tolerance) {
      const CatenarySolution s = make_solution(line, 0.0, w * hanging, 0);
      check_strain(line, s, span, height);
      return s;
    }
  } else if (span <= tolerance) {
    const double v_vertical = ea * (height - length) / length + 0.5 * w * length;
    const CatenarySolution s = make_solution(line, 0.0, v_vertical, 0);
    check_strain(line, s, span, height);
    return s;
  }

  // Starts, in order: the warm guess, a limit estimate near H = 0, the Peyrot & Goulois estimate.
  NewtonResult result{false, 0.0, 0.0, 0};
  int iterations = 0;
  const auto attempt = [&](const Eigen::Vector2d& start) {
    result = newton(line, span, height, start[0], start[1]);
    iterations += result.iterations;
  };
  if (usable_guess(guess)) attempt(Eigen::Vector2d(guess->fairlead_h, guess->fairlead_v));
  if (!result.converged) {
    if (const auto start = limit_guess(line, span, height, hanging)) attempt(*start);
  }
  if (!result.converged) attempt(peyrot_goulois_guess(line, span, height));
  require(result.converged, "catenary Newton iteration did not converge for line of length ", length,
          " m, span ", span, " m, height ", height, " m");
  const CatenarySolution s = make_solution(line, result.h, result.v, iterations);
  check_strain(line, s, span, height);
  return s;
}

Eigen::Matrix2d catenary_sensitivity(const CatenaryLine& line, const CatenarySolution& solution) {
  check_catenary_line(line);
  const double h = solution.fairlead_h, v = solution.fairlead_v;
  require(std::isfinite(h) && h >= 0.0 && finite_positive(v),
          "catenary sensitivity needs a solution with H >= 0 and V > 0 (got H ", h, " N, V ", v, " N)");
  if (h == 0.0 && touches_seabed(line, v)) {
    // dx/dH -> infinity (x - x_slack ~ H ln(2V/H) / w): dH/dx, dH/dz, dV/dx -> 0 and dV/dz -> 1/(dz/dV),
    // dz/dV = 1/w + V/(EA w).
    Eigen::Matrix2d limit = Eigen::Matrix2d::Zero();
    limit(1, 1) = 1.0 / (1.0 / line.weight + v / (line.axial_stiffness * line.weight));
    return limit;
  }
  return profile(line, h, v).jacobian.inverse();
}

}  // namespace floatdyn
