// Step responses of the position loop on the ideal plant theta' = W (+ d), T = 10 ms,
// default parameters (w_c = 20 rad/s, Wmax = 1 rad/s, dWmax = 0.5 rad/s per step).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/position_controller.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::RunPlant;
using control_test::SettlingTime;
using control_test::Trace;

constexpr double kT = 0.01, kStepAt = 0.5;

Trace StepRun(ControllerKind kind, double step_rad, MptpForm form = MptpForm::kPaperDeviation,
              double disturbance = 0.0, int steps = 500, double adrc_td_radps = -1.0) {
  ControllerParams p = DefaultControllerParams(kind, kT, 100.0);
  p.mptp.form = form;
  if (adrc_td_radps >= 0.0) p.adrc.td_bandwidth_radps = adrc_td_radps;
  auto c = MakeController(p);
  return RunPlant(*c, [&](double t) { return t >= kStepAt - 1e-9 ? step_rad : 0.0; }, kT, steps,
                  disturbance);
}

double Peak(const Trace& tr) { return *std::max_element(tr.theta_rad.begin(), tr.theta_rad.end()); }

// oracle: the continuous loop (Kp s + Ki) / (s^2 + Kp s + Ki) = (20 s + 100) / (s + 10)^2,
// y = 1 - e^-10t + 10 t e^-10t: peak 1 + e^-2 (13.5 %) at 0.2 s, 2 % band from 0.53 s.
// tolerance: sampling at w_c T = 0.2 moves them by a few percent: overshoot 13.5 +- 1.5
// points, settling <= 0.6 s. A 0.02 rad step keeps W below both limits (linear regime).
TEST(StepResponse, PiMatchesTheContinuousLoop) {
  const Trace tr = StepRun(ControllerKind::kPi, 0.02);
  EXPECT_NEAR(100.0 * (Peak(tr) / 0.02 - 1.0), 100.0 * std::exp(-2.0), 1.5);
  EXPECT_LE(SettlingTime(tr, 0.02 * 0.02) - kStepAt, 0.6);
  EXPECT_NEAR(tr.theta_rad.back(), 0.02, 1e-12);  // no steady-state error
}

// oracle: with the ESO's model exact (f = 0), z_1 = theta_m at every step and the loop
// without the tracking differentiator is theta(k0 + j) = r (1 - (1 - w_c T)^j) exactly;
// tolerance 1e-12 of the step (rounding). (With it, the step's rate is fed forward too:
// tests/control/adrc_test.cc.)
TEST(StepResponse, AdrcIsTheDiscreteFirstOrderLoop) {
  const Trace tr = StepRun(ControllerKind::kAdrc, 0.02, MptpForm::kPaperDeviation, 0.0, 500, 0.0);
  const int k0 = static_cast<int>(std::lround(kStepAt / kT));
  for (int j = 0; j + k0 < static_cast<int>(tr.theta_rad.size()); ++j) {
    EXPECT_NEAR(tr.theta_rad[k0 + j], 0.02 * (1.0 - std::pow(1.0 - 20.0 * kT, j)), 1e-14) << j;
  }
  // (1 - 0.2)^j < 0.02 from j = 18
  EXPECT_NEAR(SettlingTime(tr, 0.02 * 0.02) - kStepAt, 0.18, 1e-9);
}

// oracle: the Nc = 1 regulation pole is ~ 1 - 3 / ((2 Np + 1)(1 + 0.1)), a time constant
// of 15 T (README.md), so the 2 % band is reached within 4 time constants, 0.6 s; no
// overshoot (one real dominant pole);
// the hold form starts when the step enters the preview (Np T = 0.2 s early), not before
// (exact: 1e-12 rad; PSO scatters its moves ~1e-7 rad/s around the optimum dW = 0, where
// a relative cost tolerance means nothing as J* = 0: 1e-6 rad)
TEST(StepResponse, MptpSettlesWithinFourTimeConstants) {
  for (ControllerKind kind : {ControllerKind::kMptp, ControllerKind::kPsoMptp}) {
    for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
      const Trace tr = StepRun(kind, 0.02, form);
      SCOPED_TRACE(std::string(ControllerKindName(kind)) + " form " + std::to_string(int(form)));
      const double still = kind == ControllerKind::kMptp ? 1e-12 : 1e-6;
      EXPECT_LE(SettlingTime(tr, 0.02 * 0.02) - kStepAt, 0.6);
      EXPECT_LE(Peak(tr), 0.02 + still);
      EXPECT_NEAR(tr.theta_rad.back(), 0.02, still);
      for (size_t k = 0; k < tr.time_s.size(); ++k) {
        if (tr.time_s[k] <= kStepAt - 20 * kT + 1e-9) {
          EXPECT_NEAR(tr.theta_rad[k], 0.0, still);
        }
      }
    }
  }
}

// a 1 rad step needs at least 1 s at Wmax = 1 rad/s. oracle for the anti-windup: a PI
// written here without it (same gains, same limits) overshoots by more than 20 %; the
// conditional integration keeps the overshoot under 2 % and settles within 0.3 s of the
// saturated minimum time. MPTP likewise (it has no integrator to wind up).
TEST(StepResponse, LargeStepSaturatesWithoutWindup) {
  for (ControllerKind kind : {ControllerKind::kPi, ControllerKind::kAdrc, ControllerKind::kMptp,
                              ControllerKind::kPsoMptp}) {
    const Trace tr = StepRun(kind, 1.0);
    SCOPED_TRACE(ControllerKindName(kind));
    EXPECT_LE(Peak(tr), 1.02);
    EXPECT_LE(SettlingTime(tr, 0.02) - kStepAt, 1.3);
  }
  // the same PI with an integrator that always integrates
  double theta = 0.0, integral = 0.0, w_prev = 0.0, peak = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double e = (k * kT >= kStepAt - 1e-9 ? 1.0 : 0.0) - theta;
    integral += kT * e;
    double w = std::clamp(20.0 * e + 100.0 * integral, w_prev - 0.5, w_prev + 0.5);
    w = std::clamp(w, -1.0, 1.0);
    theta += kT * w;
    w_prev = w;
    peak = std::max(peak, theta);
  }
  EXPECT_GT(peak, 1.2);
}

// a constant speed error d of the speed loop (theta' = W + d). oracle: PI and ADRC
// integrate it away (error -> 0, tolerance 1e-9 rad after 10 s); the paper's MPTP has no
// integral action and holds the analytic offset theta_m - theta_r = T d (2 Np + 1) / 3,
// where sum_i i (e + i T W) = 0 with W = -d (tolerance 1e-9 relative)
TEST(StepResponse, ConstantDisturbance) {
  const double d = 0.05;
  for (ControllerKind kind : {ControllerKind::kPi, ControllerKind::kAdrc}) {
    const Trace tr = StepRun(kind, 0.02, MptpForm::kPaperDeviation, d, 1000);
    EXPECT_NEAR(tr.reference_rad.back() - tr.theta_rad.back(), 0.0, 1e-9) << ControllerKindName(kind);
  }
  for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
    const Trace tr = StepRun(ControllerKind::kMptp, 0.02, form, d, 1000);
    const double offset = kT * d * (2 * 20 + 1) / 3.0;
    EXPECT_NEAR(tr.theta_rad.back() - tr.reference_rad.back(), offset, 1e-9 * offset);
  }
}

}  // namespace
}  // namespace heavesim
