// Finite-depth dispersion (dispersion.h).
#include "sea/dispersion.h"

#include <cmath>

namespace heavesim {

double Wavenumber(double omega_rad_s, double g_mps2, std::optional<double> depth_m) {
  const double w2 = omega_rad_s * omega_rad_s;
  const double k0 = w2 / g_mps2;
  if (!depth_m) return k0;
  const double h = *depth_m;
  // tanh(x) rounds to 1 for x > 19.1: the deep-water root is the root
  if (!(k0 > 0.0) || k0 * h > 20.0) return k0;
  // Newton on f(k) = g k tanh(k h) - w^2 from Eckart's k0 / sqrt(tanh(k0 h)) (within 5 %
  // of the root at any depth); f is increasing, and from there a few steps reach rounding
  double k = k0 / std::sqrt(std::tanh(k0 * h));
  for (int i = 0; i < 60; ++i) {
    const double th = std::tanh(k * h);
    const double f = g_mps2 * k * th - w2;
    const double df = g_mps2 * (th + k * h * (1.0 - th * th));
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-16 * k) break;
  }
  return k;
}

}  // namespace heavesim
