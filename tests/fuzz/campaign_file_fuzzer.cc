// libFuzzer target of the campaign file reader (src/scenario/campaign_file.h), built and
// run beside the scenario fuzzer (tests/fuzz/CMakeLists.txt, run_fuzz.sh; docs/fuzzing.md).
//
// Besides "no crash, no leak, no undefined behaviour", every input must keep the reader's
// promises (oracle: the contract in campaign_file.h and docs/campaigns.md):
//   - a read that fails says why: at least one diagnostic, each one line of
//     FILE:LINE:COLUMN: (line, column >= 1), never an "internal error";
//   - a read that succeeds names a base scenario and axes of at least one value each, and
//     its first case (the base with `set` and every axis's first value as overrides, as
//     the campaign block plans it) loads, or fails the same way a scenario does.
// The input is read as scenarios/campaigns/fuzz.campaign.yaml (that file need not exist),
// so that the seeds' `base: lift25.yaml` resolves.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenario/campaign_file.h"
#include "scenario/scenario_loader.h"

namespace {

using heavesim::Diagnostic;

const char* const kPath = HEAVESIM_FUZZ_CAMPAIGN_PATH;

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "campaign_file_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

std::string AllErrors(const std::vector<Diagnostic>& errors) {
  std::string out;
  for (const Diagnostic& d : errors) out += d.Format() + "\n";
  return out;
}

void CheckDiagnostics(const std::vector<Diagnostic>& errors) {
  for (const Diagnostic& d : errors) {
    const std::string line = d.Format();
    if (d.file.empty() || d.line < 1 || d.column < 1) Fail("diagnostic without a position", line);
    if (line.find_first_of("\n\r") != std::string::npos) Fail("diagnostic over several lines", line);
    if (d.message.rfind("internal error", 0) == 0) Fail("internal error", line);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const heavesim::CampaignLoad load = heavesim::LoadCampaignFromString(text, kPath);
  CheckDiagnostics(load.errors);
  if (!load.ok()) {
    if (load.errors.empty()) Fail("a failed read without a diagnostic", "");
    return 0;
  }
  const heavesim::CampaignSpec& spec = *load.spec;
  if (spec.base_path.empty()) Fail("a campaign without a base", text);
  std::vector<std::string> overrides;
  for (const auto& [key, value] : spec.set) overrides.push_back(key + "=" + value.text);
  for (const heavesim::CampaignFactor& factor : spec.factors) {
    if (factor.size() == 0) Fail("an axis without values", text);
    for (const heavesim::CampaignAxis& axis : factor.axes) {
      if (axis.values.size() != factor.size()) Fail("zipped axes of different lengths", text);
      overrides.push_back(axis.key + "=" + axis.values.front().text);
    }
  }
  const heavesim::ScenarioLoad first = heavesim::LoadScenario(spec.base_path, overrides);
  CheckDiagnostics(first.errors);
  if (!first.ok() && first.errors.empty()) Fail("a failed case without a diagnostic", text);
  return 0;
}
