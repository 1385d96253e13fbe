#include "sim/payout.h"

#include <algorithm>

namespace heavesim {

PayoutProfile::PayoutProfile(const RopeParams& rope) : rope_(rope) { state_.length_m = rope.length_m; }

PayoutState PayoutProfile::Advance(double t_s, double dt_s) {
  // smoothstep ramp of the speed: continuous speed and acceleration at both ends
  const double t_mid = t_s + 0.5 * dt_s;
  double w = rope_.speed_ramp_s > 0.0 ? std::clamp(t_mid / rope_.speed_ramp_s, 0.0, 1.0) : 1.0;
  w = w * w * (3.0 - 2.0 * w);
  double rate = rope_.speed_mps * w;
  double length = state_.length_m + rate * dt_s;
  if (length < rope_.min_length_m || length > rope_.max_length_m) {
    length = std::clamp(length, rope_.min_length_m, rope_.max_length_m);
    rate = 0.0;
  }
  state_ = {length, rate};
  return state_;
}

}  // namespace heavesim
