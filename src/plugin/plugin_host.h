// The host side of the winch plugin ABI (include/heavesim/winch_plugin.h): loads a
// shared library (or takes the built-in table), checks its ABI version, owns its state
// buffer, calls it, and saves / restores its state for checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "heavesim/winch_plugin.h"

namespace heavesim {

/// A plugin that cannot be used: missing file, missing symbol, wrong ABI version, an
/// init that failed, or a checkpoint it cannot save or restore. The command line
/// reports it and exits 2.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The SHA-256 of a plugin library's bytes, 64 hex digits (what a checkpoint
/// records of the library its run loaded). Throws PluginError when the path is not a
/// regular file of at most 1 GiB or cannot be read.
std::string PluginLibraryHash(const std::string& path);

/// Bounds on what a plugin's table may declare (src/plugin/plugin_host.cc checks them).
inline constexpr std::size_t kPluginNameMaxBytes = 128;
inline constexpr std::size_t kTelemetryNameMaxBytes = 64;
inline constexpr int kTelemetryMaxCount = 256;
inline constexpr std::size_t kPluginStateMaxBytes = std::size_t{1} << 30;  // 1 GiB
inline constexpr double kDrumMaxReflectedInertia_kg = 1e12;
inline constexpr double kDrumMaxReflectedDamping_Nspm = 1e12;

/// The table as the host keeps it: the fields of `table`'s ABI version copied, the newer
/// ones zero, after checking every field before any is used: the version, the name
/// (non-NULL, at most kPluginNameMaxBytes printable characters), state_bytes (at most
/// kPluginStateMaxBytes), init and step present, save_state and restore_state both or
/// neither, telemetry_count in 0..kTelemetryMaxCount with telemetry_names and telemetry
/// present when it is not 0, and each telemetry name non-NULL, distinct, at most
/// kTelemetryNameMaxBytes of letters, digits, '_' or '.' (a CSV column). Throws
/// PluginError "WHERE: FIELD: ..." (WHERE: the plugin's path).
hs_winch_plugin CheckedPluginTable(const hs_winch_plugin* table, const std::string& where);
/// The drum a plugin asks for, checked: reflected_inertia_kg finite, > 0 and at most
/// kDrumMaxReflectedInertia_kg; reflected_damping_Nspm finite, >= 0 and at most
/// kDrumMaxReflectedDamping_Nspm. Throws PluginError "WHERE: drum.FIELD: ...".
void CheckDrum(const hs_winch_drum& drum, const std::string& where);

class WinchPlugin {
 public:
  /// dlopen(RTLD_NOW | RTLD_LOCAL) of exactly `path` (no search path), then the entry
  /// point and its table (CheckedPluginTable). Throws PluginError with dlerror()'s text.
  /// With `expected_hash` set, the library's bytes are hashed before dlopen and a
  /// library whose hash differs is refused without being loaded (a resumed checkpoint).
  static std::unique_ptr<WinchPlugin> Load(const std::string& path, const std::string& expected_hash = "");
  /// A plugin compiled into heavesim itself (the built-in drive and controllers).
  static std::unique_ptr<WinchPlugin> FromTable(const hs_winch_plugin* table);
  ~WinchPlugin();
  WinchPlugin(const WinchPlugin&) = delete;
  WinchPlugin& operator=(const WinchPlugin&) = delete;

  /// Throws PluginError with the plugin's own message when its init fails.
  void Init(const std::string& config_yaml, std::uint64_t seed, double initial_length_m,
            double initial_tension_N);
  /// An in-process init that takes typed parameters instead of text: `init` gets the
  /// state buffer and an error buffer and returns 0 on success (the built-in plugin).
  void InitWith(const std::function<int(void* state, char* error, std::size_t error_bytes)>& init);
  /// The drum the plugin asks for after init (ABI 3), or none: a kinematic winch.
  /// Throws PluginError on a drum CheckDrum refuses.
  std::optional<hs_winch_drum> Drum() const;
  /// False when the plugin asked to stop.
  bool Step(const hs_winch_measurements& in, hs_winch_command& out);

  const std::string& name() const { return name_; }
  /// The library's file (or the built-in plugin's name) and, for a library, the
  /// SHA-256 of its bytes as 64 hex digits as they were when it was loaded.
  const std::string& where() const { return where_; }
  const std::string& library_hash() const { return library_hash_; }
  std::uint32_t abi_version() const { return table_.abi_version; }
  const std::vector<std::string>& telemetry_names() const { return telemetry_names_; }
  /// The plugin's telemetry now (telemetry_names().size() values).
  const std::vector<double>& Telemetry();

  /// Whether the plugin can save and restore its state (ABI 2 with both entry points).
  bool can_checkpoint() const { return table_.save_state && table_.restore_state; }
  std::uint32_t state_format_version() const { return table_.state_format_version; }
  /// Throws PluginError when the plugin cannot (a version 1 plugin, NULL entry points,
  /// or a save that fails).
  std::vector<std::uint8_t> SaveState() const;
  void RestoreState(const std::vector<std::uint8_t>& bytes);

 private:
  WinchPlugin() = default;
  void Adopt(const hs_winch_plugin* table, const std::string& where);
  void* library_ = nullptr;
  hs_winch_plugin table_{};  // a version 1 table is copied in with the version 2 fields zero
  void* state_ = nullptr;
  bool initialised_ = false;
  std::string name_;
  std::string where_;
  std::string library_hash_;
  std::vector<std::string> telemetry_names_;
  std::vector<double> telemetry_;
};

}  // namespace heavesim
