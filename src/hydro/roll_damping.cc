#include "hydro/roll_damping.h"

#include <algorithm>
#include <cmath>

#include "common/types.h"
#include "hydro/hull_sections.h"

namespace heavesim {
namespace {

// (H0^2 + 1 - OG/d) (H0^2 + (1 - OG/d)^2): the second factor is the squared distance
// from the roll axis to the bilge corner over d^2, the first the arm of the eddy force
double ShapeFactor(double beam_m, double draft_m, double roll_axis_depth_m) {
  const double h0 = beam_m / (2.0 * draft_m), og = roll_axis_depth_m / draft_m;
  return (h0 * h0 + 1.0 - og) * (h0 * h0 + (1.0 - og) * (1.0 - og));
}

}  // namespace

double IkedaBargeEddyDamping(double rho_kgpm3, double length_m, double beam_m, double draft_m,
                             double roll_axis_depth_m, double roll_amplitude_rad, double omega_rad_s) {
  return 2.0 / kPi * rho_kgpm3 * length_m * std::pow(draft_m, 4) * omega_rad_s * roll_amplitude_rad *
         ShapeFactor(beam_m, draft_m, roll_axis_depth_m);
}

double IkedaBargeQuadraticPerLength(double rho_kgpm3, double beam_m, double draft_m,
                                    double roll_axis_depth_m) {
  return 0.75 * rho_kgpm3 * std::pow(draft_m, 4) * ShapeFactor(beam_m, draft_m, roll_axis_depth_m);
}

double EddyRollDampingQuadratic(const HullMesh& mesh, double waterline_m, double roll_axis_z_m,
                                double rho_kgpm3, int strips) {
  const Bounds bounds = ComputeBounds(mesh);
  const double dx = (bounds.max_m.x() - bounds.min_m.x()) / strips;
  double total = 0.0;
  for (int s = 0; s < strips; ++s) {
    const HalfSection half = SliceHalfSection(mesh, bounds.min_m.x() + (s + 0.5) * dx, waterline_m);
    if (half.points_m.empty()) continue;
    // the section's draught and waterline beam (its last point is on the waterline)
    double draft = 0.0;
    for (const Vec2& p : half.points_m) draft = std::max(draft, -p.y());
    const double beam = 2.0 * half.points_m.back().x();
    if (!(draft > 0.0) || !(beam > 0.0)) continue;
    total += IkedaBargeQuadraticPerLength(rho_kgpm3, beam, draft, waterline_m - roll_axis_z_m) * dx;
  }
  return total;
}

}  // namespace heavesim
