// PENDING: a copy of the declaration another branch implements (hydro/strip_theory.h);
// replaced by that file when it lands on main. The definition here throws
// (src/hydro/pending_sources.cc).
#pragma once

#include <vector>

#include "hydro/hull_forces.h"
#include "hydro/hydro_database.h"

namespace heavesim {

struct StripTheoryOptions {
  int sections = 20;
  int panels_per_section = 24;
  std::vector<double> omega_rad_s;
  std::vector<double> heading_rad;
};

/// The hull's coefficients about its centre of gravity (reference_point_m =
/// hull.cog_in_hull_m), with the Froude-Krylov part separately.
HydroDatabase StripTheoryDatabase(const HullModel& hull, double rho_kgpm3, double g_mps2,
                                  const StripTheoryOptions& options = {});

}  // namespace heavesim
