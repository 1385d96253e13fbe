// Setting a Data's state between steps (the Python module's setters, docs/python.md):
// through the engine (Engine::SetHullPose, SetHullTwist, SetPaidOut), so that the next
// Step starts from the state set, and with the blocks that keep a copy of it told.
// The run's references stay those of its start (the heights load and boom tip heave
// from, the hull's start for the drift) and so do its statistics so far.
#pragma once

#include "common/types.h"
#include "sim/data.h"
#include "sim/model.h"

namespace heavesim {

/// The hull's CoG pose; the crane and the rope's direction and length in the world go
/// with it. The hull's pressure forces are integrated at the new pose from the next
/// hydro update on (hull.hydro_rate_hz), none extrapolated across the jump.
/// std::invalid_argument for a position that is not finite or a quaternion not of unit norm.
void SetHullPose(Data& data, const Pose& pose);
/// The hull's velocity and angular velocity (world frame); the rope's rates relative to
/// the hull stay. std::invalid_argument for values that are not finite.
void SetHullTwist(Data& data, const Twist& twist);
/// Pays the rope out (or in) to `length_m` at once, the load on it, as the pay-out
/// profile would have with the rope set there: the profile goes on from that length, and
/// the set-point z* moves with what is paid out (sim/step.cc). A passive run's only (a
/// driven winch's length is its drive's motor angle, which only the drive moves).
/// std::invalid_argument for a driven Data or a length outside the rope's limits.
void SetPaidOutLength(const Model& model, Data& data, double length_m);

}  // namespace heavesim
