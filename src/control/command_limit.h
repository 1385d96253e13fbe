// What every controller does last: hold W inside the bounds every command meets
// (ControlLimits::speed_bound, increment_bound), exactly as a caller checks them in
// floating point, and remember W(k-1) for the next call.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/position_controller.h"

namespace heavesim {

/// The command nearest `candidate` with |W| <= Wmax and |W - previous| <= dWmax (the
/// bounds of ControlLimits), both
/// true as computed in double (previous + dWmax may round one ulp past the bound, so
/// the result is stepped inward ulp by ulp). Needs |previous| <= Wmax, which holds
/// because previous is this function's own last result.
inline double LimitCommand(double candidate, double previous, const ControlLimits& lim) {
  const double wmax = lim.speed_bound(), dwmax = lim.increment_bound();
  if (!std::isfinite(candidate)) candidate = previous;
  double w = std::clamp(candidate, previous - dwmax, previous + dwmax);
  w = std::clamp(w, -wmax, wmax);
  for (int i = 0; i < 8 && w - previous > dwmax; ++i) w = std::nextafter(w, -wmax);
  for (int i = 0; i < 8 && w - previous < -dwmax; ++i) w = std::nextafter(w, wmax);
  return w;
}

/// True if the input can be used: finite values, T > 0, c in (0, 1], a reference.
inline bool InputIsValid(const PositionControlInput& in) {
  return std::isfinite(in.period_s) && in.period_s > 0.0 && std::isfinite(in.motor_angle_rad) &&
         std::isfinite(in.motor_speed_rad_s) && in.projection > 0.0 && in.projection <= 1.0 &&
         in.reference_rad != nullptr && in.reference_count >= 1 &&
         std::isfinite(in.reference_rad[0]);
}

/// W(k-1) and W_r(k-1), shared by all the controllers. The first call after a
/// reset starts from the measured motor speed (clipped to the speed bound), so switching
/// a controller in on a moving drum does not jump; W_r(k-1) is unknown until then.
/// While the drive reports saturation W(k-1) is the measured speed again: the command
/// the drive did not reach would wind the controller up (a QP that believes the drum
/// runs at 6.5 m/s when it runs at 1.25 m/s).
struct CommandMemory {
  bool started = false;
  double previous_command_rad_s = 0.0;
  // theta_r(k) - theta_r(k-1) as the last preview predicted it, reference_rad[1] -
  // reference_rad[0] (NaN until then): W_r(k-1) of the last step's own model, not the
  // difference of two measurements, which would carry the noise of both divided by T
  double previous_reference_step_rad = std::numeric_limits<double>::quiet_NaN();

  // field by field: the struct's bytes would carry its padding, which is not state and
  // would make one run's checkpoints differ from another's
  void Save(StateWriter& out) const {
    out.Put(started);
    out.Put(previous_command_rad_s);
    out.Put(previous_reference_step_rad);
  }
  void Load(StateReader& in) {
    const bool was_started = in.Get<bool>();
    const double command = in.Get<double>(), reference_step = in.Get<double>();
    // a command is finite; the reference step is NaN until a preview has been seen
    if (!std::isfinite(command) || std::isinf(reference_step))
      throw StateError("checkpoint state: a controller's last command or reference step is not finite");
    started = was_started;
    previous_command_rad_s = command;
    previous_reference_step_rad = reference_step;
  }

  void Start(const PositionControlInput& in, const ControlLimits& lim) {
    if (started && !in.drive_saturated) return;
    started = true;
    previous_command_rad_s = std::clamp(in.motor_speed_rad_s, -lim.speed_bound(), lim.speed_bound());
  }
  /// Commits W(k) and returns the output fields.
  PositionControlOutput Commit(double command, const PositionControlInput& in, SolveInfo info) {
    PositionControlOutput out;
    out.speed_command_rad_s = command;
    out.increment_rad_s = command - previous_command_rad_s;
    out.info = info;
    previous_command_rad_s = command;
    previous_reference_step_rad = in.reference_count >= 2 ? in.reference_rad[1] - in.reference_rad[0] : 0.0;
    return out;
  }
  /// The answer to an invalid input: hold W(k-1), report the status.
  PositionControlOutput Hold() const {
    PositionControlOutput out;
    out.speed_command_rad_s = previous_command_rad_s;
    out.info.status = kSolveInvalidInput;
    return out;
  }
};

}  // namespace heavesim
