// Viscous roll damping, which potential flow (the strip theory, a BEM database) leaves
// out: the eddies a sharp bilge sheds as the hull rolls. For a barge this is most of
// its roll damping; without it a barge at roll resonance rolls at ~10 times the wave
// slope (docs/hydrodynamics.md, "Viscous roll damping").
//
// Ikeda's formula for the eddy-making roll damping of a sharp-cornered barge (Ikeda,
// Fujiwara and Katayama 1993, "Roll damping of a sharp-cornered barge and roll control
// by a new-type stabilizer", ISOPE; the hard-chine component of ITTC recommended
// procedure 7.5-02-07-04.5), as the equivalent linear damping at roll amplitude phi_a
// and frequency w:
//   B_E = (2 / pi) rho L d^4 w phi_a (H0^2 + 1 - OG/d) (H0^2 + (1 - OG/d)^2),
//   H0 = B / (2 d), OG the depth of the roll axis below the still waterline.
// B_E grows with w phi_a because the eddy force is quadratic in the bilge's speed: the
// moment M = -B_q |p| p (p the roll rate) dissipates the same energy per cycle as B_E
// when B_q = 3 pi B_E / (8 w phi_a), which is independent of amplitude and frequency,
// so the time domain takes B_q.
#pragma once

#include "hydro/hull_mesh.h"

namespace heavesim {

/// Ikeda's B_E above for a box section of length L, N m s/rad.
double IkedaBargeEddyDamping(double rho_kgpm3, double length_m, double beam_m, double draft_m,
                             double roll_axis_depth_m, double roll_amplitude_rad, double omega_rad_s);

/// B_q of a section per unit length, N m s^2/rad^2 per m: (3 / 4) rho d^4 (...)(...).
double IkedaBargeQuadraticPerLength(double rho_kgpm3, double beam_m, double draft_m,
                                    double roll_axis_depth_m);

/// B_q of a hull mesh (hull frame, level, still water at z = waterline_m, the roll axis
/// at z = roll_axis_z_m) summed over `strips` equal strips along x, each strip taken as
/// the box of its section's waterline beam and draught. Exact for a box; for rounded
/// bilges it over-damps (Ikeda's bilge-radius correction is not applied).
double EddyRollDampingQuadratic(const HullMesh& mesh, double waterline_m, double roll_axis_z_m,
                                double rho_kgpm3, int strips = 40);

}  // namespace heavesim
