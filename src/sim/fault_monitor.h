// What stops a run before its end. Numerical faults: a state that is NaN or inf, a
// blow-up of the rope tension or of the load's energy, an elastic rope stretched past its
// limit; the run stops with exit 3 and a message naming the quantity, the time and the
// step. One physical outcome: a rope whose tension passes its minimum breaking load
// (rope.mbl_N) parts; the run stops there with status rope_parted (exit 4).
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
  double mbl_N = 0.0;                 // rope.mbl_N; 0: no parting check
  double time_step_s = 1e-3;          // 1 / physics.rate_Hz
};

FaultLimits FaultLimitsFor(const Scenario& scenario);

enum class StopKind { kNumericalFault, kRopeParted };

/// Why the state stops the run, and when.
struct StateStop {
  StopKind kind = StopKind::kNumericalFault;
  std::string message;  // e.g. "rope tension 5.1e+06 N exceeds ... at t = 3.214 s (step 3214)"
  double time_s = 0.0;
  double tension_N = 0.0;  // the rope's tension at that step
};

/// Nothing when the state is sound and the rope holds; else what stops the run. A
/// non-finite state is a fault before anything else; a tension past the MBL is a parted
/// rope before it is a blow-up (the tension of an elastic rope rises through the MBL on
/// its way to any larger value).
std::optional<StateStop> CheckState(const EngineState& e, const FaultLimits& limits);

/// The first quantity of the state that is NaN or inf, if any.
std::optional<std::string> NonFiniteQuantity(const EngineState& state);

}  // namespace heavesim
