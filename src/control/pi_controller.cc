#include "control/pi_controller.h"

#include <chrono>

namespace heavesim {

PiController::PiController(const PiGains& gains, const ControlLimits& limits)
    : gains_(gains), limits_(limits) {}

void PiController::Reset() {
  integral_ = 0.0;
  memory_ = CommandMemory{};
}

PositionControlOutput PiController::Step(const PositionControlInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!InputIsValid(in)) return memory_.Hold();
  memory_.Start(in, limits_);

  // Formula (17) and the PI law with the integrator advanced tentatively
  const double e = in.reference_rad[0] - in.motor_angle_rad;
  const double advanced = integral_ + in.period_s * e;
  const double unlimited = gains_.kp_1ps * e + gains_.ki_1ps2 * advanced;
  const double w = LimitCommand(unlimited, memory_.previous_command_rad_s, limits_);

  // conditional integration: keep I only if the limit is active and e pushes into it
  const double excess = unlimited - w;
  const bool winding = (excess > 0.0 && e > 0.0) || (excess < 0.0 && e < 0.0);
  if (!winding) integral_ = advanced;

  SolveInfo info;
  info.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return memory_.Commit(w, in, info);
}

}  // namespace heavesim
