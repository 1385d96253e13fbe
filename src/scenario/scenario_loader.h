// Strict scenario loading: YAML (yaml-cpp) -> Scenario, with every problem reported
// as FILE:LINE:COLUMN: KEY: message. Unknown keys are errors; `extends:` inherits
// from another file (relative to the extending file); --set overrides a.b=value.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace heavesim {

/// One problem found in a scenario. line and column count from 1.
struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;      // dotted path, e.g. "rope.length_m"
  std::string message;  // e.g. "must be > 0, got -5"
  std::string Format() const;  // "file:line:column: key: message"
};

struct ScenarioLoad {
  std::optional<Scenario> scenario;  // set only when errors is empty
  std::vector<Diagnostic> errors;
  std::string resolved_yaml;         // the merged document after extends and --set
  bool ok() const { return scenario.has_value() && errors.empty(); }
};

/// Loads, merges and validates. `overrides` are "a.b=value" strings from --set;
/// their diagnostics name the file "--set".
ScenarioLoad LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text held in memory (tests). `virtual_path` names it in messages and
/// is the base for relative `extends` and mesh paths.
ScenarioLoad LoadScenarioFromString(const std::string& yaml_text, const std::string& virtual_path,
                                    const std::vector<std::string>& overrides = {});

}  // namespace heavesim
