#include "control/mpc_controller.h"

#include <algorithm>
#include <chrono>

#include "control/speed_bounds.h"

namespace heavesim {

MpcController::MpcController(const MpcParams& params, const ControlLimits& limits, const QpSettings& settings)
    : params_(params), limits_(limits) {
  const int nc = params.control_horizon;
  // the ramp caps the increment per period; the problem tabulates at the first period
  // it meets (10 ms here) and again if the period changes
  problem_.Setup(params, 0.01);
  qp_.Setup(nc, nc - 1, settings);
  start_.setZero(nc);
  scratch_.setZero(nc);
  plan_.setZero(nc);
}

PositionControlOutput MpcController::Step(const PositionControlInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!InputIsValid(in)) return memory_.Hold();
  ControlLimits lim = limits_;
  if (params_.ramp_rad_s2 > 0.0)
    lim.increment_cap_rad_s = std::min(lim.increment_cap_rad_s, params_.ramp_rad_s2 * in.period_s);
  memory_.Start(in, lim);
  const double w_prev = memory_.previous_command_rad_s;

  MpcStep step;
  step.period_s = in.period_s;
  step.projection = in.projection;
  step.motor_angle_rad = in.motor_angle_rad;
  step.motor_speed_rad_s = in.motor_speed_rad_s;
  step.previous_command_rad_s = w_prev;
  step.previous_reference_step_rad = memory_.previous_reference_step_rad;
  step.reference_rad = in.reference_rad;
  step.reference_count = in.reference_count;
  problem_.Build(step, lim, qp_.data());

  double dw = 0.0;
  SolveInfo info = SolveFirstMove(qp_, start_, scratch_, &dw, has_plan_ ? &plan_ : nullptr);
  has_plan_ = info.status > 0 && plan_.size() > 1;
  if (has_plan_) {
    const Eigen::VectorXd& x = qp_.x();
    for (Eigen::Index l = 0; l + 1 < plan_.size(); ++l) plan_(l) = x(l + 1);
    plan_(plan_.size() - 1) = 0.0;
  }
  const double w = LimitCommand(w_prev + dw, w_prev, lim);
  info.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return memory_.Commit(w, in, info);
}

}  // namespace heavesim
