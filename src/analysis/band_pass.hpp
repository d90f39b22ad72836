// Zero-phase band-pass of a free-decay record, to take one mode out of a record that mixes several (a sway
// decay that carries roll, say) before its damping is estimated.
//
// The record y_0..y_{N-1} (uniform step dt, about its equilibrium) is extended evenly about its first sample,
// y_{-i} = y_i, which is how a release from rest continues backwards in time (x'(0) = 0), then padded with
// zeros to a power of two M >= 4 N. Its DFT is multiplied by the real, even gain
//     G(f) = 1                                       for f_n 2^-w <= f <= f_n 2^w      (the pass band)
//     G(f) = (1 + cos(pi (|log2(f / f_n)| - w) / w)) / 2   for w < |log2(f / f_n)| < 2 w   (cosine taper)
//     G(f) = 0                                       elsewhere, and at f = 0,
// so the result is real, even and has no phase shift. The last three periods of the record are tapered to zero
// by a half cosine before the transform so that the end of the record does not ring through the pass band; the
// filtered samples of the last five periods are not to be trusted (trusted_until says where they begin).
#pragma once

#include <vector>

namespace floatdyn {

struct BandPass {
  double centre = 0.0;        // Hz, f_n
  double half_octaves = 0.35;  // w: flat within f_n 2^(+-w), zero beyond f_n 2^(+-2w) (a mode 0.7 octave away)
};

struct FilteredRecord {
  std::vector<double> y;      // the filtered record, same length and times as the input
  double trusted_until = 0.0; // s: the end of the record less five periods of f_n (the taper and its ringing)
  double low = 0.0, high = 0.0;  // Hz: the flat pass band f_n 2^-w .. f_n 2^w
};

// Throws std::invalid_argument for non-uniform times (beyond 1e-6 of the step), fewer than 8 samples, or a
// centre frequency not below the Nyquist frequency / 2^(2w).
FilteredRecord band_pass_record(const std::vector<double>& t, const std::vector<double>& y, const BandPass& band);

}  // namespace floatdyn
