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

TEST(SpeedLoopTest, ClampsToTheCurrentLimitAndReportsIt) {
  // oracle: the clamp itself; exact. Then the integral: with back-calculation and the
  // bound it never exceeds the limit however long the error persists.
  const SpeedLoopGains g = DesignSpeedLoop(0.09, 2.34, 50.0, SpeedLoopParams{});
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
  const SpeedLoopGains g = DesignSpeedLoop(0.09, 2.34, 50.0, SpeedLoopParams{});
  SpeedLoopState s{1.5};
  const double e = 0.3 - 0.1;
  const SpeedLoopCommand c = UpdateSpeedLoop(g, 0.3, 0.1, &s);
  EXPECT_DOUBLE_EQ(c.i_q_ref_A, g.kp_A_s_rad * e + 1.5);
  EXPECT_DOUBLE_EQ(s.integral_A, 1.5 + g.ki_A_rad * g.period_s * e);
}

}  // namespace
}  // namespace heavesim
