#include "control/adrc_controller.h"

#include <chrono>
#include <cmath>

namespace heavesim {

AdrcController::AdrcController(const AdrcGains& gains, const ControlLimits& limits)
    : gains_(gains), limits_(limits) {}

void AdrcController::Reset() {
  z1_ = z2_ = 0.0;
  v1_ = v2_ = 0.0;
  memory_ = CommandMemory{};
}

PositionControlOutput AdrcController::Step(const PositionControlInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!InputIsValid(in)) return memory_.Hold();
  const double y = in.motor_angle_rad, t = in.period_s;
  if (!memory_.started) {
    // start the observer on the measurement with no disturbance yet
    z1_ = y;
    z2_ = 0.0;
    v1_ = in.reference_rad[0];
    v2_ = 0.0;
  }
  memory_.Start(in, limits_);

  // correct with theta_m(k): both error poles at beta (current-estimator ESO)
  const double beta = std::exp(-gains_.observer_bandwidth_radps * t);
  const double l1 = 1.0 - beta * beta, l2 = (1.0 - beta) * (1.0 - beta) / t;
  const double innovation = y - z1_;
  const double z1 = z1_ + l1 * innovation;
  const double z2 = z2_ + l2 * innovation;

  // the control law cancels f and places the pole at w_c
  const double r = in.reference_rad[0];
  const double feed_forward = gains_.td_bandwidth_radps > 0.0 ? v2_ : 0.0;
  const double unlimited = (gains_.controller_bandwidth_radps * (r - z1) + feed_forward - z2) / gains_.b0;
  const double w = LimitCommand(unlimited, memory_.previous_command_rad_s, limits_);

  // predict with the W actually sent, so saturation does not corrupt the estimate
  z1_ = z1 + t * z2 + t * gains_.b0 * w;
  z2_ = z2;
  // the tracking differentiator's exact step toward the held theta_r(k)
  if (gains_.td_bandwidth_radps > 0.0) {
    const double wt = gains_.td_bandwidth_radps * t, decay = std::exp(-wt);
    const double d1 = v1_ - r, d2 = v2_;
    v1_ = r + decay * ((1.0 + wt) * d1 + t * d2);
    v2_ = decay * (-gains_.td_bandwidth_radps * wt * d1 + (1.0 - wt) * d2);
  }

  SolveInfo info;
  info.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return memory_.Commit(w, in, info);
}

}  // namespace heavesim
