// Linear (Airy) dispersion relation of surface gravity waves on water of constant depth.
#pragma once

namespace floatdyn {

// Wave number k (1/m) of a wave of circular frequency omega (rad/s) on depth h (m) under gravity g
// (m/s^2), the positive root of w^2 = g k tanh(k h), to machine precision. depth <= 0 or infinite
// means deep water, k = w^2 / g. The sign of omega does not matter; omega = 0 gives k = 0; a NaN depth
// gives NaN. Precondition: g > 0.
double wave_number(double omega, double depth, double g);

// Miche's limit: the highest regular wave of period T (s) on depth h (m) before it breaks,
// H_b = 0.142 L tanh(k h) (m), L = 2 pi / k the linear wavelength (0.142 L in deep water).
double breaking_height(double period, double depth, double g);

}  // namespace floatdyn
