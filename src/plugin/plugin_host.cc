#include "plugin/plugin_host.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace heavesim {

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
  p->table_ = reinterpret_cast<hs_winch_plugin_entry>(symbol)();
  if (!p->table_) throw PluginError(path + ": " HEAVESIM_WINCH_ENTRY_POINT "() returned no plugin table");
  if (p->table_->abi_version != HEAVESIM_WINCH_ABI_VERSION) {
    throw PluginError(path + ": plugin ABI version " + std::to_string(p->table_->abi_version) +
                      ", this heavesim speaks version " + std::to_string(HEAVESIM_WINCH_ABI_VERSION));
  }
  if (!p->table_->init || !p->table_->step) throw PluginError(path + ": plugin table lacks init or step");
  p->name_ = p->table_->name ? p->table_->name : path;
  for (int i = 0; i < p->table_->telemetry_count; ++i) p->telemetry_names_.push_back(p->table_->telemetry_names[i]);
  p->telemetry_.assign(p->telemetry_names_.size(), 0.0);
  // the host owns the state: aligned, zeroed
  const std::size_t bytes = (std::max<std::size_t>(p->table_->state_bytes, 16) + 15) / 16 * 16;
  p->state_ = std::aligned_alloc(16, bytes);
  if (!p->state_) throw PluginError(path + ": cannot allocate the plugin's state");
  std::memset(p->state_, 0, bytes);
  return p;
}

WinchPlugin::~WinchPlugin() {
  if (initialised_ && table_->destroy) table_->destroy(state_);
  std::free(state_);
  if (library_) dlclose(library_);
}

void WinchPlugin::Init(const std::string& config_yaml, std::uint64_t seed, double initial_length_m,
                       double initial_tension_N) {
  char error[512] = {0};
  if (table_->init(state_, config_yaml.c_str(), seed, initial_length_m, initial_tension_N, error, sizeof error) != 0) {
    error[sizeof error - 1] = '\0';
    throw PluginError(name_ + ": init failed: " + (error[0] ? error : "no message"));
  }
  initialised_ = true;
}

bool WinchPlugin::Step(const hs_winch_measurements& in, hs_winch_command& out) {
  return table_->step(state_, &in, &out) == 0;
}

const std::vector<double>& WinchPlugin::Telemetry() {
  if (table_->telemetry && !telemetry_.empty()) table_->telemetry(state_, telemetry_.data());
  return telemetry_;
}

std::string BuiltinPluginPath() {
  // beside the executable (an installed heavesim); else the build tree that made this
  // binary (the test programs live one folder below it)
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = exe.parent_path() / "libheavesim_winch.so";
    if (std::filesystem::exists(beside)) return beside.string();
  }
  return std::string(HEAVESIM_BUILD_DIR) + "/libheavesim_winch.so";
}

}  // namespace heavesim
