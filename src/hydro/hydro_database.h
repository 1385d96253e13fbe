// HydroDatabase: a hull's frequency-domain hydrodynamic coefficients, from whichever
// source (the built-in strip theory, hydro/strip_theory.h; BEM files, hydro/bem_import.h).
// Six degrees of freedom in WAMIT's order: surge, sway, heave, roll, pitch, yaw; zero
// forward speed; axes parallel to the hull frame's (x bow, y port, z up); moments and
// rotations about `reference_point_m`.
//
// Phase convention e^{+i w t} (WAMIT's): an incident wave whose elevation at the
// reference point's still-water horizontal position is Re{a e^{i w t}} exerts the force
// Re{a X(w, heading) e^{i w t}}. Capytaine's data (e^{-i w t}) are conjugated on import.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/types.h"

namespace heavesim {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

struct HydroDatabase {
  std::string source;                       // "strip theory", or the file it was read from
  double water_density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.81;
  Vec3 reference_point_m = Vec3::Zero();    // hull frame (keel, midship, centreline)
  std::vector<double> omega_rad_s;          // ascending, > 0
  std::vector<Mat6> added_mass;             // A(w) per omega: kg, kg m, kg m^2
  std::vector<Mat6> radiation_damping;      // B(w) per omega: N s/m, N s, N m s
  Mat6 added_mass_infinite = Mat6::Zero();  // A(inf)
  // wave direction of travel relative to the hull's +x, rad, ascending; a range inside
  // [0, pi] is taken as one side of a port-starboard symmetric hull (ExcitationAt)
  std::vector<double> heading_rad;
  // per metre of wave amplitude, [heading][omega]: Froude-Krylov + diffraction, and the
  // Froude-Krylov part alone (empty when the source does not separate it)
  std::vector<std::vector<Vec6c>> excitation;
  std::vector<std::vector<Vec6c>> froude_krylov;
  // what a BEM file says of the body it was made for, to check it against the hull
  // (hydro/hull_database_file.h); NaN when the source does not say
  double displaced_volume_m3 = std::numeric_limits<double>::quiet_NaN();
  double heave_stiffness_Npm = std::numeric_limits<double>::quiet_NaN();  // C33
};

/// Throws std::invalid_argument naming what is inconsistent (sizes, order, non-finite).
void ValidateHydroDatabase(const HydroDatabase& db);

/// The most negative eigenvalue of B(w)'s symmetric part over the database's frequencies:
/// a radiating hull only takes energy out of its motion, so B(w) is positive semi-definite
/// at every frequency (theory), and a negative eigenvalue is a motion the waves would feed.
/// relative: that eigenvalue over the largest eigenvalue at the same frequency.
struct DampingPassivity {
  double worst_eigenvalue = 0.0;  // <= 0 when some frequency is indefinite, else the least
  double relative = 0.0;
  double omega_rad_s = 0.0;       // where it is
  int indefinite_frequencies = 0; // how many frequencies have relative < -kPassivityTolerance
  bool passive() const { return indefinite_frequencies == 0; }
};
/// Numerical noise of a passive database's eigenvalues against its largest (a 2-D
/// section's sway-roll block is singular in theory: its eigenvalue is a rounding's 1e-6).
inline constexpr double kPassivityTolerance = 1e-3;
DampingPassivity DampingPassivityOf(const HydroDatabase& db);
/// "B(w) is not positive semi-definite at N of M frequencies: eigenvalue E (R of the
/// largest) at W rad/s", naming the source; empty when passive.
std::string DampingPassivityWarning(const HydroDatabase& db, const DampingPassivity& p);

/// A(w) and B(w), linear in omega between the database's frequencies; below the first the
/// first value is held. Above the last, w_N, both follow their high-frequency asymptotes
/// (K(t) smooth at t = 0: B ~ -K'(0) / w^2 and A - A(inf) ~ -K(0) / w^2):
/// B = B_N (w_N / w)^2 and A = A(inf) + (A_N - A(inf)) (w_N / w)^2, the same tail the
/// radiation kernel integrates (hydro/radiation_memory.h).
Mat6 AddedMassAt(const HydroDatabase& db, double omega_rad_s);
Mat6 RadiationDampingAt(const HydroDatabase& db, double omega_rad_s);

/// X(w, heading), bilinear in omega and heading (real and imaginary parts), the heading
/// wrapped to (-pi, pi]. Where the database covers only [0, pi] a negative heading takes
/// the mirror image (sway, roll and yaw change sign), which holds for a hull symmetric
/// about its centreline. froude_krylov_only: the FK part (throws when there is none).
Vec6c ExcitationAt(const HydroDatabase& db, double omega_rad_s, double heading_rad,
                   bool froude_krylov_only = false);

/// The same coefficients about another point (hull frame): A' = T^T A T, B' likewise,
/// X' = T^T X with the wave phase re-referenced to the new point's horizontal position
/// (deep water, k = w^2 / g); T maps the twist at the new point to the old point's.
HydroDatabase MovedTo(const HydroDatabase& db, const Vec3& new_reference_point_m);

}  // namespace heavesim
