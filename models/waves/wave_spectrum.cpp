#include "models/waves/wave_spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace floatdyn {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// 5-point Gauss-Legendre rule on [a, b]: nodes 0, +-sqrt(5 -+ 2 sqrt(10/7)) / 3, weights 128/225,
// (322 +- 13 sqrt(70)) / 900; exact for polynomials of degree 9.
template <class F>
double gauss_legendre_5(const F& g, double a, double b) {
  constexpr std::array<double, 3> x = {0.0, 0.53846931010568309104, 0.90617984593866399280};
  constexpr std::array<double, 3> w = {128.0 / 225.0, 0.47862867049936646804, 0.23692688505618908751};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = w[0] * g(c);
  for (int i = 1; i < 3; ++i) s += w[i] * (g(c - h * x[i]) + g(c + h * x[i]));
  return s * h;
}

// Globally adaptive Gauss-Legendre quadrature: the interval with the largest error estimate |left + right -
// whole| is bisected until the estimates sum to at most tol (absolute), or to rounding level (64 eps times the
// sum of |parts|), or until max_intervals: the work is bounded for any integrand (a very peaked JONSWAP
// included) and the result is the best one the budget allows.
template <class F>
double adaptive(const F& g, double a, double b, double tol) {
  constexpr int max_intervals = 4000;
  struct Piece {
    double a, b, value, error;
    bool operator<(const Piece& other) const { return error < other.error; }
  };
  const auto split = [&](double lo, double hi, double whole, std::array<Piece, 2>& halves) {
    const double m = 0.5 * (lo + hi);
    const double left = gauss_legendre_5(g, lo, m), right = gauss_legendre_5(g, m, hi);
    const double error = std::abs(left + right - whole) / 2.0;
    halves = {Piece{lo, m, left, error}, Piece{m, hi, right, error}};
  };
  std::priority_queue<Piece> pieces;
  std::array<Piece, 2> halves;
  split(a, b, gauss_legendre_5(g, a, b), halves);
  double total = 0.0, error = 0.0, magnitude = 0.0;
  for (const Piece& p : halves) {
    pieces.push(p);
    total += p.value;
    error += p.error;
    magnitude += std::abs(p.value);
  }
  while (static_cast<int>(pieces.size()) < max_intervals &&
         error > std::max(tol, 64.0 * std::numeric_limits<double>::epsilon() * magnitude)) {
    const Piece worst = pieces.top();
    pieces.pop();
    split(worst.a, worst.b, worst.value, halves);
    total -= worst.value;
    error -= worst.error;
    magnitude -= std::abs(worst.value);
    for (const Piece& p : halves) {
      pieces.push(p);
      total += p.value;
      error += p.error;
      magnitude += std::abs(p.value);
    }
  }
  return total;
}

constexpr double relative_tolerance = 1e-13;  // of the moment's scale Hs^2/16 fp^n

void check_order(int n) {
  if (n < 0 || n > 3) throw std::invalid_argument("WaveSpectrum::moment: order n must be 0..3");
}

}  // namespace

WaveSpectrum WaveSpectrum::jonswap(double hs, double tp, double gamma, JonswapNormalisation normalisation) {
  if (!(hs > 0.0) || !std::isfinite(hs)) throw std::invalid_argument("WaveSpectrum::jonswap: Hs must be > 0");
  if (!(tp > 0.0) || !std::isfinite(tp)) throw std::invalid_argument("WaveSpectrum::jonswap: Tp must be > 0");
  if (!(gamma >= 1.0) || !std::isfinite(gamma))
    throw std::invalid_argument("WaveSpectrum::jonswap: gamma must be >= 1");
  WaveSpectrum s;
  s.kind_ = Kind::jonswap;
  s.hs_ = hs;
  s.tp_ = tp;
  s.gamma_ = gamma;
  if (normalisation == JonswapNormalisation::goda) {
    // MODEL Eq. 8 with Goda's factor.
    s.beta_ = 0.0624 / (0.230 + 0.0336 * gamma - 0.185 / (1.9 + gamma)) * (1.094 - 0.01915 * std::log(gamma));
  } else {
    // m0 = beta Hs^2 Tp^-4 integral shape df = Hs^2 / 16.
    s.beta_ = 1.0;
    s.beta_ = hs * hs / 16.0 / s.moment(0);
  }
  s.m0_ = s.moment(0);
  return s;
}

WaveSpectrum WaveSpectrum::pierson_moskowitz(double hs, double tp, JonswapNormalisation normalisation) {
  return jonswap(hs, tp, 1.0, normalisation);
}

WaveSpectrum WaveSpectrum::table(std::vector<double> f, std::vector<double> s) {
  if (f.size() != s.size()) throw std::invalid_argument("WaveSpectrum::table: f and S differ in length");
  if (f.size() < 2) throw std::invalid_argument("WaveSpectrum::table: needs at least two points");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(f[i] >= 0.0) || !std::isfinite(f[i]))
      throw std::invalid_argument("WaveSpectrum::table: frequency " + std::to_string(i) + " must be finite and >= 0");
    if (i > 0 && !(f[i] > f[i - 1]))
      throw std::invalid_argument("WaveSpectrum::table: frequencies must be strictly ascending (point " +
                                  std::to_string(i) + ")");
    if (!(s[i] >= 0.0) || !std::isfinite(s[i]))
      throw std::invalid_argument("WaveSpectrum::table: S at point " + std::to_string(i) + " must be finite and >= 0");
  }
  WaveSpectrum w;
  w.kind_ = Kind::table;
  w.f_ = std::move(f);
  w.s_ = std::move(s);
  w.m0_ = w.moment(0);
  return w;
}

// f^-5 exp(-1.25 (Tp f)^-4) gamma^exp(-(Tp f - 1)^2 / (2 sigma^2)), Hz^-5.
double WaveSpectrum::shape(double f) const {
  const double x = tp_ * f;
  if (!(x > 0.05)) return 0.0;  // exp(-1.25 / 0.05^4) = exp(-2e5) underflows to 0 anyway
  const double x2 = x * x;
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double peak = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  const double f2 = f * f;
  return std::exp(-1.25 / (x2 * x2)) * std::pow(gamma_, peak) / (f2 * f2 * f);
}

double WaveSpectrum::density(double f) const {
  if (!(f > 0.0) && kind_ == Kind::jonswap) return 0.0;
  if (kind_ == Kind::jonswap) return beta_ * hs_ * hs_ / (tp_ * tp_ * tp_ * tp_) * shape(f);
  if (f < f_.front() || f > f_.back() || std::isnan(f)) return 0.0;
  const auto hi = std::upper_bound(f_.begin(), f_.end(), f);
  if (hi == f_.end()) return s_.back();
  const std::size_t j = static_cast<std::size_t>(hi - f_.begin());
  const double r = (f - f_[j - 1]) / (f_[j] - f_[j - 1]);
  return s_[j - 1] + r * (s_[j] - s_[j - 1]);
}

double WaveSpectrum::integrate(int n, double f1, double f2) const {
  if (!(f2 > f1)) return 0.0;
  const auto integrand = [&](double f) { return std::pow(f, n) * density(f); };
  const double fp = peak_frequency();
  const double tol = relative_tolerance * hs_ * hs_ / 16.0 * std::pow(fp, n);
  if (f1 >= 3.0 * fp) {
    // u = fp / f: integral_{f1}^{f2} g(f) df = integral_{fp/f2}^{fp/f1} g(fp/u) fp / u^2 du.
    const auto mapped = [&](double u) { return integrand(fp / u) * fp / (u * u); };
    return adaptive(mapped, fp / f2, fp / f1, tol);
  }
  return adaptive(integrand, f1, f2, tol);
}

double WaveSpectrum::moment(int n) const { return moment(n, 0.0, inf); }

double WaveSpectrum::moment(int n, double f1, double f2) const {
  check_order(n);
  if (!(f1 >= 0.0) || !(f2 >= f1)) throw std::invalid_argument("WaveSpectrum::moment: needs 0 <= f1 <= f2");
  if (kind_ == Kind::table) {
    // Exact: 3-point Gauss-Legendre (nodes 0, +-sqrt(3/5), weights 8/9, 5/9) integrates f^n times a
    // linear function (degree <= 4) exactly on each interval.
    const double node = std::sqrt(0.6);
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < f_.size(); ++i) {
      const double a = std::max(f1, f_[i]), b = std::min(f2, f_[i + 1]);
      if (!(b > a)) continue;
      const auto g = [&](double f) {
        const double r = (f - f_[i]) / (f_[i + 1] - f_[i]);
        return std::pow(f, n) * (s_[i] + r * (s_[i + 1] - s_[i]));
      };
      const double c = 0.5 * (a + b), h = 0.5 * (b - a);
      sum += h * (8.0 / 9.0 * g(c) + 5.0 / 9.0 * (g(c - h * node) + g(c + h * node)));
    }
    return sum;
  }
  const double fp = peak_frequency();
  const std::array<double, 6> breaks = {0.0, 0.5 * fp, fp, 1.5 * fp, 3.0 * fp, inf};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = std::max(f1, breaks[i]), b = std::min(f2, breaks[i + 1]);
    sum += integrate(n, a, b);
  }
  return sum;
}

double WaveSpectrum::tm01() const { return m0_ / moment(1); }
double WaveSpectrum::tm02() const { return std::sqrt(m0_ / moment(2)); }
double WaveSpectrum::hm0() const { return 4.0 * std::sqrt(m0_); }

double WaveSpectrum::peak_frequency() const {
  if (kind_ == Kind::jonswap) return 1.0 / tp_;
  return f_[static_cast<std::size_t>(std::max_element(s_.begin(), s_.end()) - s_.begin())];
}

double WaveSpectrum::frequency_at_energy(double f_from, double energy) const {
  if (!(f_from >= 0.0) || !std::isfinite(f_from))
    throw std::invalid_argument("WaveSpectrum::frequency_at_energy: f_from must be finite and >= 0");
  if (!(energy >= 0.0)) throw std::invalid_argument("WaveSpectrum::frequency_at_energy: energy must be >= 0");
  if (energy == 0.0) return f_from;
  const auto energy_between = [&](double a, double b) { return a <= b ? moment(0, a, b) : -moment(0, b, a); };
  // Bracket [lo, hi] with E(lo) <= energy <= E(hi), E(f) = integral_{f_from}^{f} S.
  double lo = f_from, e_lo = 0.0;
  double hi = kind_ == Kind::table ? std::max(f_from, f_.back()) : 2.0 * std::max(f_from, peak_frequency());
  double e_hi = energy_between(f_from, hi);
  for (int i = 0; kind_ == Kind::jonswap && e_hi < energy && i < 64; ++i) {
    const double next = 2.0 * hi;
    e_hi += energy_between(hi, next);
    hi = next;
  }
  if (e_hi < energy * (1.0 - 1e-13))
    throw std::invalid_argument("WaveSpectrum::frequency_at_energy: the spectrum above " + std::to_string(f_from) +
                                " Hz holds less energy than asked for");
  if (e_hi <= energy) return hi;
  // Newton on E(f) - energy with E' = S, bisection when Newton leaves the bracket or S = 0.
  double x = lo, e_x = e_lo;
  for (int i = 0; i < 200; ++i) {
    const double r = energy - e_x;
    if (std::abs(r) <= 1e-14 * energy) return x;
    const double s = density(x);
    double next = s > 0.0 ? x + r / s : lo;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double e_next = e_x + energy_between(x, next);
    if (e_next < energy) {
      lo = next;
      e_lo = e_next;
    } else {
      hi = next;
      e_hi = e_next;
    }
    x = next;
    e_x = e_next;
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) return x;
  }
  return x;
}

double WaveSpectrum::energy_quantile(double q) const {
  if (!(q > 0.0 && q < 1.0)) throw std::invalid_argument("WaveSpectrum::energy_quantile: q must be in (0, 1)");
  return frequency_at_energy(0.0, q * m0_);
}

}  // namespace floatdyn
