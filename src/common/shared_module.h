// HeaveSim's own shared modules: the parts whose libraries are slow to load (OSMesa and
// FFmpeg for `render`, HDF5 and assimp for imported files), opened on first use so that a
// command that needs none of them never maps them (docs/architecture.md, "Modules"), and
// the data directory (scenarios, assets) they and the program read.
//
// Nothing here holds a path of the machine that built it (docs/install.md, "Layout"): every
// place is found from the file that holds the calling code (dladdr), so an installed tree
// and a wheel work wherever they are copied. An installed prefix P holds P/bin/heavesim,
// P/lib/heavesim/heavesim-{render,import}.so and P/share/heavesim/{scenarios,assets}; the
// build tree holds the program and the modules in build/, the test and benchmark programs
// one folder below, and build/share/heavesim/ links to the sources' folders.
#pragma once

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace heavesim {

namespace shared_module_detail {
// an address inside whichever program or library this file is compiled into
inline void Anchor() {}
}  // namespace shared_module_detail

/// The path of the running executable (/proc/self/exe), or "heavesim" if it cannot be read.
inline std::string ThisProgramPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "heavesim";
  return std::string(buf, static_cast<std::size_t>(n));
}

/// The folder of the file (program or shared library) that holds this code: the program's
/// for code linked into it, the module's for a module's own copy.
inline std::filesystem::path ThisObjectDir() {
  Dl_info info{};
  // the anchor has vague linkage; under hidden visibility (the modules, the Python
  // extension) every object keeps its own copy, and a program's copy is the program's
  if (dladdr(reinterpret_cast<void*>(&shared_module_detail::Anchor), &info) != 0 && info.dli_fname &&
      info.dli_fname[0] == '/')
    return std::filesystem::path(info.dli_fname).parent_path();
  return std::filesystem::path(ThisProgramPath()).parent_path();
}

/// The folder a host that is no HeaveSim program (the Python extension, whose program is
/// the interpreter) names for the modules; searched first when set.
inline std::string& SharedModuleDirOverride() {
  static std::string dir;
  return dir;
}

/// Where a module is looked for, in order: $HEAVESIM_MODULE_DIR, the folder a host set
/// (SharedModuleDirOverride), then from the folder D of the calling object D/../lib/heavesim
/// (an installed program), D (the build tree, or a module beside its program) and D/..
/// (the build tree's tests/ and bench/ programs).
inline std::vector<std::filesystem::path> SharedModuleSearchDirs() {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("HEAVESIM_MODULE_DIR"); env && *env) dirs.emplace_back(env);
  if (!SharedModuleDirOverride().empty()) dirs.emplace_back(SharedModuleDirOverride());
  const fs::path here = ThisObjectDir();
  dirs.push_back((here / ".." / "lib" / "heavesim").lexically_normal());
  dirs.push_back(here);
  dirs.push_back(here.parent_path());
  return dirs;
}

/// HeaveSim's data directory (scenarios/, assets/): $HEAVESIM_DATA_DIR, else the first of
/// D/../share/heavesim (an installed program), D/../../share/heavesim (an installed module
/// in P/lib/heavesim) and D/share/heavesim (the build tree) that exists, D being the folder
/// of the calling object; empty when none does.
inline std::string HeaveSimDataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("HEAVESIM_DATA_DIR"); env && *env) return env;
  const fs::path here = ThisObjectDir();
  for (const fs::path& dir : {here / ".." / "share" / "heavesim", here / ".." / ".." / "share" / "heavesim",
                              here / "share" / "heavesim"}) {
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return dir.lexically_normal().string();
  }
  return "";
}

/// dlopen(RTLD_NOW | RTLD_LOCAL) of the module `file_name` (never closed: what it makes may
/// live until the program ends) and the address of its symbol `entry`; throws
/// std::runtime_error naming every path tried and the loader's reason.
inline void* OpenSharedModuleEntry(const std::string& file_name, const char* entry) {
  namespace fs = std::filesystem;
  std::string reasons;
  for (const fs::path& dir : SharedModuleSearchDirs()) {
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
