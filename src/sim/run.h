// `heavesim run`: a scenario to DIR/timeseries.csv and DIR/summary.json, streamed, with
// optional checkpoint and resume.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/checkpoint.h"
#include "sim/model.h"
#include "sim/output.h"
#include "sim/step.h"

namespace heavesim {

struct RunOptions {
  std::string out_dir;
  ProgressFn progress;               // may be empty
  RunObserver* observer = nullptr;   // e.g. the live renderer; may be null
  std::shared_ptr<const PassiveRun> passive;  // a pre-run shared between runs (compare)
  // a hydrodynamic database instead of the scenario's hull.database source (programs that
  // bring their own, e.g. bench/bench_cummins.cc); null: the scenario's
  std::shared_ptr<const HydroDatabase> hydro_database;
  // write a checkpoint when the run reaches this time (rounded to a physics step)
  double checkpoint_at_s = -1.0;
  std::string checkpoint_path;
  const Checkpoint* resume = nullptr;  // continue this checkpoint instead of starting
  // what the drive sizing (sim/sizing.h) finds the built-in drive cannot follow; may be empty
  std::function<void(const std::string&)> warn;
  // false: summary.json only (a campaign's cases, where the criteria read the summary)
  bool write_timeseries = true;
};

struct RunResult {
  int exit_code = 0;  // ExitCodeOf the run's outcome
  RunFault fault;
  nlohmann::ordered_json summary;  // what summary.json holds
  std::shared_ptr<const PassiveRun> passive;  // the passive pre-run the run read (driven runs)
};

/// Runs and writes the files; the files written so far stay complete after a fault,
/// and summary.json then says "failed" and why. Throws CheckpointError / PluginError
/// for a checkpoint that cannot be written or resumed (the command exits 2).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options);

/// 0 complete, kExitNumericalFault (3) stopped by a numerical fault, kExitRopeParted (4)
/// stopped where the rope parted.
int ExitCodeOf(const RunOutcome& outcome);

/// summary.json's account of how a run ended, the same for every command: status ok,
/// failed (a numerical fault) or rope_parted; for a stop, reason and stopped_at_s, and
/// for a parted rope rope_parted {time_s, tension_N, mbl_N}.
void AddOutcome(const RunOutcome& outcome, double mbl_N, nlohmann::ordered_json* summary);

/// Scenario identity block shared by every summary.json.
nlohmann::ordered_json ScenarioIdentity(const Scenario& scenario);

}  // namespace heavesim
