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

class WinchPlugin {
 public:
  /// dlopen(RTLD_NOW | RTLD_LOCAL) of exactly `path` (no search path), then the entry
  /// point and the ABI version (1 to 3). Throws PluginError with dlerror()'s text.
  static std::unique_ptr<WinchPlugin> Load(const std::string& path);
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
  /// Throws PluginError on a drum without positive inertia.
  std::optional<hs_winch_drum> Drum() const;
  /// False when the plugin asked to stop.
  bool Step(const hs_winch_measurements& in, hs_winch_command& out);

  const std::string& name() const { return name_; }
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
  std::vector<std::string> telemetry_names_;
  std::vector<double> telemetry_;
};

}  // namespace heavesim
