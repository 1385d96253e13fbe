// The whole system at rest: the hull floats so that buoyancy carries the hull and the
// load hanging straight down from the boom tip. The load's weight at A sinks, heels
// and trims the hull a little (1 t at 12 m off centreline: ~0.08 deg on the default
// barge); starting from this pose a still-water run stays still.
#pragma once

#include "common/types.h"
#include "hydro/hull_forces.h"
#include "hydro/hull_params.h"

namespace heavesim {

struct StaticBalance {
  Pose hull_cog;          // rest pose of the hull's centre of gravity
  double residual_N = 0;  // |force| + |moment| / beam left by the solve
  int iterations = 0;
};

/// Newton's method on (heave, roll, pitch) with a finite-difference Jacobian of the
/// still-water hull forces of `params.forces`.
StaticBalance SolveStaticBalance(const HullParams& params, const HullModel& hull, const Vec3& boom_tip_from_cog_m,
                                 double payload_mass_kg, double rho_kgpm3, double g_mps2);

/// The rest pose displaced by the scenario's initial heave, roll and pitch.
Pose DisplacedPose(const Pose& rest, const HullParams& params);

}  // namespace heavesim
