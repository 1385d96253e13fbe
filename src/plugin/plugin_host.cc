#include "plugin/plugin_host.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace heavesim {

void WinchPlugin::Adopt(const hs_winch_plugin* table, const std::string& where) {
  if (!table) throw PluginError(where + ": " HEAVESIM_WINCH_ENTRY_POINT "() returned no plugin table");
  const std::uint32_t version = table->abi_version;
  if (version < 1u || version > HEAVESIM_WINCH_ABI_VERSION) {
    throw PluginError(where + ": plugin ABI version " + std::to_string(version) + ", this heavesim speaks versions 1 to " +
                      std::to_string(HEAVESIM_WINCH_ABI_VERSION));
  }
  // an older table ends before the newer fields: copy only what it has
  const std::size_t bytes_of_version[] = {0, HEAVESIM_WINCH_V1_TABLE_BYTES, HEAVESIM_WINCH_V2_TABLE_BYTES,
                                          sizeof(hs_winch_plugin)};
  std::memcpy(&table_, table, bytes_of_version[version]);
  if (!table_.init || !table_.step) throw PluginError(where + ": plugin table lacks init or step");
  name_ = table_.name ? table_.name : where;
  for (int i = 0; i < table_.telemetry_count; ++i) telemetry_names_.push_back(table_.telemetry_names[i]);
  telemetry_.assign(telemetry_names_.size(), 0.0);
  // the host owns the state: aligned, zeroed
  const std::size_t bytes = (std::max<std::size_t>(table_.state_bytes, 16) + 15) / 16 * 16;
  state_ = std::aligned_alloc(16, bytes);
  if (!state_) throw PluginError(where + ": cannot allocate the plugin's state");
  std::memset(state_, 0, bytes);
}

std::unique_ptr<WinchPlugin> WinchPlugin::Load(const std::string& path) {
  if (!std::filesystem::exists(path)) throw PluginError(path + ": plugin file not found");
  std::unique_ptr<WinchPlugin> p(new WinchPlugin());
  // a path with a slash makes dlopen take exactly that file, never a search path
  const std::string exact = path.find('/') == std::string::npos ? "./" + path : path;
  p->library_ = dlopen(exact.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!p->library_) throw PluginError(path + ": cannot load plugin: " + dlerror());
  dlerror();
  void* symbol = dlsym(p->library_, HEAVESIM_WINCH_ENTRY_POINT);
  if (const char* err = dlerror(); err || !symbol) {
    throw PluginError(path + ": missing entry point " HEAVESIM_WINCH_ENTRY_POINT "(): " +
                      std::string(err ? err : "null symbol"));
  }
  p->Adopt(reinterpret_cast<hs_winch_plugin_entry>(symbol)(), path);
  return p;
}

std::unique_ptr<WinchPlugin> WinchPlugin::FromTable(const hs_winch_plugin* table) {
  std::unique_ptr<WinchPlugin> p(new WinchPlugin());
  p->Adopt(table, table && table->name ? table->name : "built-in plugin");
  return p;
}

WinchPlugin::~WinchPlugin() {
  if (initialised_ && table_.destroy) table_.destroy(state_);
  std::free(state_);
  if (library_) dlclose(library_);
}

void WinchPlugin::Init(const std::string& config_yaml, std::uint64_t seed, double initial_length_m,
                       double initial_tension_N) {
  InitWith([&](void* state, char* error, std::size_t error_bytes) {
    return table_.init(state, config_yaml.c_str(), seed, initial_length_m, initial_tension_N, error, error_bytes);
  });
}

void WinchPlugin::InitWith(const std::function<int(void*, char*, std::size_t)>& init) {
  char error[512] = {0};
  if (init(state_, error, sizeof error) != 0) {
    error[sizeof error - 1] = '\0';
    throw PluginError(name_ + ": init failed: " + (error[0] ? error : "no message"));
  }
  initialised_ = true;
}

std::optional<hs_winch_drum> WinchPlugin::Drum() const {
  hs_winch_drum d{};
  if (!table_.drum || table_.drum(state_, &d) != 1) return std::nullopt;
  if (!(d.reflected_inertia_kg > 0.0) || !(d.reflected_damping_Nspm >= 0.0))
    throw PluginError(name_ + ": drum needs a reflected inertia > 0 and a damping >= 0");
  return d;
}

bool WinchPlugin::Step(const hs_winch_measurements& in, hs_winch_command& out) {
  out.winch_force_N = 0.0;
  return table_.step(state_, &in, &out) == 0;
}

const std::vector<double>& WinchPlugin::Telemetry() {
  if (table_.telemetry && !telemetry_.empty()) table_.telemetry(state_, telemetry_.data());
  return telemetry_;
}

std::vector<std::uint8_t> WinchPlugin::SaveState() const {
  if (!can_checkpoint()) {
    throw PluginError(name_ + ": this winch plugin cannot be checkpointed (ABI version " +
                      std::to_string(table_.abi_version) + (table_.abi_version < 2 ? "" : ", no save_state/restore_state") +
                      "); run it without --checkpoint");
  }
  const std::size_t need = table_.save_state(state_, nullptr, 0);
  if (need == 0) throw PluginError(name_ + ": save_state failed");
  std::vector<std::uint8_t> bytes(need);
  if (table_.save_state(state_, bytes.data(), bytes.size()) != need) throw PluginError(name_ + ": save_state failed");
  return bytes;
}

void WinchPlugin::RestoreState(const std::vector<std::uint8_t>& bytes) {
  if (!can_checkpoint()) throw PluginError(name_ + ": this winch plugin cannot restore a checkpoint");
  char error[512] = {0};
  if (table_.restore_state(state_, bytes.data(), bytes.size(), error, sizeof error) != 0) {
    error[sizeof error - 1] = '\0';
    throw PluginError(name_ + ": cannot restore its state: " + (error[0] ? error : "no message"));
  }
}

}  // namespace heavesim
