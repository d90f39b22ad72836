// One-sided wave spectrum S(f) of the surface elevation, m^2/Hz, f in Hz (MODEL §3, Eq. 7-8).
//
// JONSWAP (Eq. 7):
//     S(f) = beta_J Hs^2 Tp^-4 f^-5 exp(-1.25 (Tp f)^-4) gamma^exp(-(Tp f - 1)^2 / (2 sigma^2)),
//     sigma = 0.07 for f <= 1/Tp, 0.09 above; gamma = 1 is the Pierson-Moskowitz spectrum.
// Normalisation beta_J (Eq. 8, Goda):
//     beta_J = 0.0624 / (0.230 + 0.0336 gamma - 0.185 / (1.9 + gamma)) (1.094 - 0.01915 ln gamma).
// Checked numerically (tests/models/test_wave_spectrum.cpp): with Goda's factor (1.094 - 0.01915 ln gamma)
// m0 = 1.093, 1.068, 1.057 Hs^2/16 for gamma = 1, 3.3, 7, so m0 = Hs^2/16 fails by 7 % at gamma = 3.3;
// the factor turns Hs into H_1/3 of a zero-crossing analysis (Goda's H_1/3 ~ 3.8 sqrt(m0)). Without it
// the formula gives m0 = 0.9994, 0.9974, 0.9998 Hs^2/16 (and exactly 5/16 = 0.3125 would be the
// Pierson-Moskowitz value for gamma = 1, against 0.3123). Hence two normalisations:
//   hm0  (default): beta_J chosen so that m0 = Hs^2/16 exactly, i.e. Hs = Hm0 = 4 sqrt(m0);
//   goda:           Eq. 8 as written, factor included (Hs read as H_1/3).
// The spectral shape, and so Tm01 and Tm02, is the same for both.
//
// Table: S given at ascending frequencies, linear in between, zero outside the table.
//
// Moments m_n = integral f^n S(f) df (m^2 Hz^n): exact Gauss-Legendre per table interval; for JONSWAP
// adaptive 5-point Gauss-Legendre on [0, 3 fp] split at 0.5 fp, fp, 1.5 fp, plus the tail above 3 fp
// mapped to u = fp / f in (0, 1/3] (the integrand f^(n-5) becomes u^(3-n), smooth for n <= 3); relative
// accuracy ~1e-13. n = 0..3 (m4 diverges for the f^-5 tail).
#pragma once

#include <vector>

namespace floatdyn {

enum class JonswapNormalisation { hm0, goda };

class WaveSpectrum {
 public:
  // Hs (m) > 0, Tp (s) > 0, gamma >= 1; std::invalid_argument otherwise.
  static WaveSpectrum jonswap(double hs, double tp, double gamma = 3.3,
                              JonswapNormalisation normalisation = JonswapNormalisation::hm0);
  static WaveSpectrum pierson_moskowitz(double hs, double tp,
                                        JonswapNormalisation normalisation = JonswapNormalisation::hm0);
  // S (m^2/Hz, >= 0) at strictly ascending frequencies f (Hz, >= 0), at least two points.
  static WaveSpectrum table(std::vector<double> f, std::vector<double> s);

  double density(double f) const;  // S(f), m^2/Hz; 0 for f <= 0

  // m_n over [0, inf) and over [f1, f2] (0 <= f1 <= f2, f2 may be infinite), n = 0..3.
  double moment(int n) const;
  double moment(int n, double f1, double f2) const;
  double tm01() const;  // m0 / m1, s
  double tm02() const;  // sqrt(m0 / m2), s
  double hm0() const;   // 4 sqrt(m0), m

  double peak_frequency() const;  // Hz: 1/Tp, or the first table point of largest S
  // beta_J of the JONSWAP normalisation in use (0 for a table).
  double beta() const { return beta_; }

  // The frequency f >= f_from (Hz) with integral_{f_from}^{f} S df = energy (m^2, >= 0), to ~1e-13
  // relative; std::invalid_argument if the spectrum above f_from holds less than that.
  double frequency_at_energy(double f_from, double energy) const;
  // The frequency below which the fraction q (0 < q < 1) of m0 lies, Hz.
  double energy_quantile(double q) const;

 private:
  enum class Kind { jonswap, table };
  WaveSpectrum() = default;
  double integrate(int n, double f1, double f2) const;  // [f1, f2] within one smooth piece
  double shape(double f) const;                          // JONSWAP S / (beta Hs^2 Tp^-4)

  Kind kind_ = Kind::table;
  double hs_ = 0.0, tp_ = 0.0, gamma_ = 1.0, beta_ = 0.0;  // m, s, -, -
  std::vector<double> f_, s_;                             // Hz, m^2/Hz
  double m0_ = 0.0;                                       // m^2
};

}  // namespace floatdyn
