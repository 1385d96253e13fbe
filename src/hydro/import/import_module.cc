// heavesim-import.so's entry point (hydro/import_module.h).
#include "hydro/import_module.h"

extern "C" __attribute__((visibility("default"))) const heavesim::ImportCommands* heavesim_import_commands() {
  static const heavesim::ImportCommands commands{heavesim::ImportCommands::kVersion,
                                                 heavesim::import_module::ReadBemioH5File,
                                                 heavesim::import_module::WriteBemioH5File,
                                                 heavesim::import_module::ReadMeshTriangles};
  return &commands;
}
