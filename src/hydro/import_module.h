// The readers of files whose libraries are slow to load: BEMIO databases (HDF5, which brings
// curl, GnuTLS and Kerberos: about 30 shared libraries, 10 ms at every start) and mesh files
// (assimp, 4 ms). They live in heavesim-import.so (src/hydro/import/), which is opened the
// first time a scenario names such a file (common/shared_module.h).
#pragma once

#include <string>

#include "hydro/bem_import.h"
#include "hydro/hull_mesh.h"

namespace heavesim {

/// What the module offers; built from the same sources as its host, so C++ types cross.
struct ImportCommands {
  static constexpr int kVersion = 2;
  int version = kVersion;
  /// The BEMIO reader behind ReadBemioH5 (hydro/bem_import.h).
  HydroDatabase (*read_bemio_h5)(const std::string& path, const BemImportOptions& options) = nullptr;
  /// The BEMIO writer behind WriteBemioH5 (hydro/bem_import.h).
  void (*write_bemio_h5)(const std::string& path, const HydroDatabase& db, const BemioExport& e) = nullptr;
  /// A mesh file's triangles as the file has them (every mesh, placed by its node's
  /// transform; not yet welded or split): the reading part of LoadHullMesh. Throws
  /// std::runtime_error naming the file.
  HullMesh (*read_mesh_triangles)(const std::string& path) = nullptr;
};

/// Opens heavesim-import.so once; throws std::runtime_error when it cannot.
const ImportCommands& LoadImportCommands();

namespace import_module {
// the module's own implementations (src/hydro/import/)
HydroDatabase ReadBemioH5File(const std::string& path, const BemImportOptions& options);
HullMesh ReadMeshTriangles(const std::string& path);
void WriteBemioH5File(const std::string& path, const HydroDatabase& db, const BemioExport& e);
}  // namespace import_module

}  // namespace heavesim

/// The module's one exported symbol.
extern "C" const heavesim::ImportCommands* heavesim_import_commands();
