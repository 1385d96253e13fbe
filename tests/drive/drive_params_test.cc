// The default design's sizing claims (drive_params.h, README.md) and the validation
// messages at the edge.
#include "drive/drive_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/field_error.h"

namespace heavesim {
namespace {

constexpr double kG = 9.81;

TEST(DriveParamsTest, DefaultDesignCarriesTheTonneAtOneMetrePerSecond) {
  // oracle: the hand calculation in drive_params.h; numbers to 0.2 % (they are rounded
  // there to three or four digits)
  const DriveSizing s = SizeDrive(DriveParams{}, 1000.0, 1.0, 2.0, kG);
  EXPECT_NEAR(s.torque_constant_Nm_A, 2.34, 1e-12);
  EXPECT_NEAR(s.shaft_inertia_kg_m2, 0.0525, 1e-12);
  EXPECT_NEAR(s.voltage_limit_V, 537.0, 0.2);
  EXPECT_NEAR(s.motor_speed_rad_s, 160.0, 1e-9);
  EXPECT_NEAR(s.back_emf_V, 249.6, 1e-9);
  EXPECT_NEAR(s.hover_torque_Nm, 61.3125, 1e-9);
  EXPECT_NEAR(s.hover_current_A, 26.20, 0.01);
  EXPECT_NEAR(s.hoist_voltage_V, 354.4, 0.3);
  EXPECT_NEAR(s.rope_power_W, 9810.0, 1e-9);
  EXPECT_NEAR(s.hoist_copper_loss_W, 4119.0, 8.0);
  EXPECT_NEAR(s.hoist_power_W, s.rope_power_W + s.hoist_copper_loss_W, 1e-6);
  EXPECT_NEAR(s.peak_current_A, 38.7, 0.08);
  EXPECT_NEAR(s.peak_voltage_V, 404.4, 0.8);

  // the claims themselves: hover well inside the current limit, every operating point
  // inside the voltage limit
  const DriveParams p;
  EXPECT_LT(s.hover_current_A, 0.6 * p.inverter.current_limit_A);
  EXPECT_LT(s.peak_current_A, 0.8 * p.inverter.current_limit_A);
  EXPECT_LT(s.hoist_voltage_V, 0.85 * s.voltage_limit_V);
  EXPECT_LT(s.peak_voltage_V, 0.95 * s.voltage_limit_V);
}

TEST(DriveParamsTest, ReachIsTheVoltageLimitedHoistAndTheCurrentLimitedAcceleration) {
  // oracle: the steady Formula 11 with i_d = 0 solved for the electrical speed in closed
  // form, (psi^2 + L^2 i^2) w_e^2 + 2 R i psi w_e + R^2 i^2 - U^2 = 0 (hoisting root, w_e
  // and i both < 0), against the drive's bisection; 1e-9 relative (100 halvings)
  const DriveParams p;
  const DriveReach reach = ReachOfDrive(p, 1000.0 * kG);
  const double i = -reach.hover_current_A, psi = p.motor.psi_f_Wb, r = p.motor.electrical.R_s_ohm;
  const double l = p.motor.electrical.L_q_H, u = VoltageLimit(p);
  const double a = psi * psi + l * l * i * i, b = 2.0 * r * i * psi, c = r * r * i * i - u * u;
  const double w_e = (-b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  const double rope_speed = std::abs(w_e) / p.motor.pole_pairs * p.winch.drum_radius_m / p.winch.gear_ratio;
  EXPECT_NEAR(reach.rope_speed_mps, rope_speed, 1e-9 * rope_speed);
  EXPECT_NEAR(reach.hover_current_A, 26.20, 0.01);  // as SizeDrive above

  // (K_t I_max - T_L) / J as rope acceleration: (2.34 x 50 - 61.31) / 0.0525 / 160 =
  // 6.63 m/s^2, above the 5 m/s^2 ramp, which therefore is the reach
  EXPECT_TRUE(reach.ramp_binds);
  EXPECT_DOUBLE_EQ(reach.rope_acceleration_mps2, p.speed_loop.max_acceleration_mps2);
  DriveParams no_ramp = p;
  no_ramp.speed_loop.max_acceleration_mps2 = 0.0;
  const DriveReach by_current = ReachOfDrive(no_ramp, 1000.0 * kG);
  EXPECT_FALSE(by_current.ramp_binds);
  EXPECT_NEAR(by_current.rope_acceleration_mps2, (2.34 * 50.0 - 61.3125) / 0.0525 / 160.0, 1e-9);

  // a load the drive cannot lift at any speed: no reach
  EXPECT_EQ(ReachOfDrive(p, 1e6 * kG).rope_speed_mps, 0.0);
}

std::string ErrorOf(const DriveParams& p) {
  try {
    ValidateDriveParams(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DriveParamsTest, ValidationThrowsAStructuredFieldError) {
  // the loader maps field_path to a key: no text to split
  DriveParams p;
  p.speed_loop.rate_Hz = 3000.0;
  try {
    ValidateDriveParams(p);
    ADD_FAILURE() << "no error";
  } catch (const FieldErrorException& e) {
    EXPECT_EQ(e.error().field_path, "drive.speed_loop.rate_Hz");
    EXPECT_EQ(e.error().message, "must be current_loop.rate_Hz / an integer >= 1, got 3000");
    EXPECT_EQ(std::string(e.what()), e.error().What());
  }
}

TEST(DriveParamsTest, ValidationNamesTheFieldAndTheValue) {
  // oracle: the message format of docs/design.md, Validation at the edge
  EXPECT_EQ(ErrorOf(DriveParams{}), "");
  DriveParams p;
  p.motor.electrical.R_s_ohm = -1.0;
  EXPECT_EQ(ErrorOf(p), "drive.motor.electrical.R_s_ohm: must be > 0 and finite, got -1");
  p = DriveParams{};
  p.speed_loop.rate_Hz = 3000.0;
  EXPECT_NE(ErrorOf(p).find("speed_loop.rate_Hz"), std::string::npos);
  p = DriveParams{};
  p.schedule = {Case8MotorChange(), Case8MotorChange()};
  p.schedule[1].at_s = 10.0;
  EXPECT_EQ(ErrorOf(p), "drive.schedule[1].at_s: must be >= the previous change's at_s, got 10");
  p.schedule[1].at_s = 40.0;
  p.schedule[1].L_q_H = 0.0;
  EXPECT_EQ(ErrorOf(p), "drive.schedule[1].L_q_H: must be > 0 and finite, got 0");
}

}  // namespace
}  // namespace heavesim
