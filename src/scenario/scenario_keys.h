// The scenario schema: which keys exist, their types and ranges, and the checks that
// involve more than one key. Private to the scenario block; scenarios/README.md is
// its user-facing description.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_read.h"

namespace heavesim::scenario_detail {

/// Reads the merged document `root` (a map) into *s, which holds the defaults, and
/// reports every problem into ctx. Unknown keys are queued in ctx: call
/// ctx.ReportUnknowns() afterwards.
void ReadScenario(ReadContext& ctx, const YNode& root, Scenario* s);

/// Every dotted key path the schema knows, sorted; list items appear as
/// `sea.changes[].at_s`. Sections (`hull.box`) are included.
std::vector<std::string> ScenarioKeyPaths();

/// Keys renamed by the unit-suffix rule (scenarios/README.md), old path -> new path.
/// The old spelling is an unknown key whose message names the new one.
const std::vector<std::pair<std::string, std::string>>& RenamedKeys();

}  // namespace heavesim::scenario_detail
