// HeaveSim's own shared modules: the parts whose libraries are slow to load (OSMesa and
// FFmpeg for `render`, HDF5 and assimp for imported files), opened on first use so that a
// command that needs none of them never maps them (docs/architecture.md, "Modules").
// A module is looked for beside the running program (build/heavesim), then in the build
// directory it was compiled in (HEAVESIM_MODULE_DIR), where the Python module and the test
// programs find it.
#pragma once

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <stdexcept>
#include <string>

#if __has_include("heavesim_module_dir.h")
#include "heavesim_module_dir.h"
#else
#define HEAVESIM_MODULE_DIR ""
#endif

namespace heavesim {

/// The path of the running executable (/proc/self/exe), or "heavesim" if it cannot be read.
inline std::string ThisProgramPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "heavesim";
  return std::string(buf, static_cast<std::size_t>(n));
}

/// dlopen(RTLD_NOW | RTLD_LOCAL) of the module `file_name` (never closed: what it makes may
/// live until the program ends) and the address of its symbol `entry`; throws
/// std::runtime_error naming every path tried and the loader's reason.
inline void* OpenSharedModuleEntry(const std::string& file_name, const char* entry) {
  namespace fs = std::filesystem;
  std::string reasons;
  for (const fs::path& dir : {fs::path(ThisProgramPath()).parent_path(), fs::path(HEAVESIM_MODULE_DIR)}) {
    if (dir.empty()) continue;
    const std::string path = (dir / file_name).string();
    if (!fs::exists(path)) {
      reasons += "\n  " + path + ": no such file";
      continue;
    }
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      reasons += "\n  " + path + ": " + dlerror();
      continue;
    }
    if (void* symbol = dlsym(module, entry)) return symbol;
    reasons += "\n  " + path + ": no " + entry + " (not a HeaveSim module)";
  }
  throw std::runtime_error("cannot load " + file_name + " (build the target that makes it):" + reasons);
}

/// The table of functions a module's entry returns (`const Table* entry()`), opened once per
/// Table; a table whose version is not this build's `Table::kVersion` (a module left from
/// another build) is refused with std::runtime_error.
template <class Table>
const Table& LoadModuleTable(const std::string& file_name, const char* entry) {
  static const Table* loaded = [&] {
    using Entry = const Table* (*)();
    const Table* table = reinterpret_cast<Entry>(OpenSharedModuleEntry(file_name, entry))();
    if (!table || table->version != Table::kVersion)
      throw std::runtime_error(file_name + " is not from this build (rebuild it)");
    return table;
  }();
  return *loaded;
}

}  // namespace heavesim
