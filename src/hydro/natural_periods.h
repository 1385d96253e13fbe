// Natural periods of the hull and of the load on its rope, as the free decay shows them.
// With a database the added mass depends on frequency: the undamped natural frequency is
// the fixed point w^2 = C / (M + A(w)) of each stiff DOF (heave, roll, pitch); the A(inf)
// estimate is off by the difference A(w_n) - A(inf) (on the default barge A33(w_n) is
// below A33(inf), so its heave period is too long). A load under water swings with its
// added mass and against its weight less its buoyancy.
#pragma once

#include "hydro/hull_forces.h"
#include "hydro/hydro_database.h"

namespace heavesim {

/// 2 pi / w of w^2 = stiffness / (rigid + A_dd(w)), A from the database (about the point the
/// stiffness is about, the CoG for the hull's) by fixed-point iteration started at A(inf);
/// without a database (nullptr) A_dd is constant_added_mass. Infinity for no stiffness.
double NaturalPeriodOf(const HydroDatabase* db, int dof, double rigid, double constant_added_mass,
                       double stiffness);

struct HullNaturalPeriods {
  double heave_s = 0.0, roll_s = 0.0, pitch_s = 0.0;
};
/// The hull's heave, roll and pitch periods; db about the CoG, or nullptr (the hull's
/// added-mass ratios).
HullNaturalPeriods HullNaturalPeriodsOf(const HullModel& hull, const HydroDatabase* db);

/// The small-swing period of a point load on a rope of length_m: in air 2 pi sqrt(L / g);
/// fully submerged 2 pi sqrt(L (m + m_a) / ((m - rho V) g)), infinity when it floats.
double PendulumPeriod(double length_m, double mass_kg, double added_mass_kg, double displaced_mass_kg,
                      double g_mps2);

}  // namespace heavesim
