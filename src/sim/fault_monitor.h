// Numerical faults of a run: a state that is NaN or inf, a blow-up of the rope tension
// or of the load's energy, an elastic rope stretched past its limit. The run stops
// with exit 3 and a message naming the quantity, the time and the step.
#pragma once

#include <optional>
#include <string>

#include "engine/engine.h"
#include "scenario/scenario.h"

namespace heavesim {

struct FaultLimits {
  double max_tension_N = 0.0;         // physics.max_tension_factor x payload weight
  double max_stretch_fraction = 0.05; // (rope length - paid out) / paid out
  double max_load_speed_mps = 0.0;    // a load this fast has gained energy from nowhere
  bool elastic_rope = false;
};

FaultLimits FaultLimitsFor(const Scenario& scenario);

/// Nothing when the state is sound; else what is wrong, e.g. "rope tension 5.1e+06 N
/// exceeds 50 x the payload weight (4.9e+05 N) at t = 3.214 s (step 3214)".
std::optional<std::string> CheckState(const EngineState& e, const FaultLimits& limits);

/// The first quantity of the state that is NaN or inf, if any.
std::optional<std::string> NonFiniteQuantity(const EngineState& state);

}  // namespace heavesim
