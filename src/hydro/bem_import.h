// Import of hydrodynamic coefficients computed elsewhere by a BEM code: the BEMIO HDF5
// layout (WEC-Sim's, as Capytaine and HydroChrono write it) and WAMIT's .1/.3 text files.
#pragma once

#include <string>

#include "hydro/hydro_database.h"

namespace heavesim {

/// Reads a database by its extension: .h5/.hdf5 (BEMIO), .1 (WAMIT; the .3 beside it
/// gives the excitation). rho and g dimensionalise WAMIT's non-dimensional values.
/// Throws std::runtime_error naming the file and what is wrong with it.
HydroDatabase ReadHydroDatabaseFile(const std::string& path, double rho_kgpm3, double g_mps2);

}  // namespace heavesim
