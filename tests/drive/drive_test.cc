// The whole drive: hover, speed-step response, limits, energy balance, Case 8's
// scheduled change, determinism. Physics step 1 ms unless a test says otherwise.
#include "drive/drive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace heavesim {
namespace {

constexpr double kG = 9.81;
constexpr double kPayloadKg = 1000.0;
constexpr double kHoverTensionN = kPayloadKg * kG;
constexpr double kDt = 1e-3;

double HoverCurrentFormula(const DriveParams& p) {
  // m g r / (G 1.5 p psi_f); negative in our sign convention (holding needs T_e < 0)
  return -kHoverTensionN * p.winch.drum_radius_m /
         (p.winch.gear_ratio * 1.5 * p.motor.pole_pairs * p.motor.psi_f_Wb);
}

TEST(DriveTest, PositiveSpeedPaysOutRope) {
  // oracle: the winch kinematics, rope rate = w_m r / G, paid out = theta_m r / G; exact
  Drive d{DriveParams{}};
  d.HoldLoad(kHoverTensionN);
  for (int k = 0; k < 200; ++k) d.Step(20.0, kHoverTensionN, kDt);
  const DriveOutput& o = d.output();
  EXPECT_GT(o.rope_rate_mps, 0.0);
  EXPECT_GT(o.rope_paid_out_m, 0.0);
  EXPECT_DOUBLE_EQ(o.rope_rate_mps, o.motor_speed_rad_s * 0.25 / 40.0);
  EXPECT_DOUBLE_EQ(o.rope_paid_out_m, o.drum_angle_rad * 0.25);
  EXPECT_DOUBLE_EQ(o.drum_angle_rad, o.motor_angle_rad / 40.0);
}

TEST(DriveTest, HoversFromRestWithTheFormulaCurrent) {
  // oracle: at standstill Formula 14 needs K_t i_q = -T_L, i.e. |i_q| = m g r /
  // (G 1.5 p psi_f) = 26.2 A. Tolerance 1 % (the brief's); the speed must settle to
  // zero (1e-6 rad/s after 3 s: the slowest closed-loop pole is ~100 rad/s) and the
  // load may sag only briefly while the integral builds (< 5 mm of rope).
  const DriveParams p;
  Drive d{p};
  double worst_sag = 0.0;
  for (int k = 0; k < 3000; ++k) {
    d.Step(0.0, kHoverTensionN, kDt);
    worst_sag = std::max(worst_sag, std::abs(d.output().rope_paid_out_m));
  }
  const DriveOutput& o = d.output();
  EXPECT_NEAR(o.motor_speed_rad_s, 0.0, 1e-6);
  EXPECT_NEAR(o.i_q_A / HoverCurrentFormula(p), 1.0, 0.01);
  EXPECT_NEAR(o.i_d_A, 0.0, 0.01);
  EXPECT_LT(worst_sag, 5e-3);
  EXPECT_EQ(o.current_limit_count, 0);
  EXPECT_EQ(o.voltage_limit_count, 0);
  RecordProperty("hover_i_q_A", std::to_string(o.i_q_A));
  RecordProperty("worst_sag_m", std::to_string(worst_sag));
}

TEST(DriveTest, HoversWithASubStepHundredTimesLOverR) {
  // oracle: the hover current formula again (1 %), now with one electrical sub-step per
  // control period of 100 L/R = 1.75 ms (current and speed loop at 571 Hz): the exact
  // electrical step and the discrete current-loop design keep it stable where any
  // explicit integrator of Formula 11 would need h < 2 L/R
  DriveParams p;
  p.current_loop.substeps_per_period = 1;
  p.current_loop.rate_Hz = p.motor.electrical.R_s_ohm / (100.0 * p.motor.electrical.L_q_H);
  p.current_loop.bandwidth_radps = 0.1 * 2.0 * kPi * p.current_loop.rate_Hz;
  p.speed_loop.rate_Hz = p.current_loop.rate_Hz;
  p.speed_loop.natural_frequency_radps = 2.0 * kPi * 5.0;
  Drive d{p};
  EXPECT_NEAR(d.substep_s(), 1.75e-3, 1e-12);
  for (int k = 0; k < 3000; ++k) d.Step(0.0, kHoverTensionN, kDt);
  EXPECT_NEAR(d.output().motor_speed_rad_s, 0.0, 1e-6);
  EXPECT_NEAR(d.output().i_q_A / HoverCurrentFormula(p), 1.0, 0.01);
}

TEST(DriveTest, HoldLoadIsASteadyState) {
  // oracle: HoldLoad sets the steady state of every loop; one second later nothing
  // has moved: speed < 1e-9 rad/s, current within 1e-9 relative
  const DriveParams p;
  Drive d{p};
  d.HoldLoad(kHoverTensionN);
  const double i_q0 = d.output().i_q_A;
  EXPECT_NEAR(i_q0, HoverCurrentFormula(p), 1e-12 * std::abs(i_q0));
  for (int k = 0; k < 1000; ++k) d.Step(0.0, kHoverTensionN, kDt);
  EXPECT_NEAR(d.output().motor_speed_rad_s, 0.0, 1e-9);
  EXPECT_NEAR(d.output().i_q_A, i_q0, 1e-9 * std::abs(i_q0));
}

TEST(DriveTest, SpeedStepMeetsItsBandwidthPrediction) {
  // oracle: the speed-loop design (speed_loop.h): with zeta = 1 the reference step
  // response is 1 - e^{-w_n t}(1 - w_n t): 90 % at 0.782 / w_n = 6.2 ms for
  // w_n = 2 pi 20 Hz, overshoot e^{-2} = 13.5 %. The design inertia is the shaft's
  // alone here (design_payload_kg = 0) because the tension is held constant, so the
  // payload's inertia does not reach the shaft. Tolerances: t90 within +-15 %; the
  // sampled speed loop (0.5 ms), its hold (~0.25 ms lag) and the 1 kHz current loop
  // (~0.16 ms) add ~0.4 ms = 7 %. Overshoot 13.5 % + 5 points for the same lags.
  // The step is small (2 rad/s) so the current stays far from its limit: a linear test.
  DriveParams p;
  p.speed_loop.design_payload_kg = 0.0;
  p.speed_loop.setpoint_weight = 1.0;       // the classic PI whose step response this is
  p.speed_loop.max_acceleration_mps2 = 0.0;  // and no ramp in front of it
  Drive d{p};
  d.HoldLoad(kHoverTensionN);
  const double step = 2.0, w_n = p.speed_loop.natural_frequency_radps;
  const double dt = 1e-4;
  double t90 = -1.0, peak = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    d.Step(step, kHoverTensionN, dt);
    const double w = d.output().motor_speed_rad_s;
    if (t90 < 0.0 && w >= 0.9 * step) t90 = k * dt;
    peak = std::max(peak, w);
  }
  const double predicted = 0.7815 / w_n;
  EXPECT_NEAR(t90 / predicted, 1.0, 0.15) << "t90 " << t90 << " s, predicted " << predicted;
  EXPECT_LT(peak / step - 1.0, 0.135 + 0.05);
  EXPECT_GT(peak / step - 1.0, 0.135 - 0.05);
  EXPECT_NEAR(d.output().motor_speed_rad_s, step, 1e-3 * step);  // settled after 0.2 s
  EXPECT_EQ(d.output().current_limit_count, 0);
  RecordProperty("t90_s", std::to_string(t90));
  RecordProperty("overshoot", std::to_string(peak / step - 1.0));
}

TEST(DriveTest, CurrentLimitIsEnforcedAndReported) {
  // oracle: the 50 A limit on i_q_ref; the measured current may exceed it only by the
  // current loop's tracking error while the back-EMF ramps (<1 %). Hoisting from hover
  // to -120 rad/s (0.75 m/s) saturates the speed PI; 120 rad/s keeps u inside the
  // circle (187 V + 4 * 50 = 387 V < 537 V) so only the current limit acts. No ramp:
  // it would keep the acceleration, and so the current, below the limit.
  DriveParams p;
  p.speed_loop.max_acceleration_mps2 = 0.0;
  Drive d{p};
  d.HoldLoad(kHoverTensionN);
  double worst_i = 0.0;
  bool seen_limited = false;
  for (int k = 0; k < 600; ++k) {
    d.Step(-120.0, kHoverTensionN, kDt);
    worst_i = std::max(worst_i, std::hypot(d.output().i_d_A, d.output().i_q_A));
    seen_limited = seen_limited || d.output().current_limited;
  }
  EXPECT_TRUE(seen_limited);
  EXPECT_GT(d.output().current_limit_count, 0);
  EXPECT_LE(worst_i, p.inverter.current_limit_A * 1.01);
  EXPECT_GT(worst_i, p.inverter.current_limit_A * 0.99);
  EXPECT_EQ(d.output().voltage_limit_count, 0);
  EXPECT_NEAR(d.output().motor_speed_rad_s, -120.0, 0.1);  // arrives after 0.6 s
  EXPECT_FALSE(d.output().current_limited);
}

TEST(DriveTest, VoltageLimitIsEnforcedAndReportedAndRecovers) {
  // oracle: |u| <= V_dc / sqrt(3) at every step (1e-9 V, round-off of the circle).
  // Hoisting the tonne at -250 rad/s (1.56 m/s) would need 390 V of back-EMF plus 105 V
  // of R i: the drive saturates, tops out below 250 rad/s, reports it, and, with both
  // anti-windups, comes back to standstill within 1 s of the reference returning to 0
  // (speed error under 0.5 rad/s). On a 750 V bus (433 V): the default 930 V bus reaches
  // 250 rad/s.
  DriveParams p;
  p.inverter.dc_bus_V = 750.0;
  Drive d{p};
  d.HoldLoad(kHoverTensionN);
  const double v_max = VoltageLimit(p);
  double worst_u = 0.0, worst_i = 0.0;
  for (int k = 0; k < 2000; ++k) {
    d.Step(-250.0, kHoverTensionN, kDt);
    worst_u = std::max(worst_u, std::hypot(d.output().u_d_V, d.output().u_q_V));
    worst_i = std::max(worst_i, std::hypot(d.output().i_d_A, d.output().i_q_A));
  }
  EXPECT_TRUE(d.output().voltage_limited);
  EXPECT_GT(d.output().voltage_limit_count, 0);
  EXPECT_GT(d.output().motor_speed_rad_s, -250.0 * 0.95);
  EXPECT_LT(d.output().motor_speed_rad_s, -150.0);  // it still hoists fast
  EXPECT_LE(worst_u, v_max + 1e-9);
  EXPECT_LE(worst_i, p.inverter.current_limit_A * 1.01);
  RecordProperty("top_speed_rad_s", std::to_string(d.output().motor_speed_rad_s));
  for (int k = 0; k < 1000; ++k) d.Step(0.0, kHoverTensionN, kDt);
  EXPECT_NEAR(d.output().motor_speed_rad_s, 0.0, 0.5);
  EXPECT_FALSE(d.output().voltage_limited);
}

TEST(DriveTest, EnergyBalancesOverAHoistingRun) {
  // oracle: conservation of energy, from Formulas 11-14:
  //   integral 1.5 u.i = integral 1.5 R |i|^2 + delta (1.5/2)(L_d i_d^2 + L_q i_q^2)
  //                      + delta J w^2 / 2 + integral b w^2 + rope work (-F * delta s)
  // The test integrates the powers itself from the outputs (trapezoid on i, with the
  // voltage held over each sub-step), at a 5 us sub-step (20 per PWM period) so the
  // 17.5 us current transients are resolved; the rope work is exact (constant F).
  // Tolerance 1 % of the electrical input (the brief's).
  DriveParams p;
  p.current_loop.substeps_per_period = 20;
  Drive d{p};
  d.HoldLoad(kHoverTensionN);
  const double h = d.substep_s(), r = p.motor.electrical.R_s_ohm;
  const double b = p.winch.viscous_friction_Nmsprad, j = d.shaft_inertia_kg_m2();
  auto magnetic = [&](const DriveOutput& o) {
    return 0.75 * (p.motor.electrical.L_d_H * o.i_d_A * o.i_d_A +
                   p.motor.electrical.L_q_H * o.i_q_A * o.i_q_A);
  };
  const DriveOutput start = d.output();
  DriveOutput prev = start;
  double e_el = 0.0, e_cu = 0.0, e_fric = 0.0;
  const int n = static_cast<int>(std::lround(0.4 / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double ref = -100.0 * std::min(t / 0.1, 1.0);  // ramp to 0.625 m/s hoisting
    const DriveOutput o = d.Step(ref, kHoverTensionN, h);
    // the voltage was held over the sub-step; the current moved from prev to o
    const double i_d_mean = 0.5 * (prev.i_d_A + o.i_d_A), i_q_mean = 0.5 * (prev.i_q_A + o.i_q_A);
    e_el += 1.5 * h * (o.u_d_V * i_d_mean + o.u_q_V * i_q_mean);
    const double i2_prev = prev.i_d_A * prev.i_d_A + prev.i_q_A * prev.i_q_A;
    const double i2 = o.i_d_A * o.i_d_A + o.i_q_A * o.i_q_A;
    e_cu += 1.5 * r * h * 0.5 * (i2_prev + i2);
    e_fric += b * h * 0.5 * (prev.motor_speed_rad_s * prev.motor_speed_rad_s +
                             o.motor_speed_rad_s * o.motor_speed_rad_s);
    prev = o;
  }
  const DriveOutput& end = d.output();
  const double e_kin = 0.5 * j * (end.motor_speed_rad_s * end.motor_speed_rad_s);
  const double e_mag = magnetic(end) - magnetic(start);
  const double e_rope = -kHoverTensionN * (end.rope_paid_out_m - start.rope_paid_out_m);
  const double out = e_cu + e_mag + e_kin + e_fric + e_rope;
  EXPECT_GT(e_rope, 0.0);  // it hoisted
  EXPECT_NEAR(out / e_el, 1.0, 0.01)
      << "el " << e_el << " cu " << e_cu << " kin " << e_kin << " rope " << e_rope;
  RecordProperty("energy_residual", std::to_string(out / e_el - 1.0));
}

// a heave-like rope-speed reference for Case 2 / Case 8: lowering at 0.2 m/s plus a
// 0.6 m/s swell at the wave's 0.830 rad/s; the tension follows the load's inertia
struct HeaveProfile {
  double Rope(double t) const { return 0.2 + 0.6 * std::sin(0.830 * t); }
  double RopeAccel(double t) const { return 0.6 * 0.830 * std::cos(0.830 * t); }
  double Tension(double t) const { return kPayloadKg * (kG - RopeAccel(t)); }
};

TEST(DriveTest, Case8ChangeHappensAtThirtySecondsAndLoopsStayStable) {
  // oracle: the schedule (R_s 4 -> 5 ohm, L 0.07 -> 0.08 mH at t = 30 s) seen in the
  // output exactly at 30 s; then a differential test against the same run before the
  // change. The jump in R drops i_q by 20 % until the integrals catch up, so the error
  // has a transient at 30 s: it must stay under 1 % of the 1 m/s motor speed
  // (1.6 rad/s). From 33 s on the worst error may not exceed 1.5x the worst of 24-30 s
  // (the current loop's pole moves from 0.53 to ~0.63 at the PWM rate: slower, stable).
  // No current limiting after the start-up (t >= 24 s).
  DriveParams p;
  p.schedule = {Case8MotorChange()};
  Drive d{p};
  const HeaveProfile wave;
  const double to_motor = MotorSpeedForRopeSpeed(p.winch, 1.0);
  d.HoldLoad(wave.Tension(0.0));  // at rest; the start-up transient is over long before 24 s
  double before = 0.0, after = 0.0, settled = 0.0;
  std::int64_t limited_at_24 = -1;
  for (int k = 0; k < 36000; ++k) {
    const double t = k * kDt;
    const double ref = to_motor * wave.Rope(t + kDt);
    const DriveOutput& o = d.Step(ref, wave.Tension(t), kDt);
    const double err = std::abs(ref - o.motor_speed_rad_s);
    if (k + 1 == 29999) {
      EXPECT_EQ(o.electrical.R_s_ohm, 4.0) << "t " << o.time_s;
    }
    if (k + 1 == 30000) {
      EXPECT_NEAR(o.time_s, 30.0, 1e-9);
      EXPECT_EQ(o.electrical.R_s_ohm, 5.0);
      EXPECT_EQ(o.electrical.L_d_H, 0.08e-3);
      EXPECT_EQ(o.electrical.L_q_H, 0.08e-3);
    }
    if (k == 24000) limited_at_24 = o.current_limit_count;
    if (t >= 24.0 && t < 30.0) before = std::max(before, err);
    if (t >= 30.0) after = std::max(after, err);
    if (t >= 33.0) settled = std::max(settled, err);
    ASSERT_TRUE(std::isfinite(o.motor_speed_rad_s));
  }
  EXPECT_LT(after, 0.01 * to_motor) << "after " << after;
  EXPECT_LT(settled, 1.5 * before + 1e-3) << "before " << before << " settled " << settled;
  EXPECT_EQ(d.output().current_limit_count, limited_at_24);
  RecordProperty("speed_error_before_rad_s", std::to_string(before));
  RecordProperty("speed_error_transient_rad_s", std::to_string(after));
  RecordProperty("speed_error_settled_rad_s", std::to_string(settled));
}

TEST(DriveTest, PayloadInertiaThroughTheRopeTensionStaysStable) {
  // oracle: a rigid rope coupled explicitly, as the simulation loop does it: the tension
  // of step k is m (g - a) with a the rope acceleration of step k-1. The added-mass
  // ratio m r^2 / (G^2 J) = 0.039 / 0.0525 = 0.74 < 1 keeps this explicit coupling
  // stable: the one-step-old inertial tension feeds back with gain -ratio, so near 1
  // it rings at half the step rate (a scratch run at 1300 kg, ratio 0.97, tracked 17x
  // worse). The lowering profile must be tracked to within 1 % of the 1 m/s motor
  // speed after the start-up second.
  const DriveParams p;
  Drive d{p};
  const HeaveProfile wave;
  const double to_motor = MotorSpeedForRopeSpeed(p.winch, 1.0);
  d.HoldLoad(kHoverTensionN);
  double last_rate = 0.0, accel = 0.0, worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * kDt;
    const double ref = to_motor * wave.Rope(t + kDt) * std::min(t, 1.0);
    const DriveOutput& o = d.Step(ref, kPayloadKg * (kG - accel), kDt);
    accel = (o.rope_rate_mps - last_rate) / kDt;
    last_rate = o.rope_rate_mps;
    if (t > 2.0) worst = std::max(worst, std::abs(ref - o.motor_speed_rad_s));
    ASSERT_TRUE(std::isfinite(o.motor_speed_rad_s));
  }
  EXPECT_LT(worst, 0.01 * to_motor);
  RecordProperty("worst_speed_error_rad_s", std::to_string(worst));
}

TEST(DriveTest, ClonedStateContinuesBitForBit) {
  // oracle: a differential test, the drive against itself: a copy of the state put into
  // a second drive (the predictor's use) continues with exactly the same bits, and the
  // step size does not matter when it covers the same sub-steps (70 us x 10 = 700 us)
  const DriveParams p;
  Drive a{p}, b{p};
  a.HoldLoad(kHoverTensionN);
  for (int k = 0; k < 250; ++k) a.Step(30.0 * std::sin(k * 0.01), kHoverTensionN, kDt);
  b.set_state(a.state());
  for (int k = 0; k < 10; ++k) a.Step(-10.0, kHoverTensionN, 70e-6);
  b.Step(-10.0, kHoverTensionN, 700e-6);
  EXPECT_EQ(a.output().time_s, b.output().time_s);
  EXPECT_EQ(a.output().motor_speed_rad_s, b.output().motor_speed_rad_s);
  EXPECT_EQ(a.output().motor_angle_rad, b.output().motor_angle_rad);
  EXPECT_EQ(a.output().i_q_A, b.output().i_q_A);
  EXPECT_EQ(a.output().u_q_V, b.output().u_q_V);
  EXPECT_EQ(a.state().speed_loop.integral_A, b.state().speed_loop.integral_A);
  EXPECT_NEAR(a.output().time_s, 0.2507, 1e-12);
}

TEST(DriveTest, PrecomputedStepFollowsTheScheduleAndRestoredStates) {
  // The precomputed sub-step keeps constants built for one set of R_s, L_d, L_q, so
  // they must be rebuilt when the schedule changes the motor and when a state with
  // other values is restored (a checkpoint taken after Case 8's change, resumed in a
  // drive that starts at the nominal values). Oracles: (1) the reference step on the
  // same run, across a change at 0.3 s; tolerance 1e-9 relative: both steps agree to
  // ~1e-15 per sub-step (pmsm_test.cc) and the closed loop is contracting; constants
  // left at 4 ohm fail it in the first millisecond after the change (tried by hand).
  // (2) the drive itself: a fresh drive given the state after the change continues
  // bit for bit, as ClonedStateContinuesBitForBit does without a change.
  DriveParams p;
  PmsmChange change = Case8MotorChange();
  change.at_s = 0.3;
  p.schedule = {change};
  DriveParams reference_params = p;
  reference_params.electrical_step = ElectricalStep::kClosedForm;
  Drive fast{p}, reference{reference_params};
  fast.HoldLoad(kHoverTensionN);
  reference.HoldLoad(kHoverTensionN);
  for (int k = 0; k < 600; ++k) {
    const double ref = 60.0 * std::sin(k * 0.01);
    const DriveOutput& f = fast.Step(ref, kHoverTensionN, kDt);
    const DriveOutput& r = reference.Step(ref, kHoverTensionN, kDt);
    ASSERT_EQ(f.electrical, r.electrical) << "t " << f.time_s;
    ASSERT_NEAR(f.i_q_A, r.i_q_A, 1e-9 * 50.0) << "t " << f.time_s;
    ASSERT_NEAR(f.i_d_A, r.i_d_A, 1e-9 * 50.0) << "t " << f.time_s;
    ASSERT_NEAR(f.motor_speed_rad_s, r.motor_speed_rad_s, 1e-9 * 60.0) << "t " << f.time_s;
  }
  ASSERT_EQ(fast.output().electrical.R_s_ohm, 5.0);  // the change was made

  Drive resumed{p};  // its constants are for the nominal 4 ohm
  resumed.set_state(fast.state());
  for (int k = 0; k < 100; ++k) {
    fast.Step(-20.0, kHoverTensionN, kDt);
    resumed.Step(-20.0, kHoverTensionN, kDt);
  }
  EXPECT_EQ(resumed.output().i_q_A, fast.output().i_q_A);
  EXPECT_EQ(resumed.output().i_d_A, fast.output().i_d_A);
  EXPECT_EQ(resumed.output().motor_speed_rad_s, fast.output().motor_speed_rad_s);
}

}  // namespace
}  // namespace heavesim
