// PENDING: a copy of the declaration another branch implements (hydro/bem_import.h);
// replaced by that file when it lands on main. The definition here throws
// (src/hydro/pending_sources.cc).
#pragma once

#include <string>

#include "hydro/hydro_database.h"

namespace heavesim {

struct BemImportOptions {
  double rho_kgpm3 = 1025.0;
  double g_mps2 = 9.81;
  double length_scale_m = 1.0;
  int body = 0;
  int phase = 0;
};

/// A BEM solver's results file as a HydroDatabase; the Froude-Krylov part only when the
/// file has it. Throws std::runtime_error naming what is wrong with the file.
HydroDatabase ReadHydroDatabaseFile(const std::string& path, const BemImportOptions& options = {});

}  // namespace heavesim
