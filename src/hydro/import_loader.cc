// The hydro block's side of heavesim-import.so (hydro/import_module.h).
#include "common/shared_module.h"
#include "hydro/import_module.h"

namespace heavesim {

const ImportCommands& LoadImportCommands() {
  return LoadModuleTable<ImportCommands>("heavesim-import.so", "heavesim_import_commands");
}

HydroDatabase ReadBemioH5(const std::string& path, const BemImportOptions& options) {
  return LoadImportCommands().read_bemio_h5(path, options);
}

void WriteBemioH5(const std::string& path, const HydroDatabase& db, const BemioExport& e) {
  LoadImportCommands().write_bemio_h5(path, db, e);
}

}  // namespace heavesim
