// The winch's pay-out profile while no drive is attached (Cases 2 and 3): the rope
// speed ramps smoothly to rope.speed_mps (a step change of winch speed spikes the rope
// tension, docs/toolchain.md), and the length stays within [min_length_m, max_length_m].
#pragma once

#include "scenario/scenario.h"

namespace heavesim {

struct PayoutState {
  double length_m = 0.0;
  double rate_mps = 0.0;
};

class PayoutProfile {
 public:
  explicit PayoutProfile(const RopeParams& rope);
  /// Advances by dt to time t_s + dt_s and returns the new length and rate.
  PayoutState Advance(double t_s, double dt_s);
  const PayoutState& state() const { return state_; }
  void set_state(const PayoutState& s) { state_ = s; }

 private:
  RopeParams rope_;
  PayoutState state_;
};

}  // namespace heavesim
