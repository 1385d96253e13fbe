// The control block's parameters as a scenario gives them (scenarios/README.md,
// `control`): which winch runs, the position loop's period and Formula (37)'s limits in
// rope units, and the position controller's own parameters in motor units. Plain
// structs: the scenario loader fills them (converting the limits with the drive's drum
// and gearbox), the winch reads them.
#pragma once

#include <limits>
#include <string>

#include "control/position_controller.h"

namespace heavesim {

enum class WinchMode {
  kPassive,  // no drive: the winch follows rope.speed_mps kinematically (issue-2 runs)
  kBuiltin,  // HeaveSim's drive + position controller, control.controller
  kPlugin,   // a user's shared library, control.plugin
};

struct ControlParams {
  WinchMode mode = WinchMode::kPassive;  // `control.controller: none` is passive
  std::string plugin_path;                // absolute after loading
  double period_s = 0.01;                 // T, the position loop's period
  LimitMode limit_mode = LimitMode::kAbsolute;  // control.limits: on W or on W~ = W - W_r
  double speed_max_mps = 1.0;             // Formula (37): |W| (or |W~|) <= 1 m/s of rope
  // |dW| (or |dW~|) <= 0.5 m/s per control period; control.acceleration_max_mps2 gives
  // it as an acceleration a, and then this is a T (the paper's 0.5 m/s per 10 ms is 50 m/s^2)
  double increment_max_mps = 0.5;
  // caps on W and dW / T in both modes: by default the drive's reach in speed (DriveReach:
  // the hoisting speed at the voltage limit), which the loader fills from the drive and
  // the payload, and none in acceleration (the speed loop's ramp limits it)
  double speed_cap_mps = std::numeric_limits<double>::infinity();
  double acceleration_cap_mps2 = std::numeric_limits<double>::infinity();
  // gains etc.: DefaultControllerParams(kind, period_s, speed-loop bandwidth), then the
  // keys the scenario gives; limits converted to motor units with the drive's r and G.
  // The limits need the drive, so a Scenario starts from DefaultScenarioControl()
  // (src/scenario/scenario.h); on its own this is the control block's ControllerParams{}.
  ControllerParams controller;

  bool operator==(const ControlParams&) const = default;
};

}  // namespace heavesim
