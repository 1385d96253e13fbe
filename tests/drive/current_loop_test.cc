// The current loop's design rule, voltage circle and anti-windup, on the exact motor
// model with the rotor locked (w_e = 0: the d and q axes decouple exactly).
#include "drive/current_loop.h"

#include <gtest/gtest.h>

#include <cmath>

#include "drive/drive_params.h"

namespace heavesim {
namespace {

// runs the loop against the exact plant for `periods` PWM periods; returns i_q
struct LockedRotorRig {
  PmsmParams motor = DriveParams{}.motor;
  CurrentLoopParams params;
  CurrentLoopGains gains;
  CurrentLoopState loop;
  PmsmState plant;
  double v_max = 750.0 / std::sqrt(3.0);
  bool limited = false;
  LockedRotorRig() { gains = DesignCurrentLoop(motor, params); }
  void Run(double i_q_ref, int periods) {
    const ShaftLoad locked{1e30, 0.0, 0.0};
    const double h = gains.period_s / params.substeps_per_period;
    for (int k = 0; k < periods; ++k) {
      const CurrentLoopCommand c =
          UpdateCurrentLoop(gains, 0.0, i_q_ref, plant.i_d_A, plant.i_q_A, 0.0, v_max, &loop);
      limited = c.voltage_limited;
      for (int n = 0; n < params.substeps_per_period; ++n)
        PmsmSubStep(motor, motor.electrical, locked, c.u_d_V, c.u_q_V, h, &plant);
    }
  }
};

TEST(CurrentLoopTest, GainsTendToTheContinuousRuleForFastSampling) {
  // oracle: as T << L/R the exact discrete design tends to Kp = w_c L, Ki = w_c R (the
  // internal-model / technical-optimum rule). At T = (L/R) / 1e4 the difference is
  // O(R T / L) = 1e-4; tolerance 1e-3 relative.
  const PmsmParams m = DriveParams{}.motor;
  CurrentLoopParams p;
  p.rate_Hz = 1e4 * m.electrical.R_s_ohm / m.electrical.L_q_H;
  const CurrentLoopGains g = DesignCurrentLoop(m, p);
  const double w_c = p.bandwidth_radps;
  EXPECT_NEAR(g.kp_q_V_A / (w_c * m.electrical.L_q_H), 1.0, 1e-3);
  EXPECT_NEAR(g.kit_q_V_A / g.period_s / (w_c * m.electrical.R_s_ohm), 1.0, 1e-3);
}

TEST(CurrentLoopTest, DefaultGainsAtTheDefaultRate) {
  // oracle: the numbers in current_loop.h, by hand: a = e^{-5.714} = 0.00330,
  // z_c = e^{-0.6283} = 0.5335, Kp = (1 - z_c) R / (1 - a) = 1.872 V/A; 1e-3 relative
  const CurrentLoopGains g = DesignCurrentLoop(DriveParams{}.motor, CurrentLoopParams{});
  EXPECT_NEAR(g.kp_q_V_A, 1.872, 1.872e-3);
  EXPECT_NEAR(g.kit_q_V_A, 1.872 * (1.0 - 0.00330), 1.872e-3);
  EXPECT_DOUBLE_EQ(g.kp_d_V_A, g.kp_q_V_A);
}

TEST(CurrentLoopTest, StepResponseHasTheDesignedDiscretePole) {
  // oracle: with the PI zero on the plant pole the loop is first order at the PWM
  // instants, i[k] = i_ref (1 - z_c^k), z_c = e^{-w_c T}. Exact up to round-off:
  // tolerance 1e-9 of the step.
  LockedRotorRig rig;
  const double z_c = std::exp(-rig.params.bandwidth_radps * rig.gains.period_s);
  for (int k = 1; k <= 30; ++k) {
    rig.Run(10.0, 1);
    EXPECT_NEAR(rig.plant.i_q_A, 10.0 * (1.0 - std::pow(z_c, k)), 1e-9 * 10.0) << "period " << k;
    EXPECT_NEAR(rig.plant.i_d_A, 0.0, 1e-12);
  }
}

TEST(CurrentLoopTest, VoltageCircleKeepsDAxisFirst) {
  // oracle: geometry of the circle; exact
  const double v = 433.0;
  double d = 500.0, q = 0.0;
  LimitVoltage(v, &d, &q);
  EXPECT_DOUBLE_EQ(d, v);
  EXPECT_DOUBLE_EQ(q, 0.0);
  d = 10.0, q = -500.0;
  LimitVoltage(v, &d, &q);
  EXPECT_DOUBLE_EQ(d, 10.0);
  EXPECT_DOUBLE_EQ(q, -std::sqrt(v * v - 100.0));
  d = 3.0, q = 4.0;  // inside: untouched
  LimitVoltage(v, &d, &q);
  EXPECT_DOUBLE_EQ(d, 3.0);
  EXPECT_DOUBLE_EQ(q, 4.0);
}

TEST(CurrentLoopTest, BackCalculationStopsWindupUnderVoltageLimit) {
  // oracle: a 1000 A reference at standstill needs 4000 V; the circle caps u at
  // V_max = 433 V so i_q settles at V_max / R = 108 A (1e-6 relative). With
  // back-calculation the integral stays at the limit instead of growing by KiT e per
  // period (here it would pass 1e5 V after 100 periods), so when the reference drops
  // to zero the current is back under 1 A within 10 periods (unsaturated pole
  // z_c^10 = 2e-3 of 108 A = 0.2 A).
  LockedRotorRig rig;
  rig.Run(1000.0, 100);
  EXPECT_TRUE(rig.limited);
  EXPECT_NEAR(rig.plant.i_q_A, rig.v_max / 4.0, 1e-6 * rig.v_max / 4.0);
  EXPECT_LE(std::abs(rig.loop.integral_q_V), rig.v_max * 1.01);
  rig.Run(0.0, 10);
  EXPECT_FALSE(rig.limited);
  EXPECT_LT(std::abs(rig.plant.i_q_A), 1.0);
}

}  // namespace
}  // namespace heavesim
