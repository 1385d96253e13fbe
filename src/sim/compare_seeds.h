// `heavesim compare --seeds`: the tables over seeds (docs/comparisons.md). Each cell (a
// scenario with a controller) gets the mean CE of the seeds that ran to their end with
// its 95 % Student t interval, the failed seeds counted apart and never averaged in, the
// effort beside it, and a claimed win only where the best interval does not overlap the
// next one's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/seed_statistics.h"

namespace heavesim {

/// One run of a cell: its row of compare's table (CompareRow) and its seed.
struct SeedRun {
  std::string scenario, controller;
  std::uint64_t seed = 0;
  nlohmann::ordered_json row;
};

/// A cell from its runs (the rows of one scenario and controller, in seed order):
/// counts, ce_mean_percent and its interval, violations summed, effort (means; the
/// peaks' largest), and per_seed, the rows themselves with their seed.
nlohmann::ordered_json SeedCell(const std::string& scenario, const std::string& controller,
                                const std::vector<SeedRun>& runs);

/// Sets claimed_best in the cells of each scenario: true for the one with the highest mean
/// CE whose interval lies wholly above the next eligible cell's. A cell is eligible when
/// every seed ran to its end within Formula (37) (no failed seed, no violation) and it has
/// an interval (two seeds or more).
void MarkClaimedWins(nlohmann::ordered_json& cells);

/// DIR/table.json (the cells) and DIR/table.md from the runs, cells in the runs' order.
void WriteSeedTables(const std::vector<SeedRun>& runs, const SeedRange& seeds, const std::string& out_dir);

}  // namespace heavesim
