// The frequency-domain solution of a database with the hull's mass, restoring and linear
// damping: the response amplitude operator, the oracle of the time-domain tests.
//   [-w^2 (M + A(w)) + i w (B(w) + B_lin) + C] xi = X(w, beta)     (e^{+i w t})
// xi per metre of wave amplitude at the database's reference point (surge..yaw, m and
// rad, about the point M, B_lin and C are given about, the CoG for the hull's).
#pragma once

#include "hydro/hull_forces.h"
#include "hydro/hydro_database.h"

namespace heavesim {

/// diag(m, m, m, I_xx, I_yy, I_zz) of the hull about its CoG (principal body axes).
Mat6 RigidBodyMass(const HullModel& hull);
/// Heave, roll and pitch stiffness at equilibrium and the mooring's surge, sway and yaw.
Mat6 RestoringMatrix(const HullModel& hull);
/// The hull's linear damping (hull.damping ratios) and the mooring's.
Mat6 LinearDampingMatrix(const HullModel& hull);

/// xi(w) for a wave travelling at heading_rad from the hull's +x.
Vec6c ResponseAmplitude(const HydroDatabase& db, const Mat6& mass, const Mat6& linear_damping,
                        const Mat6& restoring, double omega_rad_s, double heading_rad);

}  // namespace heavesim
