#include "models/mooring/dynamic_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/mooring/catenary.hpp"
#include "models/mooring/line_hydrodynamics.hpp"

namespace floatdyn {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("dynamic line: " + what);
}

// No-compression smoothing of the elastic tension, T = EA f(e) (see the header).
struct Slack {
  double f, df;   // f(e), f'(e)
  double g, dg;   // damping gate g(e), g'(e)
  double energy;  // phi(e) = integral of f
};

inline Slack slack(double e, double e0) {
  Slack s{};
  if (e >= e0) {
    s.f = e;
    s.df = 1.0;
    s.energy = 0.5 * e * e + e0 * e0 / 6.0;
  } else if (e > -e0) {
    const double p = e + e0;
    s.f = p * p / (4.0 * e0);
    s.df = p / (2.0 * e0);
    s.energy = p * p * p / (12.0 * e0);
  }
  const double u = std::clamp((e + e0) / (2.0 * e0), 0.0, 1.0);
  s.g = u * u * (3.0 - 2.0 * u);
  s.dg = 6.0 * u * (1.0 - u) / (2.0 * e0);
  return s;
}

// Catenary profile (x along the span, z up, m) at unstretched arclength s from the anchor, for fairlead
// tension (H, V), weight w, length L and stiffness EA, without seabed friction (MODEL §7):
//   on the seabed (s <= L_B = L - V/w):  x = s (1 + H/EA), z = 0;
//   suspended from the touchdown point, V_s = w (s - L_B):
//     x = L_B (1 + H/EA) + H/w asinh(V_s/H) + H (s - L_B)/EA,
//     z = (sqrt(H^2 + V_s^2) - H)/w + w (s - L_B)^2 / (2 EA);
//   anchor lifted, V_a = V - w L, V_s = V_a + w s:
//     x = H/w [asinh(V_s/H) - asinh(V_a/H)] + H s/EA,
//     z = (sqrt(H^2 + V_s^2) - sqrt(H^2 + V_a^2))/w + (V_a s + w s^2/2)/EA.
Eigen::Vector2d catenary_point(double s, double h, double v, double w, double length, double ea) {
  const auto h_asinh = [h](double y) { return h > 0.0 ? h * std::asinh(y / h) : 0.0; };
  if (v <= w * length) {
    const double lb = length - v / w;
    if (s <= lb) return {s * (1.0 + h / ea), 0.0};
    const double sp = s - lb;
    const double vs = w * sp;
    return {lb * (1.0 + h / ea) + h_asinh(vs) / w + h * sp / ea,
            (std::hypot(h, vs) - h) / w + w * sp * sp / (2.0 * ea)};
  }
  const double va = v - w * length;
  const double vs = va + w * s;
  return {(h_asinh(vs) - h_asinh(va)) / w + h * s / ea,
          (std::hypot(h, vs) - std::hypot(h, va)) / w + (va * s + 0.5 * w * s * s) / ea};
}

// A line of length L hanging freely between two points, the second at span X > 0 and height Z from
// the first (inextensible catenary, weight only): z(x) = a [cosh((x - x0)/a) - cosh(x0/a)] with
//   sqrt(L^2 - Z^2) = 2 a sinh(X / (2a)),   x0 = X/2 - a atanh(Z/L),
// and the point at arclength s from the first end at x = x0 + a asinh(s/a - sinh(x0/a)).
// Needs L > sqrt(X^2 + Z^2).
struct HangingCatenary {
  double a, x0;  // m

  HangingCatenary(double span, double height, double length) {
    // beta = X / (2a) solves sinh(beta) / beta = r = sqrt(L^2 - Z^2) / X > 1: bracket, then bisect.
    const double r = std::sqrt(length * length - height * height) / span;
    double lo = 0.0, hi = 1.0;
    while (std::sinh(hi) < r * hi) hi *= 2.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (std::sinh(mid) < r * mid ? lo : hi) = mid;
    }
    a = span / (lo + hi);
    x0 = 0.5 * span - a * std::atanh(height / length);
  }
  Eigen::Vector2d point(double s) const {
    const double x = x0 + a * std::asinh(s / a - std::sinh(x0 / a));
    return {x, a * (std::cosh((x - x0) / a) - std::cosh(x0 / a))};
  }
};

}  // namespace

DynamicLine::DynamicLine(std::vector<LineSection> sections, const Vector3& anchor, Seabed seabed,
                         DynamicLineSettings settings, std::vector<LineJoint> joints)
    : sections_(std::move(sections)), anchor_(anchor), seabed_(std::move(seabed)), settings_(settings) {
  require(!sections_.empty(), "a line needs at least one section");
  require(anchor_.allFinite(), "the anchor position is not finite");
  require(std::isfinite(settings_.slack_strain) && settings_.slack_strain > 0.0, "slack_strain must be > 0");
  require(joints.size() < sections_.size(), "more joints than section boundaries");
  arclength_.push_back(0.0);
  point_mass_.push_back(0.0);
  point_volume_.push_back(0.0);
  for (size_t k = 0; k < sections_.size(); ++k) {
    const LineSection& s = sections_[k];
    check_line_type(s.type, "dynamic line section " + std::to_string(k + 1));
    require(std::isfinite(s.length) && s.length > 0.0, "section length must be > 0 m");
    require(s.elements >= 1, "a section needs at least one element");
    for (int e = 0; e < s.elements; ++e) {
      element_section_.push_back(static_cast<int>(k));
      element_length_.push_back(s.length / s.elements);
      inverse_element_length_.push_back(s.elements / s.length);
      arclength_.push_back(arclength_.back() + s.length / s.elements);
      point_mass_.push_back(0.0);
      point_volume_.push_back(0.0);
    }
    if (k < joints.size()) {
      require(joints[k].mass >= 0.0 && joints[k].volume >= 0.0, "joint mass and volume must be >= 0");
      point_mass_.back() = joints[k].mass;
      point_volume_.back() = joints[k].volume;
    }
  }
  const int n = elements();
  require(n >= 2, "a line needs at least two elements (one free node)");
  tributary_.assign(static_cast<size_t>(n + 1), 0.0);
  friction_axial_.assign(static_cast<size_t>(n + 1), 0.0);
  friction_transverse_.assign(static_cast<size_t>(n + 1), 0.0);
  for (int e = 0; e < n; ++e) {
    const double half = 0.5 * element_length_[static_cast<size_t>(e)];
    const LineType& t = element_type(e);
    for (int node : {e, e + 1}) {
      tributary_[static_cast<size_t>(node)] += half;
      friction_axial_[static_cast<size_t>(node)] += half * t.friction_axial;
      friction_transverse_[static_cast<size_t>(node)] += half * t.friction_transverse;
    }
  }
  for (int i = 0; i <= n; ++i) {
    friction_axial_[static_cast<size_t>(i)] /= tributary_[static_cast<size_t>(i)];
    friction_transverse_[static_cast<size_t>(i)] /= tributary_[static_cast<size_t>(i)];
  }
  const int first = first_free_node();
  for (int i = first; i < n; ++i)
    for (int j = std::max(first, i - 1); j <= std::min(n - 1, i + 1); ++j)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) entries_.emplace_back(node_coordinate(i) + a, node_coordinate(j) + b);
  // Stick-slip, per node: node rows x bristle columns, bristle rows x node columns, bristle rows x bristle columns.
  for (int i = first; i < n && has_bristles(); ++i) {
    const int node = node_coordinate(i), bristle = bristle_coordinate(i);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 2; ++b) entries_.emplace_back(node + a, bristle + b);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b) entries_.emplace_back(bristle + a, node + b);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) entries_.emplace_back(bristle + a, bristle + b);
  }
  contacts_ = ContactSet(n + 1);
}

const LineType& DynamicLine::element_type(int e) const {
  return sections_[static_cast<size_t>(element_section_[static_cast<size_t>(e)])].type;
}

double DynamicLine::mass_own() const { return settings_.mass == MassModel::lumped ? 0.5 : 1.0 / 3.0; }
double DynamicLine::mass_other() const { return settings_.mass == MassModel::lumped ? 0.0 : 1.0 / 6.0; }

Vector3 DynamicLine::node_position(int i, const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const {
  if (i == 0 && !free_end()) return anchor_;
  if (i == elements()) return fairlead;
  return x.segment<3>(node_coordinate(i));
}

Eigen::VectorXd DynamicLine::initial_positions(const Vector3& fairlead, double rho, double g) const {
  if (free_end()) return hanging_free_end(fairlead);
  const int n = elements();
  const double length = unstretched_length();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(coordinates());  // bristles (stick-slip) unloaded
  const Vector3 d = fairlead - anchor_;
  const double span = std::hypot(d.x(), d.y());
  const Vector3 along = span > 1e-9 * length ? Vector3(d.x() / span, d.y() / span, 0.0) : Vector3::UnitX();
  const auto place = [&](const std::vector<Eigen::Vector2d>& points) {
    for (int i = 1; i < n; ++i) {
      const Eigen::Vector2d& p = points[static_cast<size_t>(i)];
      x.segment<3>(3 * (i - 1)) = anchor_ + p[0] * along + p[1] * Vector3::UnitZ();
    }
    return x;
  };
  double weight = 0.0, compliance = 0.0;  // N, m/N
  for (const LineSection& s : sections_) {
    weight += s.type.weight_in_water(rho, g) * s.length;
    compliance += s.length / s.type.axial_stiffness;
  }
  // On the seabed catenary when there is a seabed and a solution.
  if (seabed_.contact() != SeabedContact::none && weight > 0.0 && d.z() > 0.0) {
    CatenaryLine equivalent{length, length / compliance, weight / length, 0.0};
    try {
      CatenarySolution c = solve_catenary(equivalent, span, d.z());
      // Every element must start taut: a chord of length l on a curve of radius R is shorter than its arc by
      // (l/R)^2 / 24, and the catenary's smallest radius is H / w at the touchdown point, so a stiff line
      // (stretch H / EA below that) would start with slack, zero-stiffness elements there and a singular
      // first Jacobian. Such a line starts on the catenary of EA_0 = 12 H^3 / (l^2 w^2) (twice the
      // curvature's shortening in stretch); Newton then tightens it to its own EA.
      const double longest = *std::max_element(element_length_.begin(), element_length_.end());
      const double taut_limit = 12.0 * std::pow(c.fairlead_h, 3) / std::pow(longest * equivalent.weight, 2);
      if (c.fairlead_h > 0.0 && equivalent.axial_stiffness > taut_limit) {
        equivalent.axial_stiffness = taut_limit;
        c = solve_catenary(equivalent, span, d.z());
      }
      std::vector<Eigen::Vector2d> points;
      for (double s : arclength_)
        points.push_back(
            catenary_point(s, c.fairlead_h, c.fairlead_v, equivalent.weight, length, equivalent.axial_stiffness));
      return place(points);
    } catch (const CatenaryError&) {
      // no seabed catenary reaches the fairlead: hang freely or straight
    }
  }
  // Hanging freely (sagging down) when slack and not vertical, else on the straight chord. The nodes go
  // on the catenary of a length stretched by (1 + delta) so that every element is taut: delta = w a / EA
  // (the tension at the lowest point) plus (L_e / a)^2 / 12, twice the shortening of a chord of
  // curvature 1/a against its arc.
  if (weight > 0.0 && span > 1e-6 * length && d.norm() < (1.0 - 1e-6) * length) {
    const HangingCatenary free(span, d.z(), length);
    const double longest = *std::max_element(element_length_.begin(), element_length_.end());
    const double delta = weight / length * free.a * compliance / length + std::pow(longest / free.a, 2) / 12.0;
    const HangingCatenary stretched(span, d.z(), (1.0 + delta) * length);
    std::vector<Eigen::Vector2d> points;
    for (double s : arclength_) points.push_back(stretched.point((1.0 + delta) * s));
    return place(points);
  }
  for (int i = 1; i < n; ++i) x.segment<3>(3 * (i - 1)) = anchor_ + (arclength(i) / length) * d;
  return x;
}

// A free end's layout: straight down from the fairlead (the hanging line's equilibrium in still water) and, from
// where it reaches the seabed (along -z), on the seabed towards the anchor point; every node at its unstretched
// arclength from the fairlead, so that the elements start unstrained but the one round the touchdown corner.
Eigen::VectorXd DynamicLine::hanging_free_end(const Vector3& fairlead) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(coordinates());
  const double length = unstretched_length();
  double drop = length;  // m, the vertical part
  Vector3 along = -Vector3::UnitZ();
  if (seabed_.contact() != SeabedContact::none) {
    const SeabedPlane& plane = seabed_.plane();
    const double height = plane.distance(fairlead) / plane.normal.z();  // m down to the plane along -z
    if (height < length) {
      drop = std::max(height, 0.0);
      const Vector3 touchdown = fairlead - drop * Vector3::UnitZ();
      const Vector3 towards = anchor_ - touchdown;
      along = towards - plane.normal.dot(towards) * plane.normal;
      along = along.norm() > 1e-9 * length ? Vector3(along.normalized()) : plane.tangent1();
    }
  }
  const Vector3 touchdown = fairlead - drop * Vector3::UnitZ();
  for (int i = 0; i < elements(); ++i) {
    const double from_fairlead = length - arclength(i);
    x.segment<3>(node_coordinate(i)) = from_fairlead <= drop ? Vector3(fairlead - from_fairlead * Vector3::UnitZ())
                                                            : Vector3(touchdown + (from_fairlead - drop) * along);
  }
  return x;
}

void DynamicLine::evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                           const PointMotion<double>& fairlead, LineEvaluation& out) const {
  evaluate_impl(t, sea, x, xd, xdd, fairlead, Fill::residual, 0.0, 0.0, 0.0, out);
}

void DynamicLine::evaluate(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& xd, const Eigen::Ref<const Eigen::VectorXd>& xdd,
                           const PointMotion<double>& fairlead, double c_q, double c_v, double c_a,
                           LineEvaluation& out) const {
  evaluate_impl(t, sea, x, xd, xdd, fairlead, Fill::jacobian, c_q, c_v, c_a, out);
}

void DynamicLine::evaluate_end_forces(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                                      const Eigen::Ref<const Eigen::VectorXd>& xd,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdd, const PointMotion<double>& fairlead,
                                      LineEvaluation& out) const {
  evaluate_impl(t, sea, x, xd, xdd, fairlead, Fill::end_forces, 0.0, 0.0, 0.0, out);
}

void DynamicLine::evaluate_impl(double t, const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& xd,
                                const Eigen::Ref<const Eigen::VectorXd>& xdd, const PointMotion<double>& fairlead,
                                Fill fill, double c_q, double c_v, double c_a, LineEvaluation& out) const {
  const bool jacobian = fill == Fill::jacobian;
  // End forces only: nodes 0 and N take loads from their one element each (and none from the seabed), so
  // their sums, done in the same order, are those of a full evaluation; the interior's are skipped.
  const bool ends_only = fill == Fill::end_forces;
  const int n = elements();
  const auto nodes_count = static_cast<size_t>(n + 1);
  if (out.x_.size() != nodes_count) {
    out.x_.resize(nodes_count);
    out.v_.resize(nodes_count);
    out.a_.resize(nodes_count);
    out.r_.resize(nodes_count);
    out.k_.resize(3 * nodes_count);
    out.c_.resize(3 * nodes_count);
    out.m_.resize(3 * nodes_count);
    out.tension.resize(static_cast<size_t>(n));
    out.damping_tension.resize(static_cast<size_t>(n));
    out.hydrodynamic_force.resize(nodes_count);
    out.seabed_force.resize(nodes_count);
    out.normal_force.resize(nodes_count);
    out.node_d_bristle_.resize(nodes_count);
    out.bristle_d_position_.resize(nodes_count);
    out.bristle_d_velocity_.resize(nodes_count);
    out.bristle_d_bristle_.resize(nodes_count);
  }
  out.residual.resize(coordinates());
  auto& X = out.x_;
  auto& V = out.v_;
  auto& A = out.a_;
  X[0] = anchor_;
  V[0].setZero();
  A[0].setZero();
  const int first = first_free_node();
  for (int i = first; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    X[k] = x.segment<3>(node_coordinate(i));
    V[k] = xd.segment<3>(node_coordinate(i));
    A[k] = xdd.segment<3>(node_coordinate(i));
  }
  X[nodes_count - 1] = fairlead.position;
  V[nodes_count - 1] = fairlead.velocity;
  A[nodes_count - 1] = fairlead.acceleration;
  for (size_t i = 0; i < nodes_count; ++i) {
    out.r_[i].setZero();
    out.hydrodynamic_force[i].setZero();
    out.seabed_force[i].setZero();
    out.normal_force[i] = 0.0;
  }
  if (jacobian)
    for (size_t b = 0; b < 3 * nodes_count; ++b) {
      out.k_[b].setZero();
      out.c_[b].setZero();
      out.m_[b].setZero();
    }
  // Block of dR_i/d(.)_j, |i - j| <= 1.
  const auto block = [](std::vector<Matrix3>& blocks, int i, int j) -> Matrix3& {
    return blocks[static_cast<size_t>(3 * i + (j - i + 1))];
  };

  const double rho = sea.rho(), g = sea.g();
  const double own = mass_own(), other = mass_other();
  const bool moving_water = !(sea.waves.still() && sea.current.none());
  const Matrix3 I = Matrix3::Identity();
  ElementLoad hydro;
  const ElementFlow still_water{};  // zero flow and gradients, built once
  ElementFlow sampled;

  for (int e = 0; e < n; ++e) {
    const int a = e, b = e + 1;
    const auto ua = static_cast<size_t>(a), ub = static_cast<size_t>(b);
    const LineType& type = element_type(e);
    const double L = element_length_[static_cast<size_t>(e)];

    // Truss: T = EA f(e) + BA e' g(e), force T u on A and -T u on B, u = (x_B - x_A) / l.
    const double inverse_L = inverse_element_length_[static_cast<size_t>(e)];
    const Vector3 d = X[ub] - X[ua];
    const double l = d.norm();
    const Vector3 u = d * (1.0 / l);
    const Vector3 dv = V[ub] - V[ua];
    const double strain = (l - L) * inverse_L;
    const double strain_rate = u.dot(dv) * inverse_L;
    const Slack s = slack(strain, settings_.slack_strain);
    const double damping = type.axial_damping * strain_rate * s.g;
    const double tension = type.axial_stiffness * s.f + damping;
    out.tension[static_cast<size_t>(e)] = tension;
    out.damping_tension[static_cast<size_t>(e)] = damping;
    if (ends_only && e != 0 && e != n - 1) continue;
    out.r_[ua] -= tension * u;
    out.r_[ub] += tension * u;

    // Mass m L, distributed (own, other); weight in water (m - rho A) g L, half per node.
    const double mass = type.mass_per_length * L;
    out.r_[ua] += mass * (own * A[ua] + other * A[ub]);
    out.r_[ub] += mass * (other * A[ua] + own * A[ub]);
    const double half_weight = 0.5 * type.weight_in_water(rho, g) * L;
    out.r_[ua].z() += half_weight;
    out.r_[ub].z() += half_weight;

    // Morison.
    const ElementFlow& flow =
        moving_water ? (sampled = sample_element_flow(sea, 0.5 * (X[ua] + X[ub]), t, jacobian)) : still_water;
    morison_element_load_on_axis(type, L, rho, flow, u, l, V[ua], V[ub], A[ua], A[ub], own, other, jacobian, hydro);
    out.r_[ua] -= hydro.force[0];
    out.r_[ub] -= hydro.force[1];
    out.hydrodynamic_force[ua] += hydro.force[0];
    out.hydrodynamic_force[ub] += hydro.force[1];

    if (!jacobian) continue;
    // dR_B/dx_B = u dT/dx_B + (T / l) P with dT/dx_B = [(EA f' + BA e' g') / L] u^T + BA g (P dv)^T / (l L);
    // dR_B/dx'_B = (BA g / L) u u^T; the other three blocks by symmetry of the pair.
    const Matrix3 P = I - u * u.transpose();
    const double dt_dl = (type.axial_stiffness * s.df + type.axial_damping * strain_rate * s.dg) / L;
    const Vector3 dt_dx_axis = (type.axial_damping * s.g / (l * L)) * (P * dv);
    const Matrix3 ke = u * (dt_dl * u + dt_dx_axis).transpose() + (tension / l) * P;
    const Matrix3 ce = (type.axial_damping * s.g / L) * u * u.transpose();
    block(out.k_, b, b) += ke;
    block(out.k_, b, a) -= ke;
    block(out.k_, a, a) += ke;
    block(out.k_, a, b) -= ke;
    block(out.c_, b, b) += ce;
    block(out.c_, b, a) -= ce;
    block(out.c_, a, a) += ce;
    block(out.c_, a, b) -= ce;
    block(out.m_, a, a).diagonal().array() += mass * own;
    block(out.m_, a, b).diagonal().array() += mass * other;
    block(out.m_, b, a).diagonal().array() += mass * other;
    block(out.m_, b, b).diagonal().array() += mass * own;
    const int ends[2] = {a, b};
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) {
        block(out.k_, ends[p], ends[q]) -= hydro.d_position[static_cast<size_t>(p)][static_cast<size_t>(q)];
        block(out.c_, ends[p], ends[q]) -= hydro.d_velocity[static_cast<size_t>(p)][static_cast<size_t>(q)];
        block(out.m_, ends[p], ends[q]) -= hydro.d_acceleration[static_cast<size_t>(p)][static_cast<size_t>(q)];
      }
  }

  if (ends_only) {
    out.fairlead_force = -out.r_[nodes_count - 1];
    out.anchor_force = free_end() ? Vector3::Zero() : Vector3(-out.r_[0]);
    return;
  }

  // Point masses and volumes at the joints: m_p a + (m_p - rho V_p) g e_z.
  for (int i = 1; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    if (point_mass_[k] == 0.0 && point_volume_[k] == 0.0) continue;
    out.r_[k] += point_mass_[k] * A[k];
    out.r_[k].z() += (point_mass_[k] - rho * point_volume_[k]) * g;
    if (jacobian) block(out.m_, i, i) += point_mass_[k] * I;
  }

  // Seabed, free nodes only.
  const SeabedPlane& plane = seabed_.plane();
  const Vector3& nrm = plane.normal;
  const double v_c = seabed_.friction_velocity();
  const StickSlipFriction* stick_slip = seabed_.stick_slip();
  Eigen::Matrix<double, 3, 2> plane_basis;
  plane_basis << plane.tangent1(), plane.tangent2();
  for (int i = first; i < n && seabed_.contact() != SeabedContact::none; ++i) {
    const auto k = static_cast<size_t>(i);
    const double mu_a = friction_axial_[k], mu_t = friction_transverse_[k];
    const bool friction = mu_a > 0.0 || mu_t > 0.0;
    const int behind = behind_node(i);
    const Vector3 chord = X[k + 1] - X[static_cast<size_t>(behind)];
    if (stick_slip) {
      add_stick_slip_node(*stick_slip, plane_basis, i, chord, xd, xdd, jacobian, out);
      continue;
    }
    if (seabed_.contact() == SeabedContact::penalty) {
      if (beyond_penalty_reach(plane, seabed_.penalty_settings(), X[k])) continue;  // no load (seabed_force is 0)
      const PenaltyNodeLoad load = seabed_penalty_node_load(plane, seabed_.penalty_settings(), v_c, tributary_[k], mu_a,
                                                            mu_t, X[k], V[k], chord, jacobian);
      out.r_[k] -= load.force;
      out.seabed_force[k] = load.force;
      out.normal_force[k] = load.normal;
      if (!jacobian) continue;
      block(out.k_, i, i) -= load.d_position;
      block(out.c_, i, i) -= load.d_velocity;
      block(out.k_, i, i + 1) -= load.d_chord;
      block(out.k_, i, behind) += load.d_chord;
      continue;
    }
    if (!contacts_.held(i)) continue;
    // Held node: lambda = n . R_i, friction F_f(lambda, x'_i, chord); rows t1, t2 of R_i - F_f and n . (x - p).
    const double lambda = nrm.dot(out.r_[k]);
    FrictionForce ff{};
    ff.force.setZero();
    if (friction) ff = seabed_friction(plane, mu_a, mu_t, v_c, lambda, V[k], chord);
    const Vector3 reduced = out.r_[k] - ff.force;
    const Vector3 t1 = plane.tangent1(), t2 = plane.tangent2();
    out.seabed_force[k] = lambda * nrm + ff.force;
    out.normal_force[k] = lambda;
    out.r_[k] = Vector3(t1.dot(reduced), t2.dot(reduced), plane.distance(X[k]));
    if (!jacobian) continue;
    for (int j = std::max(first, i - 1); j <= i + 1; ++j) {
      Matrix3* blocks[3] = {&block(out.k_, i, j), &block(out.c_, i, j), &block(out.m_, i, j)};
      for (int kind = 0; kind < 3; ++kind) {
        Matrix3& B = *blocks[kind];
        Matrix3 reduced_b = B;
        if (friction) {
          reduced_b -= ff.d_normal_force * (nrm.transpose() * B);
          if (kind == 1 && j == i) reduced_b -= ff.d_velocity;
          if (kind == 0 && j == i + 1) reduced_b -= ff.d_chord;
          if (kind == 0 && j == behind) reduced_b += ff.d_chord;
        }
        B.row(0) = t1.transpose() * reduced_b;
        B.row(1) = t2.transpose() * reduced_b;
        B.row(2) = (kind == 0 && j == i) ? Eigen::RowVector3d(nrm.transpose()) : Eigen::RowVector3d::Zero();
      }
    }
  }

  for (int i = first; i < n; ++i) out.residual.segment<3>(node_coordinate(i)) = out.r_[static_cast<size_t>(i)];
  out.fairlead_force = -out.r_[nodes_count - 1];
  out.anchor_force = free_end() ? Vector3::Zero() : Vector3(-out.r_[0]);
  if (!jacobian) return;
  out.jacobian.resize(entries_.size());
  size_t entry = 0;
  for (int i = first; i < n; ++i)
    for (int j = std::max(first, i - 1); j <= std::min(n - 1, i + 1); ++j) {
      const Matrix3 combined = c_q * block(out.k_, i, j) + c_v * block(out.c_, i, j) + c_a * block(out.m_, i, j);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.jacobian[entry++] = combined(r, c);
    }
  for (int i = first; i < n && has_bristles(); ++i) {  // in the order of the constructor's entries
    const auto k = static_cast<size_t>(i);
    const Eigen::Matrix<double, 3, 2> node_rows = c_v * out.node_d_bristle_[k];
    const Eigen::Matrix<double, 2, 3> bristle_rows = c_q * out.bristle_d_position_[k] + c_v * out.bristle_d_velocity_[k];
    const Eigen::Matrix2d own = c_a * Eigen::Matrix2d::Identity() + c_v * out.bristle_d_bristle_[k];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 2; ++c) out.jacobian[entry++] = node_rows(r, c);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c) out.jacobian[entry++] = bristle_rows(r, c);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) out.jacobian[entry++] = own(r, c);
  }
  out.force_d_fairlead_position = -block(out.k_, n, n);
  out.force_d_fairlead_velocity = -block(out.c_, n, n);
  out.force_d_fairlead_acceleration = -block(out.m_, n, n);
  out.force_d_node_position = -block(out.k_, n, n - 1);
  out.force_d_node_velocity = -block(out.c_, n, n - 1);
  out.force_d_node_acceleration = -block(out.m_, n, n - 1);
  out.rows_d_fairlead_position = block(out.k_, n - 1, n);
  out.rows_d_fairlead_velocity = block(out.c_, n - 1, n);
  out.rows_d_fairlead_acceleration = block(out.m_, n - 1, n);
}

// Node i on a penalty seabed with stick-slip friction: the normal penalty force (seabed_penalty_node_load without
// friction) plus F_f = -(F_n / d_s) A T (z + tau z') with F_n the elastic normal force, and the bristle rows
// R_p = p'' - z'. z is the state p' or, anchored, the static bristle z(x) of the node's displacement from its
// anchor; then dF/dx gains dF/dz dz/dx and the bristle rows depend on x instead of p'.
void DynamicLine::add_stick_slip_node(const StickSlipFriction& law, const Eigen::Matrix<double, 3, 2>& plane_basis,
                                      int i, const Vector3& chord, const Eigen::Ref<const Eigen::VectorXd>& xd,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdd, bool jacobian,
                                      LineEvaluation& out) const {
  const auto k = static_cast<size_t>(i);
  const SeabedPlane& plane = seabed_.plane();
  const Vector3& x = out.x_[k];
  const Vector3& v = out.v_[k];
  const PenaltyNodeLoad normal = seabed_penalty_node_load(plane, seabed_.penalty_settings(), seabed_.friction_velocity(),
                                                          tributary_[k], 0.0, 0.0, x, v, chord, jacobian);
  const PenaltyNormalForce pf =
      penalty_normal_force(seabed_.penalty_settings(), tributary_[k], plane.distance(x), plane.normal.dot(v));
  const int p = bristle_coordinate(i);
  Vector2 z = xd.segment<2>(p);
  Eigen::Matrix<double, 2, 3> z_d_position = Eigen::Matrix<double, 2, 3>::Zero();
  const bool anchored = bristles_anchored();
  if (anchored) {
    const StaticBristle sb =
        static_bristle(law, plane_basis.transpose() * (x - bristle_anchors_[k]) / law.stick_displacement);
    z = sb.bristle;
    z_d_position = sb.d_displacement * plane_basis.transpose() / law.stick_displacement;
  }
  const StickSlipForce ff = stick_slip_force(law, plane_basis, plane.normal, friction_axial_[k],
                                             friction_transverse_[k], pf.elastic, v, chord, z);
  const Vector3 force = normal.force + ff.force;
  out.r_[k] -= force;
  out.seabed_force[k] = force;
  out.normal_force[k] = normal.normal;
  out.residual.segment<2>(p) = xdd.segment<2>(p) - ff.rate.rate;
  if (!jacobian) return;
  const auto block = [](std::vector<Matrix3>& blocks, int a, int b) -> Matrix3& {
    return blocks[static_cast<size_t>(3 * a + (b - a + 1))];
  };
  Matrix3 d_position = normal.d_position + pf.d_elastic_d_distance * ff.d_normal_force * plane.normal.transpose();
  if (anchored) d_position += ff.d_bristle * z_d_position;
  block(out.k_, i, i) -= d_position;
  block(out.c_, i, i) -= normal.d_velocity + ff.d_velocity;
  block(out.k_, i, i + 1) -= ff.d_chord;
  block(out.k_, i, behind_node(i)) += ff.d_chord;
  out.node_d_bristle_[k] = anchored ? Eigen::Matrix<double, 3, 2>::Zero() : Eigen::Matrix<double, 3, 2>(-ff.d_bristle);
  out.bristle_d_position_[k] = anchored ? Eigen::Matrix<double, 2, 3>(-ff.rate.d_bristle * z_d_position)
                                        : Eigen::Matrix<double, 2, 3>::Zero();
  out.bristle_d_velocity_[k] = -ff.rate.d_velocity * plane_basis.transpose();
  out.bristle_d_bristle_[k] = anchored ? Eigen::Matrix2d::Zero() : Eigen::Matrix2d(-ff.rate.d_bristle);
}

void DynamicLine::anchor_bristles(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (!has_bristles()) return;
  bristle_anchors_.assign(static_cast<size_t>(nodes()), Vector3::Zero());
  for (int i = first_free_node(); i < elements(); ++i)
    bristle_anchors_[static_cast<size_t>(i)] = x.segment<3>(node_coordinate(i));
}

Eigen::VectorXd DynamicLine::anchored_bristles(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(has_bristles() ? 2 * free_nodes() : 0);
  if (!has_bristles() || !bristles_anchored()) return z;
  const StickSlipFriction& law = *seabed_.stick_slip();
  Eigen::Matrix<double, 3, 2> plane_basis;
  plane_basis << seabed_.plane().tangent1(), seabed_.plane().tangent2();
  for (int i = first_free_node(); i < elements(); ++i) {
    const Vector3 d = x.segment<3>(node_coordinate(i)) - bristle_anchors_[static_cast<size_t>(i)];
    z.segment<2>(bristle_coordinate(i) - node_coordinates()) =
        static_bristle(law, plane_basis.transpose() * d / law.stick_displacement).bristle;
  }
  return z;
}

std::vector<bool> DynamicLine::algebraic_rows() const {
  std::vector<bool> rows(static_cast<size_t>(coordinates()), false);
  if (seabed_.contact() != SeabedContact::constraint) return rows;
  for (int i = first_free_node(); i < elements(); ++i)
    if (contacts_.held(i)) rows[static_cast<size_t>(node_coordinate(i) + 2)] = true;
  return rows;
}

void DynamicLine::hold_nodes_near_seabed(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead,
                                         double tolerance) {
  for (int i = first_free_node(); i < elements(); ++i) {
    if (seabed_.contact() != SeabedContact::none &&
        seabed_.plane().distance(node_position(i, x, fairlead)) <= tolerance)
      contacts_.hold(i);
    else
      contacts_.release(i);
  }
}

int DynamicLine::num_events() const { return seabed_.contact() == SeabedContact::constraint ? free_nodes() : 0; }

void DynamicLine::events(const LineEvaluation& evaluation, const Eigen::Ref<const Eigen::VectorXd>& x,
                         const Vector3& fairlead, Eigen::Ref<Eigen::VectorXd> g) const {
  if (num_events() == 0) return;
  for (int i = first_free_node(); i < elements(); ++i)
    g[i - first_free_node()] = contacts_.held(i) ? evaluation.normal_force[static_cast<size_t>(i)]
                                 : seabed_.plane().distance(node_position(i, x, fairlead));
}

bool DynamicLine::handle_event(int node, int direction, Eigen::Ref<Eigen::VectorXd> x,
                               Eigen::Ref<Eigen::VectorXd> xd) {
  if (num_events() == 0 || node < first_free_node() || node >= elements() || direction >= 0) return false;
  const Vector3& nrm = seabed_.plane().normal;
  if (contacts_.held(node)) {
    contacts_.release(node);
    return true;
  }
  auto p = x.segment<3>(node_coordinate(node));
  auto v = xd.segment<3>(node_coordinate(node));
  p -= seabed_.plane().distance(p) * nrm;
  v -= nrm.dot(v) * nrm;
  contacts_.hold(node);
  return true;
}

bool DynamicLine::in_contact(int node, const Vector3& position) const {
  switch (seabed_.contact()) {
    case SeabedContact::constraint:
      return contacts_.held(node);
    case SeabedContact::penalty:
      return seabed_.plane().distance(position) < 0.0;
    default:
      return false;
  }
}

int DynamicLine::nodes_in_contact(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const {
  int count = 0;
  for (int i = first_free_node(); i < elements(); ++i) count += in_contact(i, node_position(i, x, fairlead)) ? 1 : 0;
  return count;
}

double DynamicLine::seabed_length(const Eigen::Ref<const Eigen::VectorXd>& x, const Vector3& fairlead) const {
  // A free end counts from node 0 only if it lies on the seabed itself.
  if (free_end() && !in_contact(0, node_position(0, x, fairlead))) return 0.0;
  int last = 0;
  while (last + 1 < elements() && in_contact(last + 1, node_position(last + 1, x, fairlead))) ++last;
  return arclength(last);
}

LineEnergy DynamicLine::energy(const SeaState& sea, const Eigen::Ref<const Eigen::VectorXd>& x,
                               const Eigen::Ref<const Eigen::VectorXd>& xd, const PointMotion<double>& fairlead) const {
  const int n = elements();
  const auto velocity = [&](int i) -> Vector3 {
    if (i == 0 && !free_end()) return Vector3::Zero();
    if (i == n) return fairlead.velocity;
    return xd.segment<3>(node_coordinate(i));
  };
  const double own = mass_own(), other = mass_other();
  LineEnergy energy;
  for (int e = 0; e < n; ++e) {
    const LineType& type = element_type(e);
    const double L = element_length_[static_cast<size_t>(e)];
    const Vector3 xa = node_position(e, x, fairlead.position), xb = node_position(e + 1, x, fairlead.position);
    const Vector3 va = velocity(e), vb = velocity(e + 1);
    // 1/2 m L [own (|v_A|^2 + |v_B|^2) + 2 other v_A . v_B]
    energy.kinetic += 0.5 * type.mass_per_length * L *
                      (own * (va.squaredNorm() + vb.squaredNorm()) + 2.0 * other * va.dot(vb));
    energy.strain += type.axial_stiffness * L * slack(((xb - xa).norm() - L) / L, settings_.slack_strain).energy;
    energy.potential += type.weight_in_water(sea.rho(), sea.g()) * L * 0.5 * (xa.z() + xb.z());
  }
  for (int i = 1; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    energy.kinetic += 0.5 * point_mass_[k] * velocity(i).squaredNorm();
    energy.potential += (point_mass_[k] - sea.rho() * point_volume_[k]) * sea.g() * x[node_coordinate(i) + 2];
  }
  return energy;
}

LinePower DynamicLine::power(const LineEvaluation& evaluation, const Eigen::Ref<const Eigen::VectorXd>& xd,
                             const PointMotion<double>& fairlead) const {
  const int n = elements();
  LinePower p;
  p.fairlead = -evaluation.fairlead_force.dot(fairlead.velocity);
  p.hydrodynamic = evaluation.hydrodynamic_force[static_cast<size_t>(n)].dot(fairlead.velocity);
  for (int i = first_free_node(); i < n; ++i) {
    const Vector3 v = xd.segment<3>(node_coordinate(i));
    p.hydrodynamic += evaluation.hydrodynamic_force[static_cast<size_t>(i)].dot(v);
    p.seabed += evaluation.seabed_force[static_cast<size_t>(i)].dot(v);
  }
  for (int e = 0; e < n; ++e) {
    const Vector3 d = evaluation.x_[static_cast<size_t>(e + 1)] - evaluation.x_[static_cast<size_t>(e)];
    const Vector3 dv = evaluation.v_[static_cast<size_t>(e + 1)] - evaluation.v_[static_cast<size_t>(e)];
    p.axial_damping -= evaluation.damping_tension[static_cast<size_t>(e)] * d.dot(dv) / d.norm();
  }
  return p;
}

}  // namespace floatdyn
