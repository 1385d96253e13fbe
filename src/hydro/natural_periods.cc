#include "hydro/natural_periods.h"

#include <cmath>
#include <limits>

namespace heavesim {

double NaturalPeriodOf(const HydroDatabase* db, int dof, double rigid, double constant_added_mass,
                       double stiffness) {
  if (!(stiffness > 0.0)) return std::numeric_limits<double>::infinity();
  const auto added = [&](double w) { return db ? AddedMassAt(*db, w)(dof, dof) : constant_added_mass; };
  double w = std::sqrt(stiffness / (rigid + (db ? db->added_mass_infinite(dof, dof) : constant_added_mass)));
  // |dA/dw| w / (M + A) < 1 on a hull's databases (a few per cent): the iteration contracts;
  // the mean of the last two steps damps an oscillating approach
  for (int i = 0; i < 200; ++i) {
    const double next = std::sqrt(stiffness / (rigid + added(w)));
    const double step = 0.5 * (next + w);
    if (std::abs(step - w) < 1e-12 * w) {
      w = step;
      break;
    }
    w = step;
  }
  return 2.0 * kPi / w;
}

HullNaturalPeriods HullNaturalPeriodsOf(const HullModel& hull, const HydroDatabase* db) {
  HullNaturalPeriods p;
  p.heave_s = NaturalPeriodOf(db, 2, hull.mass_kg, hull.added_mass_kg.z(), hull.heave_stiffness_Npm);
  p.roll_s = NaturalPeriodOf(db, 3, hull.inertia_kgm2.x(), hull.added_inertia_kgm2.x(), hull.roll_stiffness_Nmprad);
  p.pitch_s = NaturalPeriodOf(db, 4, hull.inertia_kgm2.y(), hull.added_inertia_kgm2.y(), hull.pitch_stiffness_Nmprad);
  return p;
}

double PendulumPeriod(double length_m, double mass_kg, double added_mass_kg, double displaced_mass_kg,
                      double g_mps2) {
  const double restoring = (mass_kg - displaced_mass_kg) * g_mps2;
  if (!(restoring > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 * kPi * std::sqrt(length_m * (mass_kg + added_mass_kg) / restoring);
}

}  // namespace heavesim
