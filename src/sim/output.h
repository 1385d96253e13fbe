// Writing results safely: every file is written under a temporary name and renamed
// into place when complete, so a reader never sees half a file under the final name.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace heavesim {

/// Creates the directory (and parents) if needed; throws std::runtime_error on failure.
void EnsureDirectory(const std::string& dir);

/// A name from a scenario made safe as one path component: letters, digits, '.', '-'
/// and '_' kept, anything else (a '/', "..") replaced, so no file lands outside the
/// output directory whatever the scenario says.
std::string SafeName(const std::string& name);

/// True when `dir` exists and holds anything: the commands refuse it without --force.
bool NonEmptyDirectory(const std::string& dir);

/// Writes text to path via path.partial + rename.
void WriteFileAtomically(const std::string& path, const std::string& text);
void WriteJson(const std::string& path, const nlohmann::ordered_json& json);

/// The progress callback of long commands: simulated time and total duration.
using ProgressFn = std::function<void(double t_s, double duration_s)>;

/// The exit codes of a run that stopped before its end (0 complete, 1 internal error, 2
/// bad input): a numerical fault (NaN, inf, blow-up), and a rope that parted (a physical
/// outcome of the lift, not a failure of the simulation).
inline constexpr int kExitNumericalFault = 3;
inline constexpr int kExitRopeParted = 4;

/// A numerical fault found during a run (NaN, inf, blow-up).
struct RunFault {
  bool failed = false;
  std::string reason;
};

}  // namespace heavesim
