// Linear dispersion and the depth profiles of Airy waves over a flat seabed at z = -h.
//   dispersion   w^2 = g k tanh(k h)            (deep water, h unset: w^2 = g k)
//   pressure     rho g a cosh(k (z + h)) / cosh(k h) cos(th)
//   velocity     a w cosh(k (z + h)) / sinh(k h) cos(th) along the direction,
//                a w sinh(k (z + h)) / sinh(k h) sin(th) up
// (DNV-RP-C205 3.2.2). With E = e^{k z} and q = e^{-2 k h} the ratios are
//   cosh(k (z + h)) / cosh(k h) = (E + q / E) / (1 + q)
//   cosh(k (z + h)) / sinh(k h) = (E + q / E) / (1 - q)
//   sinh(k (z + h)) / sinh(k h) = (E - q / E) / (1 - q)
// one exp and one division per point, as cheap as the deep-water e^{k z} but for the division.
#pragma once

#include <optional>

namespace heavesim {

/// The wavenumber of frequency w (rad/s) at depth h: deep water (k = w^2 / g) when h is
/// unset, else the root of w^2 = g k tanh(k h) by Newton's method to 1e-15 relative.
double Wavenumber(double omega_rad_s, double g_mps2, std::optional<double> depth_m);

/// From this k h on a component is deep-water to double precision: the hyperbolic
/// profiles differ from e^{k z} by at most e^{-k h} (at the seabed) of the surface value,
/// below half an ulp of 1 (2^-53, k h > 36.7), and tanh(k h) rounds to 1.
inline constexpr double kDeepWaterKh = 37.0;

}  // namespace heavesim
