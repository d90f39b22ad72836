// The elastic catenary hanging freely between two points (no seabed), in closed form up to two nested
// bisections: the reference for dynamic lines that hang above the seabed (jumpers, risers).
#pragma once

#include <algorithm>
#include <cmath>

namespace floatdyn::testing {

// The elastic catenary hanging between two points (no seabed), the second at span X and height Z from the
// first, by the anchor's vertical tension V_a (negative when the line leaves the first point downwards):
//   x = H/w [asinh(V_f/H) - asinh(V_a/H)] + H L/EA,
//   z = (sqrt(H^2 + V_f^2) - sqrt(H^2 + V_a^2))/w + (V_a L + w L^2/2)/EA,   V_f = V_a + w L.
// z grows with V_a at fixed H and x grows with H along z = Z: nested bisections.
struct HangingLine {
  double h, v_anchor, v_fairlead;  // N
  double sag;                      // m, lowest point below the first end
};

inline HangingLine hanging_elastic_catenary(double span, double height, double length, double w, double ea) {
  const auto x_of = [&](double h, double va) {
    return h / w * (std::asinh((va + w * length) / h) - std::asinh(va / h)) + h * length / ea;
  };
  const auto z_of = [&](double h, double va) {
    return (std::hypot(h, va + w * length) - std::hypot(h, va)) / w + (va * length + 0.5 * w * length * length) / ea;
  };
  const auto bisect = [](auto f, double lo, double hi) {  // f(lo) < 0 < f(hi)
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const auto va_of = [&](double h) {
    return bisect([&](double va) { return z_of(h, va) - height; }, -w * length, w * length);
  };
  const double h = bisect([&](double h) { return x_of(h, va_of(h)) - span; }, 1e-6 * w * length, 1e3 * w * length);
  const double va = va_of(h);
  const double s_low = std::max(0.0, -va / w);  // arclength of the lowest point
  const double sag = -((std::hypot(h, va + w * s_low) - std::hypot(h, va)) / w + (va * s_low + 0.5 * w * s_low * s_low) / ea);
  return {h, va, va + w * length, sag};
}

}  // namespace floatdyn::testing
