// `heavesim compare`: every scenario with every controller, in parallel over cores,
// into DIR/<scenario>/<controller>/ plus DIR/table.md and DIR/table.json: CE of each
// pair beside the paper's published value (its Section 5), the constraint violations
// and the drive's effort. With --seeds every pair runs once per seed, into
// DIR/<scenario>/<controller>/seed-<k>/, and the tables give each pair's mean CE with its
// 95 % interval over the seeds (sim/compare_seeds.h, docs/comparisons.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/output.h"
#include "sim/seed_statistics.h"

namespace heavesim {

struct CompareJob {
  Scenario scenario;       // already loaded with its controller set
  std::string controller;  // "pi", "adrc", "mptp", "pso-mptp"
  std::optional<std::uint64_t> seed = std::nullopt;  // the scenario's seed, when compare runs over seeds
};

struct CompareOptions {
  std::string out_dir;
  int jobs = 1;
  ProgressFn progress;  // called with (jobs done, jobs total)
  std::optional<SeedRange> seeds = std::nullopt;  // set: the tables over seeds (every job has its seed)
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

/// One run's row of table.json from its summary.json: status (and reason, stopped_at_s,
/// rope_parted), and for a run that ran to its end its CE, violations and effort.
nlohmann::ordered_json CompareRow(const std::string& scenario, const std::string& controller,
                                  const nlohmann::ordered_json& summary);

/// A failed row's table.md cell: what stopped it and when, never a partial CE.
std::string FailedCell(const nlohmann::ordered_json& row);

/// The rms dW/dt cell of a row (or a cell's effort): "command / rope", m/s^2.
std::string DwCell(const nlohmann::ordered_json& figures);

/// printf("%.*f"), the tables' number format.
std::string Fixed(double v, int digits);

}  // namespace heavesim
