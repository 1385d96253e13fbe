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
  return c;
}

}  // namespace heavesim
