// Checkpoints: a run's Data at one step, written so that resuming it gives exactly the
// run that was not stopped. The file is versioned and checksummed:
//   "HEAVESIM-CHECKPOINT\n"  magic (20 bytes)
//   u32 format version, string heavesim version,
//   string resolved scenario YAML, string its source path, string its hash without
//   duration_s, i64 step, bytes Data (sim/data.h SaveData),
//   u64 FNV-1a 64 of everything before it
// A truncated, corrupted, other-version or other-scenario file is refused with a
// CheckpointError (the command line exits 2), never half-applied.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/data.h"
#include "sim/model.h"

namespace heavesim {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kCheckpointFormatVersion = 5;  // 2: the drum joint; 3: the host's deviation limits; 4: peak power; 5: the radiation memory

struct Checkpoint {
  std::string heavesim_version;
  std::string scenario_yaml;     // the resolved scenario the run was made from
  std::string scenario_source;   // its file (relative paths in it resolve from there)
  std::string scenario_hash;     // ScenarioHashWithoutDuration
  long step = 0;
  std::vector<std::uint8_t> data;
};

/// The scenario's content hash with its duration left out: a resumed run may run longer,
/// anything else changed makes the checkpoint another run's.
std::string ScenarioHashWithoutDuration(const Scenario& scenario);

/// Throws CheckpointError (and PluginError when the winch plugin cannot save).
void WriteCheckpoint(const std::string& path, const Model& model, const Data& data);
/// Throws CheckpointError naming what is wrong with the file.
Checkpoint ReadCheckpoint(const std::string& path);
/// Throws CheckpointError when the scenario is not the checkpoint's (duration aside)
/// or the run would end before the checkpoint; restores the Data otherwise.
void ResumeFrom(const Checkpoint& checkpoint, const Model& model, Data& data);

}  // namespace heavesim
