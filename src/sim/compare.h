// `heavesim compare`: every scenario with every controller, in parallel over cores,
// into DIR/<scenario>/<controller>/ plus DIR/table.md and DIR/table.json: CE of each
// pair beside the paper's published value (its Section 5) and the constraint violations.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/output.h"

namespace heavesim {

struct CompareJob {
  Scenario scenario;       // already loaded with its controller set
  std::string controller;  // "pi", "adrc", "mptp", "pso-mptp"
};

struct CompareOptions {
  std::string out_dir;
  int jobs = 1;
  ProgressFn progress;  // called with (jobs done, jobs total)
};

/// The paper's CE (%) for case1..case8 and a controller, or a negative value if the
/// paper has none (another scenario, another controller).
double PaperCe(const std::string& scenario_name, const std::string& controller);

/// Runs the jobs (each exactly as `heavesim run`), writes the tables; returns 0, 3
/// (kExitNumericalFault) if any run hit a numerical fault or did not run, else 4
/// (kExitRopeParted) if a rope parted. A run that stopped early has no figures in
/// table.json, only its status, reason and stopped_at_s, and its cell in table.md says
/// "FAILED at T s: reason" or "rope parted at T s (tension)".
int RunCompare(const std::vector<CompareJob>& jobs, const CompareOptions& options);

}  // namespace heavesim
