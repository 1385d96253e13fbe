// PENDING, not done: placeholders for two sources other branches implement (the strip
// theory and the BEM import). They throw, so a scenario that asks for either fails with
// a clear message until the real definitions land on main and this file is deleted.
#include <stdexcept>

#include "hydro/bem_import.h"
#include "hydro/strip_theory.h"

namespace heavesim {

HydroDatabase StripTheoryDatabase(const HullModel&, double, double, const StripTheoryOptions&) {
  throw std::runtime_error("hull.database: strip_theory is not in this build yet");
}

HydroDatabase ReadHydroDatabaseFile(const std::string& path, const BemImportOptions&) {
  throw std::runtime_error(path + ": reading BEM files is not in this build yet");
}

}  // namespace heavesim
