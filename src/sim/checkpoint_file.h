// The checkpoint file, as bytes: its layout, and reading it back with every bound checked
// before anything in it is used. Knows nothing of Model or Data (sim/checkpoint.h writes
// and resumes), so a fuzzer can drive it alone (tests/fuzz/checkpoint_fuzzer.cc).
//   "HEAVESIM-CHECKPOINT\n"  magic (20 bytes)
//   u32 format version, string heavesim version,
//   string resolved scenario YAML, string its source path, string its hash without
//   duration_s, string the winch plugin library's path and string its SHA-256
//   (both empty for the built-in winch), i64 step, bytes Data (sim/data.h SaveData),
//   u64 FNV-1a 64 of everything before it
// A truncated, corrupted, other-version, oversized or non-regular file is refused with a
// CheckpointError (the command line exits 2), never half-applied.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace heavesim {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 2: the drum joint; 3: the host's deviation limits; 4: peak power; 5: the radiation
// memory; 6: the plugin library's hash, the Data's model identity; 7: the plugin
// library's SHA-256; 8: the rms current, dW/dt and energy sums; 9: the motion
// reference unit's filters and mounting; 10: the AR predictor's fits of every order, the
// harmonic filter's noise estimate, the combined predictor's score test, the MRU's GNSS
inline constexpr std::uint32_t kCheckpointFormatVersion = 10;
/// The largest checkpoint file read (a real one is kilobytes to a few megabytes).
inline constexpr std::size_t kCheckpointMaxBytes = std::size_t{256} << 20;

struct Checkpoint {
  std::string heavesim_version;
  std::string scenario_yaml;     // the resolved scenario the run was made from
  std::string scenario_source;   // its file (relative paths in it resolve from there)
  std::string scenario_hash;     // ScenarioHashWithoutDuration (sim/data.h)
  std::string plugin_path;       // the winch plugin library the run loaded; empty: built-in
  std::string plugin_hash;       // PluginLibraryHash of that library (plugin/plugin_host.h)
  long step = 0;
  std::vector<std::uint8_t> data;
};

/// The file's bytes for a checkpoint: magic, version and checksum first, then the fields.
std::string CheckpointFileBytes(const Checkpoint& checkpoint);
/// Throws CheckpointError naming `path` and what is wrong with `bytes`.
Checkpoint ParseCheckpoint(std::string_view bytes, const std::string& path);
/// Reads at most kCheckpointMaxBytes of a regular file (a folder, a device such as
/// /dev/zero or a FIFO is refused without being read) and parses it.
Checkpoint ReadCheckpoint(const std::string& path);

}  // namespace heavesim
