// `heavesim run`: a scenario to DIR/timeseries.csv and DIR/summary.json, streamed.
#pragma once

#include <functional>
#include <string>

#include "scenario/scenario.h"
#include "sim/output.h"

namespace heavesim {

class Simulation;

struct RunOptions {
  std::string out_dir;
  ProgressFn progress;  // may be empty
  std::function<void(const Simulation&)> on_step;  // after every physics step (live render)
};

/// Exit status of a run: 0 complete, 3 stopped by a numerical fault (the files written
/// so far stay complete and summary.json says "failed" and why).
int RunScenario(const Scenario& scenario, const RunOptions& options);

/// Scenario identity block shared by every summary.json.
nlohmann::ordered_json ScenarioIdentity(const Scenario& scenario);

/// Checks the state for NaN / inf; returns the name of the first bad quantity or "".
struct EngineState;
std::string NonFiniteQuantity(const EngineState& state);

}  // namespace heavesim
