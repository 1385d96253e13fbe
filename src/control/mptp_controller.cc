#include "control/mptp_controller.h"

#include <chrono>

namespace heavesim {

MptpController::MptpController(const MptpParams& params, const ControlLimits& limits,
                               const QpSettings& settings)
    : params_(params), limits_(limits) {
  const int nc = params.control_horizon;
  problem_.Setup(params);
  qp_.Setup(nc, nc - 1, settings);
  start_.setZero(nc);
  scratch_.setZero(nc);
}

void MptpController::Reset() { memory_ = CommandMemory{}; }

PositionControlOutput MptpController::Step(const PositionControlInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!InputIsValid(in)) return memory_.Hold();
  memory_.Start(in, limits_);
  const double w_prev = memory_.previous_command_rad_s;

  // Formulas (29)-(39) for this step
  problem_.Build(MakeMptpStep(in, w_prev, memory_.previous_reference_step_rad), limits_, qp_.data());

  // exact solution: closed form for Nc = 1, active set otherwise
  double dw = 0.0;
  SolveInfo info = SolveFirstMove(qp_, start_, scratch_, &dw);

  // Formula (40), held inside (37) to the last ulp
  const double w = LimitCommand(w_prev + dw, w_prev, limits_);
  info.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return memory_.Commit(w, in, info);
}

}  // namespace heavesim
