// ADRC with its tracking differentiator against the exact discrete transfer function.
#include "control/adrc_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::RunPlant;
using cd = std::complex<double>;

constexpr double kT = 0.01, kW = 0.83, kAmplitude = 100.0;  // the paper's wave on the drum

// |E / R| at z = e^{j w T} for the ideal plant theta(k+1) = theta(k) + T W. There the
// ESO is exact (its model is the plant), so z_1 = theta and z_2 = 0, and
//   theta(k+1) = theta(k) + T (w_c (r(k) - theta(k)) + v_2(k)),
//   v(k+1) = Phi v(k) + (I - Phi) e_1 r(k),  Phi = e^{A T} (adrc_controller.h),
// give Theta / R = T (w_c + H_2(z)) / (z - 1 + w_c T), H_2 = [(zI - Phi)^-1 (I - Phi) e_1]_2.
double ErrorGain(const AdrcGains& g) {
  const cd z = std::polar(1.0, kW * kT);
  cd h2 = 0.0;
  if (g.td_bandwidth_radps > 0.0) {
    const double w = g.td_bandwidth_radps, wt = w * kT, e = std::exp(-wt);
    const double p11 = e * (1 + wt), p12 = e * kT, p21 = -e * w * wt, p22 = e * (1 - wt);
    // (zI - Phi)^-1 (I - Phi) e_1: the first column of I - Phi is (1 - p11, -p21)
    const cd a = z - p11, b = -p12, c = -p21, d = z - p22, det = a * d - b * c;
    const cd u1 = 1.0 - p11, u2 = -p21;
    h2 = (-c * u1 + a * u2) / det;
  }
  const double wc = g.controller_bandwidth_radps;
  const cd theta = kT * (wc + h2) / (z - 1.0 + wc * kT);
  return std::abs(1.0 - theta);
}

// the amplitude of e(k) = r - theta at w over the last 20 s (least squares on sin, cos)
double ErrorAmplitude(const AdrcGains& g) {
  ControlLimits free_limits{1e9, 1e9};
  AdrcController c(g, free_limits);
  const int steps = 6000;
  const auto tr = RunPlant(c, [](double t) { return kAmplitude * std::sin(kW * t); }, kT, steps);
  double ss = 0, cc = 0, sc = 0, es = 0, ec = 0;
  for (int k = steps - 2000; k < steps; ++k) {
    const double t = tr.time_s[k], s = std::sin(kW * t), co = std::cos(kW * t);
    const double e = tr.reference_rad[k] - tr.theta_rad[k];
    ss += s * s, cc += co * co, sc += s * co, es += e * s, ec += e * co;
  }
  const double det = ss * cc - sc * sc;
  return std::hypot((es * cc - ec * sc) / det, (ec * ss - es * sc) / det);
}

TEST(AdrcTest, TrackingDifferentiatorFollowsASinusoidAsItsTransferFunctionSays) {
  // tolerance 0.5 % of the predicted error: after 40 s the start transient has decayed
  // by e^{-w_c 40 s}, so the fit sees the steady sinusoid up to round-off
  AdrcGains with;  // defaults: w_c 20, w_o 80, w_td 80 rad/s
  const double predicted = ErrorGain(with) * kAmplitude;
  EXPECT_NEAR(ErrorAmplitude(with), predicted, 5e-3 * predicted);
  AdrcGains without = with;
  without.td_bandwidth_radps = 0.0;
  const double predicted_without = ErrorGain(without) * kAmplitude;
  EXPECT_NEAR(ErrorAmplitude(without), predicted_without, 5e-3 * predicted_without);
  // the type-1 law's error is about w / w_c of the wave; the feed-forward leaves 6 % of
  // that (the differentiator's lag, 2 w / w_td, and its one-sample delay, w T)
  EXPECT_NEAR(predicted_without / kAmplitude, kW / 20.0, 0.1 * kW / 20.0);
  EXPECT_LT(predicted, 0.1 * predicted_without);
}

}  // namespace
}  // namespace heavesim
