#include "models/waves/series_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "models/waves/wave_field.hpp"

namespace floatdyn {
namespace {

constexpr int max_order = 60;           // (k r)^61 / 61! < 1e-41 for k r = 5: never reached
constexpr std::size_t max_nodes = 20000;  // the cache is cleared beyond this (a far-drifting body)
constexpr double max_index = 1073741824.0;  // 2^30 lattice spacings
// The reach levels' radii d_l = 2^{-l/4} of |delta|.
constexpr std::array<double, 9> reach_radius{1.0, 0.84089641525371454, 0.70710678118654752, 0.59460355750136054,
                                             0.5, 0.42044820762685727, 0.35355339059327376, 0.29730177875068027,
                                             0.25};

std::uint64_t key_of(std::size_t group, long row, long column) {
  return (static_cast<std::uint64_t>(group) << 56) ^ (static_cast<std::uint64_t>(row & 0xffffff) << 32) ^
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(column));
}

// mu_n[f] = sum_{j >= start[n]} w_f[j] e_j, e_j <- e_j k_j r / (n + 1), for n = 0..order: the moments of
// form_moments (e_j enters as C_j base_j; the components before start[n] have their term n inside the
// truncation bound, and start[n] does not decrease with n). Built for AVX2 with FMA as well as for the
// baseline, chosen when the program loads.
__attribute__((target_clones("arch=haswell", "default"))) void accumulate_moments(
    const double* k, const double* w0, const double* w1, const double* w2, const double* w3, int count, int order,
    const int* start, double radius, bool surface, double* er, double* ei, double* mr, double* mi) {
  // surface: the surface family (w3) only; else the flow families w0, w1, w2.
  constexpr int stride = 4;
  for (int n = 0; n <= order; ++n) {
    double r0 = 0.0, r1 = 0.0, r2 = 0.0, r3 = 0.0, i0 = 0.0, i1 = 0.0, i2 = 0.0, i3 = 0.0;
    const int first = start[n];
    if (surface) {
#pragma omp simd reduction(+ : r3, i3)
      for (int j = first; j < count; ++j) r3 += w3[j] * er[j], i3 += w3[j] * ei[j];
    } else {
#pragma omp simd reduction(+ : r0, r1, r2, i0, i1, i2)
      for (int j = first; j < count; ++j) {
        r0 += w0[j] * er[j], i0 += w0[j] * ei[j];
        r1 += w1[j] * er[j], i1 += w1[j] * ei[j];
        r2 += w2[j] * er[j], i2 += w2[j] * ei[j];
      }
    }
    double* re = mr + n * stride;
    double* im = mi + n * stride;
    re[0] = r0, re[1] = r1, re[2] = r2, re[3] = r3;
    im[0] = i0, im[1] = i1, im[2] = i2, im[3] = i3;
    const double step = radius / (n + 1);  // times k_j r / (n + 1)
#pragma omp simd
    for (int j = first; j < count; ++j) {
      er[j] *= k[j] * step;
      ei[j] *= k[j] * step;
    }
  }
}

}  // namespace

SeriesKinematics::SeriesKinematics(const std::vector<WaveComponent>& components, double depth, double rho,
                                   double g)
    : depth_(depth), component_count_(components.size()) {
  // Group by heading, each group by increasing wave number (deep nodes then use a prefix of it).
  std::map<double, std::vector<const WaveComponent*>> by_heading;
  for (const WaveComponent& c : components) by_heading[c.heading].push_back(&c);
  const bool deep = std::isinf(depth);
  std::size_t first = 0;
  for (auto& [heading, members] : by_heading) {
    std::stable_sort(members.begin(), members.end(),
                     [](const WaveComponent* a, const WaveComponent* b) { return a->wave_number < b->wave_number; });
    Group grp;
    grp.cos_b = std::cos(heading);
    grp.sin_b = std::sin(heading);
    for (const WaveComponent* c : members) {
      const double two_kh = 2.0 * c->wave_number * depth;
      const double mirror = deep ? 0.0 : std::exp(-two_kh);
      const double inv_sinh = deep ? 1.0 : 1.0 / -std::expm1(-two_kh);  // 1 / (1 - e^{-2kh})
      const double tanh_kh = deep ? 1.0 : -std::expm1(-two_kh) / (1.0 + mirror);
      const double a_omega = c->amplitude * c->omega;
      grp.k.push_back(c->wave_number);
      grp.omega.push_back(c->omega);
      grp.phase.push_back(c->phase);
      grp.mirror.push_back(mirror);
      grp.w[0].push_back(a_omega * inv_sinh);
      grp.w[1].push_back(a_omega * c->omega * inv_sinh);
      grp.w[2].push_back(rho * g * c->amplitude * tanh_kh * inv_sinh);
      grp.w[3].push_back(c->amplitude);
    }
    for (int f = 0; f < families; ++f)
      for (double w : grp.w[f]) grp.scale[f] += std::abs(w);
    grp.radius = reach / grp.k.back();
    grp.spacing = std::sqrt(2.0) * grp.radius;
    grp.first = first;
    first += members.size();
    groups_.push_back(std::move(grp));
  }
}

SeriesKinematics::SeriesKinematics(const SeriesKinematics& other)
    : groups_(other.groups_), depth_(other.depth_), component_count_(other.component_count_) {}

SeriesKinematics::SeriesKinematics(SeriesKinematics&& other) noexcept : SeriesKinematics() {
  groups_ = std::move(other.groups_);
  depth_ = other.depth_;
  component_count_ = other.component_count_;
  other = SeriesKinematics();
}

SeriesKinematics& SeriesKinematics::operator=(SeriesKinematics&& other) noexcept {
  if (this != &other) {
    groups_ = std::move(other.groups_);
    depth_ = other.depth_;
    component_count_ = other.component_count_;
    nodes_.clear();
    last_node_ = {};
    phasor_filled_ = {};
    moment_sets_ = 0;
    widened_sets_ = 0;
  }
  return *this;
}

SeriesKinematics& SeriesKinematics::operator=(const SeriesKinematics& other) {
  if (this != &other) *this = SeriesKinematics(other);
  return *this;
}

// C_j(t) = exp(i (phase_j - w_j t)) for every component, kept for the two most recent times.
int SeriesKinematics::phasors(double t) const {
  for (int s = 0; s < 2; ++s)
    if (phasor_filled_[s] && phasor_time_[s] == t) return s;
  const int slot = 1 - phasor_newest_;
  std::vector<double>& re = phasor_re_[slot];
  std::vector<double>& im = phasor_im_[slot];
  re.resize(component_count_);
  im.resize(component_count_);
  for (const Group& grp : groups_)
    for (std::size_t j = 0; j < grp.k.size(); ++j) {
      const double arg = grp.phase[j] - grp.omega[j] * t;
      re[grp.first + j] = std::cos(arg);
      im[grp.first + j] = std::sin(arg);
    }
  phasor_time_[slot] = t;
  phasor_filled_[slot] = true;
  phasor_newest_ = slot;
  return slot;
}

// The components of a node's A functions (mirror: its B functions) above the truncation bound (a prefix of
// the group, up to the last one that is not negligible), their time-independent factors e^{k c}
// (e^{-2kh} e^{k c~}) and, for each reach level d_l, the order N and start[n] for the points with
// |delta| <= d_l (the bound with k_j r d_l for k_j r).
SeriesKinematics::Series SeriesKinematics::make_series(const Group& g, double zc, double xic, bool mirror,
                                                       bool surface) const {
  Series s;
  const double r = g.radius;
  const std::size_t count = g.k.size();
  // Each component may leave out tolerance / (2 count) of each scale, either whole (negligible at this node)
  // or as the tail of its series.
  const double share = tolerance / (2.0 * static_cast<double>(count));
  std::vector<double> weight(count);  // max over families of |W_fj| / scale_f, times e^{k Re c}
  for (std::size_t j = 0; j < count; ++j) {
    // e^{k Re c}; for B, e^{-2kh} e^{-k zc} = e^{-k (2h + zc)}
    const double magnitude = mirror ? g.mirror[j] * std::exp(-g.k[j] * zc) : std::exp(g.k[j] * zc);
    double largest = 0.0;
    for (int f = surface ? families - 1 : 0; f < (surface ? families : families - 1); ++f)
      if (g.scale[f] > 0.0) largest = std::max(largest, std::abs(g.w[f][j]) / g.scale[f]);
    weight[j] = largest * magnitude;
  }
  std::vector<int> own_order(count);  // each component's N_j at one level (-1: negligible there)
  for (int l = 0; l < reach_levels; ++l) {
    const double d = reach_radius[l];
    Truncation& tr = s.level[l];
    std::fill(own_order.begin(), own_order.end(), -1);
    for (std::size_t j = 0; j < count; ++j) {
      const double krd = g.k[j] * r * d;
      const double bound = weight[j] * std::exp(krd);  // of the component's terms over |delta| <= d
      if (!(bound > share)) continue;
      tr.count = static_cast<int>(j) + 1;
      double term = 1.0;  // (k r d)^n / n!
      int n = 0;
      while (n < max_order && bound * term * krd / (n + 1) > share) {
        term *= krd / (n + 1);
        ++n;
      }
      own_order[j] = n;
      tr.order = std::max(tr.order, n);
    }
    // start[n] = min { j : N_j >= n }: the moment of order n sums from there (a component with N_j < n has
    // its term n in the tail its own bound allows for).
    tr.start.assign(std::max(tr.order, 0) + 1, tr.count);
    for (int j = tr.count - 1; j >= 0; --j)
      for (int n = 0; n <= own_order[j]; ++n) tr.start[n] = j;
  }
  const int kept = s.level[0].count;  // the widest level keeps the most components
  s.base_re.resize(kept);
  s.base_im.resize(kept);
  for (int j = 0; j < kept; ++j) {
    const double magnitude = mirror ? g.mirror[j] * std::exp(-g.k[j] * zc) : std::exp(g.k[j] * zc);
    const double phase = g.k[j] * xic;  // e^{k c} = e^{k Re c} (cos k xic + i sin k xic)
    s.base_re[j] = magnitude * std::cos(phase);
    s.base_im[j] = magnitude * std::sin(phase);
  }
  return s;
}

int SeriesKinematics::level_of(double d) {
  int l = 0;
  while (l + 1 < reach_levels && reach_radius[l + 1] >= d) ++l;
  return l;
}

// mu_n = sum_j W_fj C_j(t) base_j (k_j r)^n / n! for the node's families (surface or flow), to the
// truncation of reach level `level`, into mr, mi. The sums over j are written as SIMD reductions
// (#pragma omp simd, compiled with -fopenmp-simd).
void SeriesKinematics::form_moments(const Group& g, bool surface, double t, const Series& s, int level,
                                    std::vector<double>& mr, std::vector<double>& mi) const {
  const Truncation& tr = s.level[level];
  const int terms = (tr.order + 1) * families;
  mr.assign(terms, 0.0);
  mi.assign(terms, 0.0);
  if (tr.order < 0) return;
  const int p = phasors(t);
  const double* cr = phasor_re_[p].data() + g.first;
  const double* ci = phasor_im_[p].data() + g.first;
  const int count = tr.count;
  work_re_.resize(count);
  work_im_.resize(count);
  double* er = work_re_.data();
  double* ei = work_im_.data();
  const double* br = s.base_re.data();
  const double* bi = s.base_im.data();
#pragma omp simd
  for (int j = 0; j < count; ++j) {  // C_j base_j
    er[j] = cr[j] * br[j] - ci[j] * bi[j];
    ei[j] = cr[j] * bi[j] + ci[j] * br[j];
  }
  accumulate_moments(g.k.data(), g.w[0].data(), g.w[1].data(), g.w[2].data(), g.w[3].data(), count, tr.order,
                     tr.start.data(), g.radius, surface, er, ei, mr.data(), mi.data());
  ++moment_sets_;
}

// The node's moments at t (A and B, or the surface's with Re(i^n mu_n), i^n = 1, i, -1, -i) to `level`.
void SeriesKinematics::form_moments_of_node(const Group& g, Node& n, double t, int slot, int level) const {
  form_moments(g, n.surface, t, n.a, level, n.a.mu_re[slot], n.a.mu_im[slot]);
  if (!n.surface) form_moments(g, false, t, n.b, level, n.b.mu_re[slot], n.b.mu_im[slot]);
  if (n.surface) {
    std::vector<double>& c = n.surface_re[slot];
    const int order = n.a.level[level].order;
    c.resize(order + 1);
    for (int k = 0; k <= order; ++k) {
      const double re = n.a.mu_re[slot][k * families + 3], im = n.a.mu_im[slot][k * families + 3];
      c[k] = k % 4 == 0 ? re : k % 4 == 1 ? -im : k % 4 == 2 ? -re : im;
    }
  }
  n.formed[slot] = level;
}

// A slot at t whose moments reach d is used as it is; one whose moments stop short of d is formed again to
// the widest point asked of it. A new time is formed to the reach the node's points used at the previous
// time (the whole disc at a node's first time), or d if wider.
int SeriesKinematics::moments_for(const Group& g, Node& n, double t, double d) const {
  for (int s = 0; s < 2; ++s)
    if (n.filled[s] && n.time[s] == t) {
      n.reach[s] = std::max(n.reach[s], d);
      if (n.formed[s] > level_of(d)) {
        form_moments_of_node(g, n, t, s, level_of(n.reach[s]));
        ++widened_sets_;
      }
      return s;
    }
  const int slot = 1 - n.newest;
  const double previous = n.filled[n.newest] ? n.reach[n.newest] : 1.0;
  form_moments_of_node(g, n, t, slot, level_of(std::max(previous, d)));
  n.reach[slot] = d;
  n.time[slot] = t;
  n.filled[slot] = true;
  n.newest = slot;
  return slot;
}

SeriesKinematics::Node& SeriesKinematics::node(int group, double xi, double zp, bool surface) const {
  const Group& g = groups_[group];
  // Flow nodes on the square lattice of spacing s; surface nodes on z' = 0 every 2 r (the surface is only
  // asked on that line, where |delta| <= 1 needs no more), keyed by a row of their own.
  constexpr long surface_row = 0xffffff;
  const long row = surface ? surface_row : std::max(0L, static_cast<long>(std::floor(-zp / g.spacing + 0.5)));
  const double spacing = surface ? 2.0 * g.radius : g.spacing;
  const long column = static_cast<long>(std::floor(xi / spacing + 0.5));
  const std::uint64_t key = key_of(group, row, column);
  // Most queries follow one at the same node: the last surface node and the last flow node are kept.
  std::uint64_t& last_key = last_key_[surface ? 1 : 0];
  Node*& last_node = last_node_[surface ? 1 : 0];
  if (last_node && key == last_key) return *last_node;
  if (const auto it = nodes_.find(key); it != nodes_.end()) {
    last_key = key;
    last_node = &it->second;
    return it->second;
  }
  if (nodes_.size() >= max_nodes) {
    nodes_.clear();
    last_node_ = {};
  }
  Node n;
  n.surface = surface;
  n.zc = surface ? 0.0 : -static_cast<double>(row) * g.spacing;
  n.xic = static_cast<double>(column) * spacing;
  n.a = make_series(g, n.zc, n.xic, false, surface);
  if (!surface && std::isfinite(depth_)) n.b = make_series(g, n.zc, n.xic, true, false);
  last_key = key;
  last_node = &nodes_.emplace(key, std::move(n)).first->second;  // unordered_map keeps references on rehash
  return *last_node;
}

namespace {

// Horner sums of the four families of one series (moments stored [n * 4 + f]) at delta = dr + i di: values
// v_f = sum mu_n delta^n and, when asked, the derivatives with respect to delta, d_f = sum n mu_n delta^(n-1).
// The families run in the SIMD lanes (AVX2 with FMA where the machine has it).
__attribute__((target_clones("arch=haswell", "default"))) void horner(const double* mr, const double* mi, int order,
                                                                       double dr, double di, bool derivative,
                                                                       double* vr, double* vi, double* pr,
                                                                       double* pi) {
  constexpr int F = 4;
  double ar[F] = {}, ai[F] = {}, br[F] = {}, bi[F] = {};
  for (int n = order; n >= 0; --n) {
    const double* re = mr + n * F;
    const double* im = mi + n * F;
    if (derivative) {
#pragma omp simd
      for (int f = 0; f < F; ++f) {  // p = p delta + v
        const double r = br[f] * dr - bi[f] * di + ar[f];
        bi[f] = br[f] * di + bi[f] * dr + ai[f];
        br[f] = r;
      }
    }
#pragma omp simd
    for (int f = 0; f < F; ++f) {  // v = v delta + mu_n
      const double r = ar[f] * dr - ai[f] * di + re[f];
      ai[f] = ar[f] * di + ai[f] * dr + im[f];
      ar[f] = r;
    }
  }
  for (int f = 0; f < F; ++f) vr[f] = ar[f], vi[f] = ai[f], pr[f] = br[f], pi[f] = bi[f];
}

}  // namespace

bool SeriesKinematics::surface(double x, double y, double t, bool slope, wave_detail::SurfaceSums& out) const {
  out = {};
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    const double xi = x * g.cos_b + y * g.sin_b;
    if (!(std::abs(xi) < max_index * g.spacing)) return false;
  }
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    const double xi = x * g.cos_b + y * g.sin_b;
    Node& n = node(static_cast<int>(gi), xi, 0.0, true);
    if (n.a.order() < 0) continue;
    // On the surface delta = i d, d = (xi - xic) / r, and eta = Re S = sum_n Re(i^n mu_n) d^n: a real
    // polynomial whose coefficients moments_for keeps (surface_re); d eta / d xi = (d eta / d d) / r.
    const double d = (xi - n.xic) / g.radius;
    const int slot = moments_for(g, n, t, std::abs(d));
    const double* c = n.surface_re[slot].data();
    const int order = n.a.level[level_of(std::abs(d))].order;
    double eta = 0.0, eta_d = 0.0;
    if (slope) {
      for (int k = order; k >= 0; --k) {
        eta_d = eta_d * d + eta;
        eta = eta * d + c[k];
      }
    } else {
      for (int k = order; k >= 0; --k) eta = eta * d + c[k];
    }
    out.eta += eta;
    const double eta_xi = eta_d / g.radius;
    out.eta_x += eta_xi * g.cos_b;
    out.eta_y += eta_xi * g.sin_b;
  }
  return true;
}

bool SeriesKinematics::flow(double x, double y, double zp, double t, bool partials,
                            wave_detail::FlowPartials& out) const {
  out = {};
  for (const Group& g : groups_)
    if (!(std::abs(x * g.cos_b + y * g.sin_b) < max_index * g.spacing)) return false;
  if (!std::isfinite(zp)) {  // a NaN position gives NaN sums, as the direct sums would
    out.value.fill(zp);
    out.d_x.fill(zp);
    out.d_y.fill(zp);
    out.d_z.fill(zp);
    return true;
  }
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    const double xi = x * g.cos_b + y * g.sin_b;
    Node& n = node(static_cast<int>(gi), xi, zp, false);
    const double di = (xi - n.xic) / g.radius;
    const double dr = (zp - n.zc) / g.radius;
    const double reach = std::sqrt(dr * dr + di * di);  // |delta| (<= ~1), the same for B's mirrored delta
    const int slot = moments_for(g, n, t, reach);
    const int level = level_of(reach);
    std::array<double, families> ar{}, ai{}, apr{}, api{}, br{}, bi{}, bpr{}, bpi{};
    if (n.a.level[level].order >= 0)
      horner(n.a.mu_re[slot].data(), n.a.mu_im[slot].data(), n.a.level[level].order, dr, di, partials,
             ar.data(), ai.data(), apr.data(), api.data());
    if (n.b.level[level].order >= 0)  // B at zeta~ = -z' + i xi about c~ = -zc + i xic
      horner(n.b.mu_re[slot].data(), n.b.mu_im[slot].data(), n.b.level[level].order, -dr, di, partials,
             br.data(), bi.data(), bpr.data(), bpi.data());
    // Each output is Re(alpha A + beta B) for a family f; its partials are Re(alpha A' - beta B') in z' and
    // Re(i alpha A' + i beta B') in xi, with A' = (dA/ddelta) / r.
    struct Output {
      int family;
      double alpha_re, alpha_im, beta_re, beta_im;
    };
    static constexpr std::array<Output, 5> outputs{{
        {0, 1, 0, 1, 0},    // u_h = Re(A_v + B_v)
        {0, 0, -1, 0, 1},   // w = Re(-i A_v + i B_v)
        {1, 0, -1, 0, -1},  // du_h/dt = Re(-i A_a - i B_a)
        {1, -1, 0, 1, 0},   // dw/dt = Re(-A_a + B_a)
        {2, 1, 0, 1, 0},    // p_d = Re(A_p + B_p)
    }};
    std::array<double, 5> value{}, d_z{}, d_xi{};
    const double inv_r = 1.0 / g.radius;
    for (int o = 0; o < 5; ++o) {
      const Output& q = outputs[o];
      const int f = q.family;
      value[o] = q.alpha_re * ar[f] - q.alpha_im * ai[f] + q.beta_re * br[f] - q.beta_im * bi[f];
      if (!partials) continue;
      const double a1r = apr[f] * inv_r, a1i = api[f] * inv_r, b1r = bpr[f] * inv_r, b1i = bpi[f] * inv_r;
      d_z[o] = (q.alpha_re * a1r - q.alpha_im * a1i) - (q.beta_re * b1r - q.beta_im * b1i);
      // Re(i alpha A') = -Im(alpha A') = -(alpha_re a1i + alpha_im a1r)
      d_xi[o] = -(q.alpha_re * a1i + q.alpha_im * a1r) - (q.beta_re * b1i + q.beta_im * b1r);
    }
    // Outputs in the order u, v, w, du, dv, dw, p_d: the horizontal ones split along the heading.
    const std::array<int, 7> source{0, 0, 1, 2, 2, 3, 4};
    const std::array<double, 7> along{g.cos_b, g.sin_b, 1.0, g.cos_b, g.sin_b, 1.0, 1.0};
    for (int i = 0; i < 7; ++i) {
      const double s = along[i];
      out.value[i] += s * value[source[i]];
      out.d_z[i] += s * d_z[source[i]];
      out.d_x[i] += s * d_xi[source[i]] * g.cos_b;
      out.d_y[i] += s * d_xi[source[i]] * g.sin_b;
    }
  }
  return true;
}

}  // namespace floatdyn
