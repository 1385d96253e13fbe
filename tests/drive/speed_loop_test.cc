// The speed loop's pole-placement rule, current clamp and anti-windup.
#include "drive/speed_loop.h"

#include <gtest/gtest.h>

#include <cmath>

namespace heavesim {
namespace {

TEST(SpeedLoopTest, GainsPlaceTheClosedLoopPoles) {
  // oracle: the characteristic polynomial J s^2 + K_t Kp s + K_t Ki must equal
  // J (s^2 + 2 zeta w_n s + w_n^2); exact up to round-off
  SpeedLoopParams p;
  p.natural_frequency_radps = 100.0;
  p.damping_ratio = 0.8;
  const double j = 0.09, kt = 2.34;
  const SpeedLoopGains g = DesignSpeedLoop(j, kt, 50.0, p);
  EXPECT_DOUBLE_EQ(kt * g.kp_A_s_rad / j, 2.0 * 0.8 * 100.0);
  EXPECT_DOUBLE_EQ(kt * g.ki_A_rad / j, 100.0 * 100.0);
  EXPECT_DOUBLE_EQ(g.period_s, 1.0 / p.rate_Hz);
}

// the classic PI (no set-point weight): what the unit tests below check by hand
SpeedLoopParams ClassicPi() {
  SpeedLoopParams p;
  p.setpoint_weight = 1.0;
  return p;
}

TEST(SpeedLoopTest, ClampsToTheCurrentLimitAndReportsIt) {
  // oracle: the clamp itself; exact. Then the integral: with back-calculation and the
  // bound it never exceeds the limit however long the error persists.
  const SpeedLoopGains g = DesignSpeedLoop(0.09, 2.34, 50.0, ClassicPi());
  SpeedLoopState s;
  SpeedLoopCommand c{};
  for (int k = 0; k < 10000; ++k) c = UpdateSpeedLoop(g, 1000.0, 0.0, &s);
  EXPECT_DOUBLE_EQ(c.i_q_ref_A, 50.0);
  EXPECT_TRUE(c.current_limited);
  EXPECT_LE(std::abs(s.integral_A), 50.0);
  c = UpdateSpeedLoop(g, 0.0, 0.0, &s);  // error gone: output is the integral alone
  EXPECT_FALSE(c.current_limited);
  EXPECT_DOUBLE_EQ(c.i_q_ref_A, s.integral_A);
  c = UpdateSpeedLoop(g, -1000.0, 0.0, &s);
  EXPECT_DOUBLE_EQ(c.i_q_ref_A, -50.0);
}

TEST(SpeedLoopTest, UnsaturatedOutputIsProportionalPlusIntegral) {
  // oracle: one update by hand, u = Kp e + x then x += Ki T e; exact
  const SpeedLoopGains g = DesignSpeedLoop(0.09, 2.34, 50.0, ClassicPi());
  SpeedLoopState s{1.5};
  const double e = 0.3 - 0.1;
  const SpeedLoopCommand c = UpdateSpeedLoop(g, 0.3, 0.1, &s);
  EXPECT_DOUBLE_EQ(c.i_q_ref_A, g.kp_A_s_rad * e + 1.5);
  EXPECT_DOUBLE_EQ(s.integral_A, 1.5 + g.ki_A_rad * g.period_s * e);
}

TEST(SpeedLoopTest, TensionFeedForwardAddsTheHoldingCurrent) {
  // oracle: i_ff = -T_L / K_t on top of the same PI; exact up to round-off
  SpeedLoopParams p = ClassicPi();
  const SpeedLoopGains with = DesignSpeedLoop(0.09, 2.34, 50.0, p);
  p.tension_feedforward = false;
  const SpeedLoopGains without = DesignSpeedLoop(0.09, 2.34, 50.0, p);
  SpeedLoopState a{1.5}, b{1.5};
  const double load_torque = 61.3;
  const double i_with = UpdateSpeedLoop(with, 0.3, 0.1, &a, load_torque).i_q_ref_A;
  const double i_without = UpdateSpeedLoop(without, 0.3, 0.1, &b, load_torque).i_q_ref_A;
  EXPECT_NEAR(i_with - i_without, -load_torque / 2.34, 1e-12);
  EXPECT_DOUBLE_EQ(a.integral_A, b.integral_A);  // the integral does not see it
}

TEST(SpeedLoopTest, RampLimitsTheReferenceChangePerUpdate) {
  // oracle: the ramp moves the reference by at most a_max T per update, then holds it
  SpeedLoopGains g = DesignSpeedLoop(0.09, 2.34, 1e6, ClassicPi());
  g.max_acceleration_rad_s2 = 800.0;
  SpeedLoopState s;
  for (int k = 1; k <= 10; ++k) {
    UpdateSpeedLoop(g, 100.0, 0.0, &s);
    EXPECT_NEAR(s.ramped_reference_rad_s, 800.0 * g.period_s * k, 1e-12) << k;
  }
  for (int k = 0; k < 1000; ++k) UpdateSpeedLoop(g, 100.0, 0.0, &s);
  EXPECT_DOUBLE_EQ(s.ramped_reference_rad_s, 100.0);
}

TEST(SpeedLoopTest, SetPointWeightGivesAFirstOrderResponse) {
  // oracle: with zeta = 1 and b = 1 / (2 zeta) the prefilter's zero cancels one of the
  // double poles of J s^2 + K_t Kp s + K_t Ki: the speed follows a reference step as
  // 1 - e^{-w_n t}, with no overshoot. The plant K_t / (J s) is integrated exactly per
  // update with the held current. Tolerance 3 % of the step: the sampled loop (0.5 ms
  // hold, w_n T = 0.063) delays the response by about one period, which is at most
  // w_n T / e = 2.3 % of the step.
  SpeedLoopParams p;  // defaults: zeta = 1, b = 0.5
  ASSERT_DOUBLE_EQ(p.setpoint_weight, 0.5 / p.damping_ratio);
  const double j = 0.09, kt = 2.34, step = 10.0;
  const SpeedLoopGains g = DesignSpeedLoop(j, kt, 1e6, p);
  SpeedLoopState s;
  double w = 0.0, peak = 0.0, worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double i = UpdateSpeedLoop(g, step, w, &s).i_q_ref_A;
    w += kt * i / j * g.period_s;
    const double t = (k + 1) * g.period_s;
    worst = std::max(worst, std::abs(w - step * (1.0 - std::exp(-p.natural_frequency_radps * t))));
    peak = std::max(peak, w);
  }
  EXPECT_LT(worst, 0.03 * step);
  EXPECT_LT(peak, step * (1.0 + 1e-3));
}

}  // namespace
}  // namespace heavesim
