// StripTheoryDatabase, kept on disk between runs. The strip theory solves a few hundred
// small complex systems (~0.1-0.5 s for a hull); a run, a campaign case or a test that
// builds the same hull again reads the result back instead (~1 ms). A cache entry is
// keyed by everything the database depends on (the mesh at rest, mass properties, rho,
// g, the options and the solver's version), written whole to a temporary file and renamed
// into place, and checked on reading: anything that does not match exactly is recomputed.
// The bytes are the computed doubles, so a cached and a fresh database are identical.
#pragma once

#include <string>

#include "hydro/hydro_database.h"
#include "hydro/strip_theory.h"

namespace heavesim {

/// Where entries live: $HEAVESIM_CACHE_DIR, else $XDG_CACHE_HOME/heavesim, else
/// $HOME/.cache/heavesim; empty (no cache) when none is set or HEAVESIM_CACHE_DIR is "off".
std::string HydroCacheDirectory();

/// StripTheoryDatabase through the cache (computes and stores on a miss; computes
/// without storing when the directory cannot be written).
HydroDatabase CachedStripTheoryDatabase(const HullModel& hull, double rho_kgpm3, double g_mps2,
                                        const StripTheoryOptions& options = {});

}  // namespace heavesim
