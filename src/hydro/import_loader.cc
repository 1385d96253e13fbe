// The hydro block's side of heavesim-import.so (hydro/import_module.h).
#include <stdexcept>

#include "common/shared_module.h"
#include "hydro/import_module.h"

namespace heavesim {

const ImportCommands& LoadImportCommands() {
  static const ImportCommands* loaded = [] {
    using Entry = const ImportCommands* (*)();
    const auto entry = reinterpret_cast<Entry>(OpenSharedModuleEntry("heavesim-import.so", "heavesim_import_commands"));
    const ImportCommands* commands = entry();
    if (!commands || commands->version != ImportCommands::kVersion)
      throw std::runtime_error("heavesim-import.so is not this build's importer (rebuild it)");
    return commands;
  }();
  return *loaded;
}

HydroDatabase ReadBemioH5(const std::string& path, const BemImportOptions& options) {
  return LoadImportCommands().read_bemio_h5(path, options);
}

}  // namespace heavesim
