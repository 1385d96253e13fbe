// PaperHullForces: the paper's Formulas (2) and (3) for a box barge, per wave component,
// plus linear hydrostatics (the paper has none, and without it nothing holds the hull up).
//
// Frame: the hull's heading frame (x along the hull's yaw, y to port, z up), origin O at
// the centre of the box's still waterplane. Box: xi in [-L/2, L/2], eta in [-B/2, B/2],
// z in [-d, 0] wetted. One component of amplitude a, wavenumber k, heading phi relative
// to x; with alpha = k cos(phi), beta = k sin(phi) and chi the wave phase at O, the
// linear Froude-Krylov pressure is
//   p = rho g a e^{kz} cos(alpha xi + beta eta + chi),  eta(O) = a cos(chi).
// The paper's "w_n t" is read as -chi: at O the elevation is a cos(w t) for phase 0, and
// cos(w_n t) in the printed F_z is then in phase with it (an upward force under a crest).
//
// Corrected forms: F = -int p n dA, M = -int p (r x n) dA over bottom and four walls,
// with the one-dimensional integrals
//   J(q, l) = int_{-l/2}^{l/2} e^{iqs} ds   = l sinc(q l / 2)
//   H(q, l) = -i int s e^{iqs} ds           = [2 sin(q l / 2) - q l cos(q l / 2)] / q^2
//   Z0 = int_{-d}^0 e^{kz} dz   = (1 - e^{-kd}) / k
//   Z1 = int_{-d}^0 z e^{kz} dz = -(1 - e^{-kd} (1 + kd)) / k^2
// give, taking real parts of e^{i chi} times products of these (about O):
//   bottom (n = -z):        F_z = rho g a e^{-kd} J(alpha, L) J(beta, B) cos chi
//                           M_x = -rho g a e^{-kd} J(alpha, L) H(beta, B) sin chi
//                           M_y = +rho g a e^{-kd} H(alpha, L) J(beta, B) sin chi
//   bow/stern (n = +-x):    F_x = 2 rho g a Z0 J(beta, B) sin(alpha L / 2) sin chi
//                           M_y += 2 rho g a Z1 J(beta, B) sin(alpha L / 2) sin chi
//                           M_z  = -2 rho g a Z0 H(beta, B) sin(alpha L / 2) cos chi
//   port/starboard (+-y):   F_y = 2 rho g a Z0 J(alpha, L) sin(beta B / 2) sin chi
//                           M_x += -2 rho g a Z1 J(alpha, L) sin(beta B / 2) sin chi
//                           M_z += 2 rho g a Z0 H(alpha, L) sin(beta B / 2) cos chi
// and the moment about the CoG c (relative to O) is M_O - c x F. Against the print:
// F_z carries an extra k d and uses B in both sincs; F_x, F_y use e^{-kd} d (thin draft)
// for Z0; F_y's sinc uses B for L and lacks the d; the printed moments keep only parts of
// these (the bottom's pitch term with e^{-kd} d, and so on) and their point is not stated.
//
// Finite depth (sea.depth_m): the forms above are deep-water ones. They are evaluated
// with each component's own k, the root of w^2 = g k tanh(k h) (sea/dispersion.h), so the
// wavelength, hence the phases along the hull and the sincs, are right; the decay e^{kz}
// over the draft is kept. The finite-depth profile is cosh(k (z + h)) / cosh(k h) =
// e^{kz} (1 + e^{-2k(z+h)}) / (1 + e^{-2kh}), so the pressure on the walls and bottom is
// underestimated by at most the factor at the keel, (1 + e^{-2k(h-d)}) / (1 + e^{-2kh}):
// 1.0 % for T = 8 s under a 2 m draft at h = 25 m (k h = 1.68), 0.2 % at h = 40 m; it
// grows as e^{-2kh} in shallow water. The pressure integration (hull.forces: pressure)
// uses the finite-depth profile itself.
#include <cmath>

#include "hydro/hull_forces.h"

namespace heavesim {
namespace {

double Sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

double J(double q, double l) { return l * Sinc(0.5 * q * l); }

// H(q, l) = (l^2 / 2) (sin x - x cos x) / x^2 with x = q l / 2; the series below 1e-2
// avoids the cancellation (its first neglected term is ~x^6 relative)
double H(double q, double l) {
  const double x = 0.5 * q * l;
  const double s = std::abs(x) < 1e-2 ? x / 3.0 - x * x * x / 30.0 + x * x * x * x * x / 840.0
                                      : (std::sin(x) - x * std::cos(x)) / (x * x);
  return 0.5 * l * l * s;
}

struct BoxComponent {
  double rho_g_a, k, phi, chi, d, L, B;
};

// the exact linear FK wrench of one component about O (see the header comment)
Wrench CorrectedAboutO(const BoxComponent& c) {
  const double alpha = c.k * std::cos(c.phi), beta = c.k * std::sin(c.phi);
  const double e = std::exp(-c.k * c.d);
  const double kd = c.k * c.d;
  const double z0 = -std::expm1(-kd) / c.k;
  const double z1 = -(-std::expm1(-kd) - kd * e) / (c.k * c.k);
  const double jl = J(alpha, c.L), jb = J(beta, c.B), hl = H(alpha, c.L), hb = H(beta, c.B);
  const double sl = std::sin(0.5 * alpha * c.L), sb = std::sin(0.5 * beta * c.B);
  const double sc = std::sin(c.chi), cc = std::cos(c.chi), q = c.rho_g_a;
  Wrench w;
  w.force_N = Vec3(2 * q * z0 * jb * sl * sc, 2 * q * z0 * jl * sb * sc, q * e * jl * jb * cc);
  w.moment_Nm =
      Vec3(q * sc * (-e * jl * hb - 2 * z1 * jl * sb), q * sc * (e * hl * jb + 2 * z1 * jb * sl),
           2 * q * z0 * cc * (hl * sb - hb * sl));
  return w;
}

// Formulas (2) and (3) as printed, with w_n t = -chi (so sin w_n t = -sin chi)
Wrench LiteralAsPrinted(const BoxComponent& c) {
  const double k = c.k, d = c.d, L = c.L, B = c.B, q = c.rho_g_a;
  const double cp = std::cos(c.phi), sp = std::sin(c.phi);
  const double e = std::exp(-k * d);
  const double s_wt = -std::sin(c.chi), c_wt = std::cos(c.chi);
  const double sinc_bs = Sinc(0.5 * k * B * sp);  // sin[(kB/2) sin phi] / ((kB/2) sin phi)
  const double sinc_bc = Sinc(0.5 * k * B * cp);  // as printed: B where L belongs
  Wrench w;
  w.force_N.x() = 2 * q * sinc_bs * e * B * d * std::sin(0.5 * k * L * cp) * s_wt;
  w.force_N.y() = -2 * q * sinc_bc * e * L * std::sin(0.5 * k * B * sp) * s_wt;
  w.force_N.z() = q * k * sinc_bs * e * B * d * L * sinc_bc * c_wt;
  // sin[(kL/2) cos phi] / cos phi = (kL/2) sinc((kL/2) cos phi): finite at phi = 90 deg;
  // [2 sin(x) - kL cos(phi) cos(x)] / (k^2 cos^2 phi) with x = (kL/2) cos phi is H(k cos phi, L)
  w.moment_Nm.x() = q * sinc_bs * e * sp * d * d * 0.5 * k * L * Sinc(0.5 * k * L * cp) * s_wt;
  w.moment_Nm.y() = q * sinc_bs * e * d * H(k * cp, L) * s_wt;
  w.moment_Nm.z() = q * sinc_bs * e * sp * H(k * cp, L) * c_wt;
  return w;
}

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

double BoxHeaveForceAmplitude(double rho, double g, double a, double k, double draft, double L,
                              double B, double phi) {
  // signed: the sincs turn negative for waves shorter than the hull
  return rho * g * a * std::exp(-k * draft) * L * B * Sinc(0.5 * k * L * std::cos(phi)) *
         Sinc(0.5 * k * B * std::sin(phi));
}

PaperHullForces::PaperHullForces(const HullModel& hull, const WaveField& waves,
                                 PaperForceReading reading)
    : hull_(hull), waves_(waves), reading_(reading) {
  // the box's waterplane centre from the CoG: the formulas are about the box's centre
  const Bounds b = ComputeBounds(hull.mesh_body);
  centre_from_cog_m_ =
      Vec3(0.5 * (b.min_m.x() + b.max_m.x()), 0.5 * (b.min_m.y() + b.max_m.y()), 0);
}

Wrench PaperHullForces::WaveWrench(double heading_rel_rad, double t_s, const Vec3& at_m) const {
  Wrench total;
  const double rho_g = waves_.water_density_kgpm3() * waves_.gravity_mps2();
  // the CoG from O, heading frame, at the equilibrium (the formulas are linear about it)
  const Vec3 cog_from_o(-centre_from_cog_m_.x(), -centre_from_cog_m_.y(),
                        hull_.equilibrium_cog_z_m);
  // the sets of components in the field (two while a change cross-fades), each weighted
  WaveField::WeightedSet sets[2];
  const int n_sets = waves_.SetsAt(t_s, sets);
  const double latest_heading = waves_.HeadingAt(t_s);
  for (int s = 0; s < n_sets; ++s) {
    // heading_rel_rad is of the latest set's mean heading; an older set's is offset from it
    const double mean_heading = sets[s].heading_rad;
    const double set_rel_rad = heading_rel_rad + (mean_heading - latest_heading);
    // an irregular sea: the formulas per component, summed (they are linear in a); the
    // closed forms are deep-water (e^{-k d}), with the component's own k (see the top)
    for (const WaveComponent& wc : *sets[s].components) {
      BoxComponent c;
      c.rho_g_a = rho_g * sets[s].weight * wc.amplitude_m;
      c.k = wc.wavenumber_rad_m;
      c.phi = set_rel_rad + (wc.direction_rad - mean_heading);
      c.chi = c.k * (at_m.x() * std::cos(wc.direction_rad) + at_m.y() * std::sin(wc.direction_rad)) -
              wc.omega_rad_s * t_s + wc.phase_rad;
      c.d = hull_.equilibrium_draft_m;
      c.L = hull_.length_m;
      c.B = hull_.beam_m;
      if (c.rho_g_a == 0.0 || c.k <= 0.0) continue;
      if (reading_ == PaperForceReading::kLiteral) {
        total += LiteralAsPrinted(c);  // the print names no point; taken as about the CoG
      } else {
        Wrench w = CorrectedAboutO(c);
        w.moment_Nm -= cog_from_o.cross(w.force_N);
        total += w;
      }
    }
  }
  return total;
}

Wrench LinearHydrostatics(const HullModel& hull, const Pose& cog_pose, double g_mps2) {
  // buoyancy that balances the weight, heave restoring -K33 dz, roll and pitch restoring
  // about the heading-frame axes from the tilt of the body z axis (its rotation vector)
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(YawOf(R), Vec3::UnitZ()).toRotationMatrix();
  Wrench w;
  w.force_N.z() = hull.mass_kg * g_mps2 -
                  hull.heave_stiffness_Npm * (cog_pose.position_m.z() - hull.equilibrium_cog_z_m);
  const Vec3 ez = R.col(2);
  const Vec3 axis = Vec3::UnitZ().cross(ez);
  const double s = axis.norm();
  if (s > 0.0) {
    const Vec3 tilt = Rz.transpose() * (axis * (std::atan2(s, ez.z()) / s));
    w.moment_Nm = Rz * Vec3(-hull.roll_stiffness_Nmprad * tilt.x(), -hull.pitch_stiffness_Nmprad * tilt.y(), 0.0);
  }
  return w;
}

Wrench PaperHullForces::Compute(const Pose& cog_pose, double t_s) const {
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  const double yaw = YawOf(R);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();

  // waves: in the heading frame, phase referenced at the box's waterplane centre
  const Vec3 centre = cog_pose.position_m + Rz * centre_from_cog_m_;
  const Wrench wave = WaveWrench(waves_.HeadingAt(t_s) - yaw, t_s, centre);
  Wrench w;
  w.force_N = Rz * wave.force_N;
  w.moment_Nm = Rz * wave.moment_Nm;

  // linear hydrostatics about the equilibrium pose (not in the paper)
  w += LinearHydrostatics(hull_, cog_pose, waves_.gravity_mps2());
  return w;
}

}  // namespace heavesim
