// Writing results safely: every file is written under a temporary name and renamed
// into place when complete, so a reader never sees half a file under the final name.
// Every step is checked (open, each write, fsync, close, rename): a file that could not
// be written whole is never left under its final name, and the caller learns why.
#pragma once

#include <functional>
#include <stdexcept>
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

/// A file that could not be written whole: the message names the file and the
/// system's reason, exit_code() is the command's exit code for it.
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::string& path, const std::string& what, int error_number);
  int error_number() const { return error_number_; }
  /// 2 (bad input) when the place cannot take files at all (read-only, no permission,
  /// not a directory): the user's output path is wrong; 3 when a write fails on the way
  /// (disk full, quota, I/O error): the run did not get to its end.
  int exit_code() const;

 private:
  int error_number_;
};

/// Kept through a crash of the machine, not only of the program: the data and the
/// rename reach the disk (fsync of the file and of its directory) before the call
/// returns. For results a rerun must be able to trust (tables, summaries, a case's
/// metrics); scratch and derived files do without.
enum class Durability { kRenamed, kSynced };

/// Writes text to path via path.partial + rename; throws WriteError, and removes the
/// partial file, when any step fails.
void WriteFileAtomically(const std::string& path, const std::string& text,
                         Durability durability = Durability::kSynced);
void WriteJson(const std::string& path, const nlohmann::ordered_json& json,
               Durability durability = Durability::kSynced);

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
