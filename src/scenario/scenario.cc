#include "scenario/scenario.h"

namespace heavesim {

ControllerParams DefaultScenarioController(double period_s, double speed_max_mps,
                                           double increment_max_mps) {
  // the loader's steps for the control section (scenario_keys_control.cc), default drive
  const DriveParams drive;
  ControllerParams p = DefaultControllerParams(ControllerKind::kMptp, period_s,
                                               drive.speed_loop.natural_frequency_radps);
  p.limits = LimitsFromRope(speed_max_mps, increment_max_mps, drive.winch.drum_radius_m,
                            drive.winch.gear_ratio);
  return p;
}

ControlParams DefaultScenarioControl() {
  ControlParams c;
  c.controller = DefaultScenarioController(c.period_s, c.speed_max_mps, c.increment_max_mps);
  // the speed cap of the default drive holding the default payload, as the loader sets it
  const DriveParams drive;
  const DriveReach reach = ReachOfDrive(drive, PayloadParams{}.mass_kg * SeaParams{}.gravity_mps2);
  c.speed_cap_mps = reach.rope_speed_mps;
  const ControlLimits caps = LimitsFromRope(c.speed_cap_mps, c.acceleration_cap_mps2 * c.period_s,
                                            drive.winch.drum_radius_m, drive.winch.gear_ratio);
  c.controller.limits.speed_cap_rad_s = caps.speed_max_rad_s;
  // the mpc's model of the default drive, as the loader derives it (scenario_keys_control.cc)
  const SpeedLoopParams& sl = drive.speed_loop;
  c.controller.mpc.speed_loop_lag_s = 2.0 * sl.damping_ratio * (1.0 - sl.setpoint_weight) / sl.natural_frequency_radps;
  c.controller.mpc.ramp_rad_s2 = sl.max_acceleration_mps2 * drive.winch.gear_ratio / drive.winch.drum_radius_m;
  c.controller.limits.increment_cap_rad_s = caps.increment_max_rad_s;
  return c;
}

}  // namespace heavesim
