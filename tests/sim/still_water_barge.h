// The default barge in still water with a 10 kg load on a centreline boom (its effect on
// the hull's mass and moments is ~1e-5 of the hull's): where the free-decay and response
// tests of tests/sim start.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace heavesim {

inline Scenario StillWaterBarge(const std::string& name) {
  Scenario s;
  s.name = name;
  s.sea.amplitude_m = 0.0;
  s.sea.ramp_s = 0.0;
  s.crane.boom_tip_m = Vec3(0.0, 0.0, 34.0);
  s.payload.mass_kg = 10.0;
  return s;
}

}  // namespace heavesim
