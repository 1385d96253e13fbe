// A hydrodynamic database made in code for the tests of Cummins' equation, so that they
// depend on no other source of coefficients. Each DOF's radiation is the one-mode form
//   K^(s) = c s / (s^2 + 2 z0 w0 s + w0^2)     (the Laplace transform of the kernel)
// so B(w) = Re K^(iw) = 2 c z0 w0 w^2 / D and A(w) - A(inf) = Im K^(iw) / w = c (w0^2 - w^2) / D
// with D = (w0^2 - w^2)^2 + (2 z0 w0 w)^2: B(0) = 0, B ~ w^-2 at high frequency, A and B
// consistent by Kramers-Kronig, and the kernel known in closed form,
//   K(t) = c e^{-z0 w0 t} (cos(wd t) - z0 w0 / wd sin(wd t)),  wd = w0 sqrt(1 - z0^2).
// The excitation is the box's Froude-Krylov force (heave, and the pitch and roll moments
// of the wave slope, with a diffraction part of 20 % in quadrature), about the CoG.
#pragma once

#include <cmath>
#include <complex>

#include "hydro/hull_forces.h"
#include "hydro/hydro_database.h"

namespace heavesim::testing_db {

struct Mode {
  double a_inf = 0.0;  // A(inf)
  double c = 0.0;      // K(0)
  double w0 = 1.0;
  double z0 = 0.5;
  double B(double w) const {
    const double d = (w0 * w0 - w * w) * (w0 * w0 - w * w) + 4 * z0 * z0 * w0 * w0 * w * w;
    return 2 * c * z0 * w0 * w * w / d;
  }
  double A(double w) const {
    const double d = (w0 * w0 - w * w) * (w0 * w0 - w * w) + 4 * z0 * z0 * w0 * w0 * w * w;
    return a_inf + c * (w0 * w0 - w * w) / d;
  }
  double K(double t) const {
    const double wd = w0 * std::sqrt(1 - z0 * z0);
    return c * std::exp(-z0 * w0 * t) * (std::cos(wd * t) - z0 * w0 / wd * std::sin(wd * t));
  }
};

/// A mode whose damping ratio near the DOF's natural frequency is about `zeta`, with
/// A(inf) = ratio x (rigid mass), centred on the natural frequency it implies.
inline Mode ModeFor(double rigid, double stiffness, double added_ratio, double zeta) {
  Mode m;
  m.a_inf = added_ratio * rigid;
  const double wn = std::sqrt(stiffness / (rigid + m.a_inf));
  // a broad peak on the natural frequency, as a hull's B(w) is (z0 < 1 keeps the closed
  // form's oscillating kernel)
  m.w0 = wn;
  m.z0 = 0.8;
  // B(w0) = c / (2 z0 w0) = 2 zeta wn (M + A)
  m.c = 2 * zeta * wn * (rigid + m.a_inf) * 2 * m.z0 * m.w0;
  return m;
}

struct Synthetic {
  Mode modes[6];
  HydroDatabase db;
};

/// The database of a box hull (its HullModel gives mass, stiffness and size), about the
/// CoG, frequencies 0.05..6 rad/s, headings 0..pi.
inline Synthetic BoxDatabase(const HullModel& hull, double rho = 1025.0, double g = 9.81) {
  Synthetic s;
  const double m = hull.mass_kg;
  const Vec3 I = hull.inertia_kgm2;
  // surge, sway, yaw: added mass and a light memory centred on 1 rad/s (moored, not
  // under test; a kernel that dies out within the default 20 s window)
  s.modes[0] = ModeFor(m, 1.05 * m, 0.05, 0.05);
  s.modes[1] = ModeFor(m, 1.3 * m, 0.3, 0.05);
  s.modes[2] = ModeFor(m, hull.heave_stiffness_Npm, 0.8, 0.12);
  s.modes[3] = ModeFor(I.x(), hull.roll_stiffness_Nmprad, 0.2, 0.06);
  s.modes[4] = ModeFor(I.y(), hull.pitch_stiffness_Nmprad, 0.9, 0.10);
  s.modes[5] = ModeFor(I.z(), 1.3 * I.z(), 0.3, 0.05);
  HydroDatabase& db = s.db;
  db.source = "synthetic";
  db.water_density_kgpm3 = rho;
  db.gravity_mps2 = g;
  db.reference_point_m = hull.cog_in_hull_m;
  for (double w = 0.05; w < 6.0 + 1e-9; w += 0.05) db.omega_rad_s.push_back(w);
  for (int d = 0; d < 6; ++d) db.added_mass_infinite(d, d) = s.modes[d].a_inf;
  for (double w : db.omega_rad_s) {
    Mat6 a = Mat6::Zero(), b = Mat6::Zero();
    for (int d = 0; d < 6; ++d) {
      a(d, d) = s.modes[d].A(w);
      b(d, d) = s.modes[d].B(w);
    }
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
  }
  const double L = hull.length_m, B = hull.beam_m, T = hull.equilibrium_draft_m;
  const auto sinc = [](double x) { return std::abs(x) < 1e-8 ? 1.0 : std::sin(x) / x; };
  for (int h = 0; h <= 8; ++h) db.heading_rad.push_back(kPi * h / 8.0);
  using C = std::complex<double>;
  for (double beta : db.heading_rad) {
    std::vector<Vec6c> total, fk;
    for (double w : db.omega_rad_s) {
      const double k = w * w / g, kx = k * std::cos(beta), ky = k * std::sin(beta);
      const double e = rho * g * std::exp(-k * T);
      const double sx = sinc(0.5 * kx * L), sy = sinc(0.5 * ky * B);
      Vec6c x = Vec6c::Zero();
      // a crest over the CoG pushes up; the slope -i k eta tilts it (moments ~ the
      // waterplane's second moments times the slope, tapered like the heave sincs)
      x(0) = C(0, 1) * e * B * T * 0.5 * kx * L * sx * sy;
      x(1) = C(0, 1) * e * L * T * 0.5 * ky * B * sx * sy;
      x(2) = e * L * B * sx * sy;
      x(3) = C(0, -1) * e * L * B * B * B / 12.0 * ky * sx * sy;
      x(4) = C(0, 1) * e * B * L * L * L / 12.0 * kx * sx * sy;
      fk.push_back(x);
      total.push_back(x * C(1.0, 0.2));
    }
    db.excitation.push_back(total);
    db.froude_krylov.push_back(fk);
  }
  return s;
}

}  // namespace heavesim::testing_db
