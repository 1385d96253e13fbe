// `heavesim hydro SCENARIO --out DIR`: the scenario's hydrodynamic database as a naval
// architect reads it (docs/hydrodynamics.md, "heavesim hydro"): CSV tables of A(w),
// A(inf), B(w) and X(w, heading), the database as a BEMIO HDF5 file, the radiation kernel
// K(t) and its fit against B and A, the frequency-domain RAOs of the six motions, and PNG
// plots of each. Everything is written into a temporary folder beside DIR, renamed to DIR
// once complete: a failure leaves nothing under DIR.
#pragma once

#include <string>
#include <vector>

namespace heavesim {

struct HydroRequest {
  std::string scenario_path;
  std::string out_dir;
  std::vector<std::string> sets;  // --set overrides
  bool force = false;             // replace a DIR that is not empty
};

/// Exit codes: 0 written, 1 gnuplot or the file system failed, 2 bad scenario or
/// arguments (nothing written).
int RunHydroCommand(const HydroRequest& request);

}  // namespace heavesim
