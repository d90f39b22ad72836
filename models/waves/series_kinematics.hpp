// The Airy sums of a wave field evaluated by power series about the nodes of a lattice, exact to a stated
// tolerance and an order of magnitude cheaper than summing every component at every point (MODEL §3; the
// direct sums are in wave_field.hpp).
//
// For the components of one heading b, with xi = x cos b + y sin b the distance along it, the profile height
// z' and C_j(t) = exp(i (phase_j - w_j t)), every sum the wave field needs is the real part of an entire
// function of one complex variable, zeta = z' + i xi, or of its mirror in the seabed, zeta~ = -z' + i xi:
//
//     A_f(zeta)  = sum_j W_fj C_j exp(k_j zeta),    B_f(zeta~) = sum_j W_fj e^{-2 k_j h} C_j exp(k_j zeta~),
//     S(i xi)    = sum_j a_j C_j exp(i k_j xi)      (the surface, zeta on z' = 0),
//
// with the weights W_v = a w / (1 - e^{-2kh}) (velocity), W_a = a w^2 / (1 - e^{-2kh}) (acceleration) and
// W_p = rho g a tanh(kh) / (1 - e^{-2kh}) (pressure), because e^{k z'} e^{i theta} = C exp(k zeta) and
// e^{-k (z' + 2h)} e^{i theta} = e^{-2kh} C exp(k zeta~):
//
//     u_h = Re(A_v + B_v)        w     = Re(-i A_v + i B_v)     eta = Re S
//     du_h/dt = Re(-i A_a - i B_a)   dw/dt = Re(-A_a + B_a)   p_d = Re(A_p + B_p)
//
// (u = u_h cos b, v = u_h sin b). About a lattice node c, with r the lattice's covering radius and
// delta = (zeta - c) / r, |delta| <= 1,
//
//     A(zeta) = sum_{n <= N} mu_n delta^n,   mu_n = sum_j W_j C_j e^{k_j c} (k_j r)^n / n!,
//
// and the partial derivatives follow from A'(zeta): d/dz' = A', d/dxi = i A' (for B: d/dz' = -B', d/dxi = i B').
// The order N of each node is the least for which the remainder bound
//     sum_j |W_j| e^{k_j Re c} (k_j r)^{N+1} / (N+1)! e^{k_j r}  <=  tolerance * sum_j |W_j|
// holds for every weight (tolerance 1e-13: the series agree with the direct sums to ~1e-13 of the
// amplitude of each sum), and components below that bound at the node (deep nodes, the seabed mirror) are
// left out of its moments. The moments depend on t only through C_j(t): they are formed once per node and
// per time at which the field is asked (Newton iterations and Jacobian columns at one time share them), and
// each point then costs a Horner evaluation of degree N.
//
// Reach levels. The same bound with k_j r d in place of k_j r holds for the points with |delta| <= d, with
// fewer terms and fewer components: each node keeps the truncation (order, components, start[n]) for the
// radii d_l = 2^{-l/4}, l = 0..8. A point is summed to the order of the least radius that covers it, and a
// node's moments at a new time are formed only to the radius its points used at the previous time (formed
// again, wider, if a point falls outside it), since the points that share a node barely move between two
// times. Every point keeps the remainder bound above, so this is exact to the same tolerance; it saves the
// terms beyond a point's own reach (OC4 and the tank deck use about 0.7 of each node's radius).
//
// Lattice: flow nodes c = -m s + i n s (m >= 0 rows below the surface, n columns along the heading), spacing
// s = sqrt(2) r with k r = 5 at the group's largest wave number, carry A_v, A_a, A_p and the B's; surface
// nodes c = i 2 n r on z' = 0 carry S alone (eta is asked on that line only). A point uses its nearest node. The
// moments of the nodes in use are cached (mutable state: one SeriesKinematics must not be evaluated from two
// threads at once; copies start with an empty cache).
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace floatdyn {

struct WaveComponent;

namespace wave_detail {

// eta (m) and its horizontal gradient, unramped.
struct SurfaceSums {
  double eta = 0.0, eta_x = 0.0, eta_y = 0.0;
};

// The unramped Airy sums at (x, y, z') and their partial derivatives with respect to x, y and the profile
// height z', in the order u, v, w (m/s), du/dt, dv/dt, dw/dt (m/s^2), p_d (Pa).
struct FlowPartials {
  std::array<double, 7> value{}, d_x{}, d_y{}, d_z{};
};

}  // namespace wave_detail

class SeriesKinematics {
 public:
  static constexpr double tolerance = 1e-13;  // of sum_j |W_j| for every sum
  static constexpr double reach = 5.0;        // k_max r, the radius of each node's series in wave numbers

  SeriesKinematics() = default;
  // components with wave numbers set; depth h (m, infinite: deep), rho (kg/m^3), g (m/s^2).
  SeriesKinematics(const std::vector<WaveComponent>& components, double depth, double rho, double g);
  SeriesKinematics(const SeriesKinematics& other);
  SeriesKinematics& operator=(const SeriesKinematics& other);
  SeriesKinematics(SeriesKinematics&& other) noexcept;  // the moved-from object is left empty
  SeriesKinematics& operator=(SeriesKinematics&& other) noexcept;

  bool empty() const { return groups_.empty(); }

  // The unramped surface sums at (x, y) at time t, with the gradient when `slope` (else eta_x = eta_y = 0);
  // false when (x, y) is beyond the lattice (|xi| / s > 2^30 or not finite), where the caller sums directly.
  bool surface(double x, double y, double t, bool slope, wave_detail::SurfaceSums& out) const;
  // The unramped flow sums at (x, y, z'), z' in [-h, 0] (NaN: NaN sums), with their partials when `partials`;
  // false as above.
  bool flow(double x, double y, double zp, double t, bool partials, wave_detail::FlowPartials& out) const;

  // Number of lattice nodes whose moments were formed, of (node, time) moment sets formed, and of those
  // formed again wider for a point beyond the reach of the first (for tests and benchmarks).
  std::size_t nodes() const { return nodes_.size(); }
  std::size_t moment_sets() const { return moment_sets_; }
  std::size_t widened_moment_sets() const { return widened_sets_; }

 private:
  static constexpr int families = 4;  // v, a, p (flow nodes), and the surface weights a_j (surface nodes)

  struct Group {  // the components of one heading, by increasing wave number (SoA)
    double cos_b = 1.0, sin_b = 0.0;
    double spacing = 0.0;  // s, m
    double radius = 0.0;   // r = s / sqrt(2), m
    std::vector<double> k, omega, phase, mirror;    // 1/m, rad/s, rad, e^{-2kh} (0 in deep water)
    std::array<std::vector<double>, families> w;    // W_v, W_a, W_p, a
    std::array<double, families> scale{};           // sum_j |W_fj|
    std::size_t first = 0;                          // index of its first component in the phasor cache
  };
  static constexpr int reach_levels = 9;  // radii d_l = 2^{-l/4} of |delta|, l = 0..8 (1 down to 1/4)
  struct Truncation {  // the series of one node for the points with |delta| <= d_l
    int order = -1;          // N (-1: no component)
    int count = 0;           // components 0..count-1 of the group (the rest are negligible here)
    std::vector<int> start;  // start[n]: the least j whose own series reaches order n
  };
  struct Series {  // one node's A (or B) functions
    std::array<Truncation, reach_levels> level;  // level[0]: the whole disc |delta| <= 1
    std::vector<double> base_re, base_im;  // e^{k_j c} (B: e^{-2 k_j h} e^{k_j c~}), time-independent
    std::array<std::vector<double>, 2> mu_re, mu_im;  // moments [n * families + f], per time slot
    int order() const { return level[0].order; }
  };
  struct Node {
    double zc = 0.0, xic = 0.0;  // node c = zc + i xic
    bool surface = false;  // a surface node (the surface family on z' = 0) or a flow node (v, a, p; A and B)
    Series a, b;
    std::array<std::vector<double>, 2> surface_re;  // surface node: Re(i^n mu_n), per slot
    std::array<double, 2> time{};  // the time of each moment slot
    std::array<bool, 2> filled{};
    std::array<int, 2> formed{};      // the reach level each slot's moments were formed to
    std::array<double, 2> reach{};    // the largest |delta| asked of each slot
    int newest = 0;
  };

  static int level_of(double d);  // the least radius d_l >= d (level 0 beyond it)
  Node& node(int group, double xi, double zp, bool surface) const;  // the nearest node, formed on first use
  // The slot index holding the moments at t, formed at least to the radius d of the point asking.
  int moments_for(const Group& g, Node& n, double t, double d) const;
  void form_moments_of_node(const Group& g, Node& n, double t, int slot, int level) const;
  void form_moments(const Group& g, bool surface, double t, const Series& s, int level,
                    std::vector<double>& mr, std::vector<double>& mi) const;
  Series make_series(const Group& g, double zc, double xic, bool mirror, bool surface) const;
  int phasors(double t) const;  // the slot of phasor_re_/phasor_im_ holding C_j(t) for every component

  std::vector<Group> groups_;
  double depth_ = 0.0;
  mutable std::unordered_map<std::uint64_t, Node> nodes_;
  mutable std::array<std::uint64_t, 2> last_key_{};  // the flow node and the surface node of the last queries
  mutable std::array<Node*, 2> last_node_{};
  mutable std::array<double, 2> phasor_time_{};
  mutable std::array<std::vector<double>, 2> phasor_re_{}, phasor_im_{};
  mutable std::vector<double> work_re_, work_im_;  // C_j base_j (k_j r)^n / n! while forming moments
  mutable std::array<bool, 2> phasor_filled_{};
  mutable int phasor_newest_ = 0;
  mutable std::size_t moment_sets_ = 0;
  mutable std::size_t widened_sets_ = 0;
  std::size_t component_count_ = 0;
};

}  // namespace floatdyn
