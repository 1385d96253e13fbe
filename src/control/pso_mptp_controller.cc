#include "control/pso_mptp_controller.h"

#include <chrono>

namespace heavesim {

PsoMptpController::PsoMptpController(const MptpParams& params, const ControlLimits& limits,
                                     const PsoSettings& settings, std::uint64_t seed)
    : params_(params), limits_(limits), seed_(seed) {
  const int nc = params.control_horizon;
  problem_.Setup(params);
  pso_.Setup(nc, nc - 1, settings, seed);
}

void PsoMptpController::Reset() {
  memory_ = CommandMemory{};
  pso_.Reseed(seed_);
}

PositionControlOutput PsoMptpController::Step(const PositionControlInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!InputIsValid(in)) return memory_.Hold();
  memory_.Start(in, limits_);
  const double w_prev = memory_.previous_command_rad_s;

  // the same Formulas (29)-(39) as the exact MPTP
  problem_.Build(MakeMptpStep(in, w_prev, memory_.previous_reference_step_rad), limits_, pso_.data());

  // the swarm's best first move; its box is dW_0's exact interval
  SolveInfo info = pso_.Solve();
  const double w = LimitCommand(w_prev + pso_.x()(0), w_prev, limits_);
  info.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return memory_.Commit(w, in, info);
}

}  // namespace heavesim
