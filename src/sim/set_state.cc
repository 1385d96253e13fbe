#include "sim/set_state.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace heavesim {

void SetHullPose(Data& data, const Pose& pose) {
  // the pose it has: nothing moves, and the forces' history stays good
  const Pose& now = data.engine_state().hull_cog;
  if (pose.position_m == now.position_m && pose.orientation.coeffs() == now.orientation.coeffs()) return;
  data.engine->SetHullPose(pose);
  // the last two integrations were at the old pose: extrapolating them across the jump
  // would add the jump's difference again, so the next update starts afresh
  data.hydro.has_previous = false;
  data.hydro.updates = 0;
}

void SetHullTwist(Data& data, const Twist& twist) { data.engine->SetHullTwist(twist); }

void SetPaidOutLength(const Model& model, Data& data, double length_m) {
  if (data.winch)
    throw std::invalid_argument(
        "the rope of a driven Data is paid out by its drive (the motor's angle is the drum's): set rope.length_m "
        "in the scenario instead");
  // the range a saved pay-out profile may have (sim/data.cc, CheckPayout)
  const RopeParams& rope = model.scenario.rope;
  const double lo = std::min(rope.min_length_m, rope.length_m), hi = std::max(rope.max_length_m, rope.length_m);
  if (!std::isfinite(length_m) || !(length_m >= lo && length_m <= hi))
    throw std::invalid_argument("the rope length must be within rope.min_length_m .. rope.max_length_m (" +
                                std::to_string(lo) + " .. " + std::to_string(hi) + " m), got " +
                                std::to_string(length_m));
  data.engine->SetPaidOut(length_m);
  data.payout.set_state({length_m, data.payout.state().rate_mps});
}

}  // namespace heavesim
