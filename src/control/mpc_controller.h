// mpc: HeaveSim's own predictive position loop, beyond the paper's MPTP. Each period it
// solves the QP of mpc_problem.h exactly (active set for Nc > 1) and applies the first
// move. What it adds to the MPTP: Nc moves (the paper's Nc = 1 can only hold one speed
// over its horizon), the speed loop's lag in the prediction (the MPTP takes W as reached
// at once), the measured motor speed as the model's state, and the drive's ramp as an
// increment cap; the limits and caps are the MPTP's (speed_bounds.h). It reads the
// preview from any predictor; with a causal one (`predict.mode: ar`) it needs no oracle.
#pragma once

#include <Eigen/Core>

#include "control/active_set_qp.h"
#include "control/command_limit.h"
#include "control/mpc_problem.h"
#include "control/position_controller.h"

namespace heavesim {

class MpcController final : public PositionController {
 public:
  MpcController(const MpcParams& params, const ControlLimits& limits, const QpSettings& settings = {});
  void Reset() override {
    memory_ = CommandMemory{};
    has_plan_ = false;
  }
  PositionControlOutput Step(const PositionControlInput& in) override;
  const char* name() const override { return "mpc"; }
  const ActiveSetQp& solver() const { return qp_; }
  void SaveState(StateWriter& out) const override {
    memory_.Save(out);
    out.Put(has_plan_);
    out.PutMatrix(plan_);
  }
  void LoadState(StateReader& in) override {
    memory_.Load(in);
    in.Get(has_plan_);
    in.GetMatrix(plan_);
    if (!plan_.allFinite()) throw StateError("checkpoint state: the MPC's plan is not finite");
  }

 private:
  MpcParams params_;
  ControlLimits limits_;  // with the ramp folded into the increment cap
  MpcProblem problem_;
  ActiveSetQp qp_;
  Eigen::VectorXd start_, scratch_;
  // the last period's solution one move on: the next solve's hot start
  // (speed_bounds.h SolveFirstMove), so that the active set is not rebuilt from empty
  // each period where the limits bind
  Eigen::VectorXd plan_;
  bool has_plan_ = false;
  CommandMemory memory_;
};

}  // namespace heavesim
