// libFuzzer target of the strict scenario loader (src/scenario/scenario_loader.h).
// Built by tests/fuzz/CMakeLists.txt with -fsanitize=fuzzer,address,undefined; run by
// tests/fuzz/run_fuzz.sh; docs/fuzzing.md says what it found.
//
// Besides "no crash, no leak, no undefined behaviour", every input must keep the
// loader's promises (oracle: the contract in scenario_loader.h and scenarios/README.md):
//   - a load that fails says why: at least one diagnostic, each one line of
//     FILE:LINE:COLUMN: (line, column >= 1), never an "internal error" (an exception
//     the schema let through);
//   - a load that succeeds gives a resolved document that loads again, to the same
//     document (it is the winch plugin's configuration and the content hash's input),
//     and a winch configuration document (WinchConfigYaml) that loads too.
// The same text is loaded a second time with two --set overrides taken from the input:
// its first line as written, and one known key set to its last line. The input is read
// as scenarios/paper/fuzz.yaml (that file need not exist), so relative paths in it
// resolve against scenarios/paper/.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenario/scenario_keys.h"
#include "scenario/scenario_loader.h"

namespace {

using heavesim::Diagnostic;
using heavesim::LoadScenarioFromString;
using heavesim::ScenarioLoad;

// the input is read as if it were a file next to the paper's cases, so that the seeds'
// `extends: common.yaml` resolve and the valid part of the input space is reached
const char* const kPath = HEAVESIM_FUZZ_PATH;

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

std::string AllErrors(const ScenarioLoad& load) {
  std::string out;
  for (const Diagnostic& d : load.errors) out += d.Format() + "\n";
  return out;
}

void CheckDiagnostics(const ScenarioLoad& load) {
  if (load.ok()) {
    if (!load.errors.empty()) Fail("ok() with errors", AllErrors(load));
    return;
  }
  if (load.errors.empty()) Fail("a failed load without a diagnostic", "");
  if (load.scenario) Fail("a scenario next to errors", AllErrors(load));
  for (const Diagnostic& d : load.errors) {
    const std::string line = d.Format();
    if (d.file.empty() || d.line < 1 || d.column < 1) Fail("diagnostic without a position", line);
    if (line.find_first_of("\n\r") != std::string::npos) Fail("diagnostic over several lines", line);
    if (d.message.rfind("internal error", 0) == 0) Fail("internal error", line);
  }
}

void CheckResolved(const ScenarioLoad& load) {
  if (!load.ok()) return;
  const ScenarioLoad again = LoadScenarioFromString(load.resolved_yaml, kPath);
  if (!again.ok())
    Fail("the resolved document does not load", load.resolved_yaml + "---\n" + AllErrors(again));
  if (again.resolved_yaml != load.resolved_yaml)
    Fail("the resolved document is not a fixed point",
         load.resolved_yaml + "--- became ---\n" + again.resolved_yaml);
  const std::string winch = heavesim::WinchConfigYaml(load);
  const ScenarioLoad winch_load = LoadScenarioFromString(winch, kPath);
  if (!winch_load.ok()) Fail("the winch document does not load", winch + "---\n" + AllErrors(winch_load));
}

void Check(const ScenarioLoad& load) {
  CheckDiagnostics(load);
  CheckResolved(load);
}

// key paths a --set can name (list items cannot be addressed one by one)
const std::vector<std::string>& SettableKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const std::string& k : heavesim::scenario_detail::ScenarioKeyPaths())
      if (k.find("[]") == std::string::npos) out.push_back(k);
    return out;
  }();
  return keys;
}

}  // namespace

// the meshes an input names are read by assimp (heavesim-import.so, built beside this
// target), the system library, which leaks part of a scene when one of its readers throws
// half-way through a file (a scenario named as a mesh); HeaveSim's own code stays watched
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Check(LoadScenarioFromString(text, kPath));

  // the overrides: the first line verbatim, and a key chosen by the input's bytes set to
  // its last line
  const std::string first = text.substr(0, text.find('\n'));
  const std::size_t last_start = text.rfind('\n', text.size() > 0 ? text.size() - 2 : 0);
  const std::string last = last_start == std::string::npos ? text : text.substr(last_start + 1);
  std::uint32_t h = 2166136261u;
  for (unsigned char c : text) h = (h ^ c) * 16777619u;
  const std::vector<std::string>& keys = SettableKeys();
  const std::string chosen = keys[h % keys.size()] + "=" + last.substr(0, last.find('\n'));
  Check(LoadScenarioFromString(text, kPath, {first, chosen}));
  return 0;
}
