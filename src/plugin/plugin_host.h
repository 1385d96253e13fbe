// The host side of the winch plugin ABI (include/heavesim/winch_plugin.h): loads a
// shared library, checks its ABI version, owns its state buffer, and calls it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "heavesim/winch_plugin.h"

namespace heavesim {

/// A plugin that cannot be used: missing file, missing symbol, wrong ABI version, or
/// an init that failed. The command line reports it and exits 2.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WinchPlugin {
 public:
  /// dlopen(RTLD_NOW | RTLD_LOCAL) of exactly `path` (no search path), then the entry
  /// point and the ABI version. Throws PluginError with dlerror()'s text.
  static std::unique_ptr<WinchPlugin> Load(const std::string& path);
  ~WinchPlugin();
  WinchPlugin(const WinchPlugin&) = delete;
  WinchPlugin& operator=(const WinchPlugin&) = delete;

  /// Throws PluginError with the plugin's own message when its init fails.
  void Init(const std::string& config_yaml, std::uint64_t seed, double initial_length_m,
            double initial_tension_N);
  /// False when the plugin asked to stop.
  bool Step(const hs_winch_measurements& in, hs_winch_command& out);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& telemetry_names() const { return telemetry_names_; }
  /// The plugin's telemetry now (telemetry_names().size() values).
  const std::vector<double>& Telemetry();

 private:
  WinchPlugin() = default;
  void* library_ = nullptr;
  const hs_winch_plugin* table_ = nullptr;
  void* state_ = nullptr;
  bool initialised_ = false;
  std::string name_;
  std::vector<std::string> telemetry_names_;
  std::vector<double> telemetry_;
};

/// Where the built-in plugin (HeaveSim's drive and controllers) lives: next to the
/// running executable, as libheavesim_winch.so.
std::string BuiltinPluginPath();

}  // namespace heavesim
