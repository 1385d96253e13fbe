// Tests of the hull force models: still water, the captive heave test, the paper's
// formulas (corrected and literal), a differential test of all six components, timing.
#include "hydro/hull_forces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <iostream>

#include "hydro/pressure_integration.h"
#include "field_pressure_integral.h"

namespace heavesim {
namespace {


constexpr double kRho = 1025.0, kG = 9.81;

SeaParams Regular(double amplitude_m, double heading_deg) {
  SeaParams s;
  s.model = SeaModel::kRegular;
  s.amplitude_m = amplitude_m;
  s.heading_deg = heading_deg;
  s.ramp_s = 0.0;
  return s;
}

// first harmonic (cos, sin coefficients) of f(t) - f0 over `periods` whole periods
std::complex<double> FirstHarmonic(const std::function<double(double)>& f, double omega,
                                   int periods = 3, int per_period = 64) {
  const int n = periods * per_period;
  const double dt = 2 * kPi / omega / per_period;
  std::complex<double> c = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    c += f(t) * std::complex<double>(std::cos(omega * t), std::sin(omega * t));
  }
  return 2.0 / n * c;
}

// oracle: still water, Archimedes. At the equilibrium the buoyancy is m g and the box's
// symmetry leaves no moment; the integration is exact for the linear hydrostatic
// pressure, so 1e-6 relative is loose (rounding is ~1e-12). A sea at the start of its
// ramp is still water too.
TEST(PressureHullForces, StillWaterEquilibrium) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  SeaParams s = Regular(1.0, 45.0);
  s.ramp_s = 10.0;
  const WaveField sea = WaveField::FromParams(s, 1);
  const PressureHullForces forces(h, sea);
  const Wrench w = forces.Compute(EquilibriumPose(h), 0.0);
  const double mg = h.mass_kg * kG;
  EXPECT_NEAR(w.force_N.x(), 0.0, 1e-6 * mg);
  EXPECT_NEAR(w.force_N.y(), 0.0, 1e-6 * mg);
  EXPECT_NEAR(w.force_N.z(), mg, 1e-6 * mg);
  EXPECT_NEAR(w.moment_Nm.norm(), 0.0, 1e-9 * mg * 40);
  // wetted area of the box at 2 m draft: bottom + walls up to the waterline
  EXPECT_NEAR(forces.last_wetted_area_m2(), 40 * 16 + 2 * (40 + 16) * 2.0, 1e-9);
  // linear restoring: a 0.3 m heave offset gives -K33 dz exactly (wall-sided box)
  Pose up = EquilibriumPose(h);
  up.position_m.z() += 0.3;
  EXPECT_NEAR(forces.Compute(up, 0.0).force_N.z(), mg - 0.3 * h.heave_stiffness_Npm, 1e-9 * mg);
}

// oracle: BoxHeaveForceAmplitude, the exact linear FK heave force on the box bottom.
// Captive box at its equilibrium pose, regular wave a = 0.5 m (the bottom stays wet, so
// the pressure integration's vertical force is the bottom's: walls have n_z = 0);
// first harmonic over 3 whole periods after subtracting m g. Error sources: the linear
// interpolation of e^{kz} cos(.) over 2 m panels, (k dx)^2 / 12 ~ 0.2 %; tolerance 1 %
TEST(PressureHullForces, CaptiveHeaveForceMatchesClosedForm) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  for (double heading : {0.0, 30.0, 45.0, 90.0, 135.0}) {
    const WaveField sea = WaveField::FromParams(Regular(0.5, heading), 1);
    const WaveComponent c = sea.ComponentsAt(0).front();
    const PressureHullForces forces(h, sea);
    const Pose pose = EquilibriumPose(h);
    const double mg = h.mass_kg * kG;
    const auto fz = [&](double t) { return forces.Compute(pose, t).force_N.z() - mg; };
    const std::complex<double> h1 = FirstHarmonic(fz, c.omega_rad_s);
    const double expected = BoxHeaveForceAmplitude(
        kRho, kG, 0.5, c.wavenumber_rad_m, h.equilibrium_draft_m, 40, 16, DegToRad(heading));
    // eta at the CoG is a cos(w t): the force is in phase, F_z = A cos(w t)
    EXPECT_NEAR(h1.real(), expected, 0.01 * std::abs(expected)) << "heading " << heading;
    EXPECT_NEAR(h1.imag(), 0.0, 0.01 * std::abs(expected)) << "heading " << heading;
  }
}

// oracle: the corrected F_z is BoxHeaveForceAmplitude cos(chi) (the same closed form,
// evaluated by another path: 1e-9). The printed F_z has an extra k d and uses B in both
// sincs: at phi = 90 deg both sincs of the print and of the correction agree and the
// ratio is exactly k d; at 45 deg it is k d sinc(kB cos/2) / sinc(kL cos/2)
TEST(PaperHullForces, HeaveForceCorrectedAndLiteral) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  const WaveField sea = WaveField::FromParams(Regular(2.46, 0.0), 1);
  const WaveComponent c = sea.ComponentsAt(0).front();
  const double k = c.wavenumber_rad_m, d = h.equilibrium_draft_m;
  const PaperHullForces corrected(h, sea, PaperForceReading::kCorrected);
  const PaperHullForces literal(h, sea, PaperForceReading::kLiteral);
  const auto sinc = [](double x) { return std::sin(x) / x; };
  for (double phi_deg : {0.0, 45.0, 90.0}) {
    const double phi = DegToRad(phi_deg);
    const double amp = BoxHeaveForceAmplitude(kRho, kG, 2.46, k, d, 40, 16, phi);
    for (double t : {0.0, 1.1, 2.9}) {
      const double cos_wt = std::cos(c.omega_rad_s * t);
      const double fz = corrected.WaveWrench(phi, t, Vec3::Zero()).force_N.z();
      EXPECT_NEAR(fz, amp * cos_wt, 1e-9 * std::abs(amp));
      const double fl = literal.WaveWrench(phi, t, Vec3::Zero()).force_N.z();
      const double ratio =
          phi_deg == 0.0 || phi_deg == 45.0
              ? k * d * sinc(0.5 * k * 16 * std::cos(phi)) / sinc(0.5 * k * 40 * std::cos(phi))
              : k * d;
      EXPECT_NEAR(fl, ratio * amp * cos_wt, 1e-9 * std::abs(amp));
    }
  }
}

// oracle: a differential test of all six components. For a small wave (a = 0.05 m:
// second-order terms ~ k a = 0.4 % and they have no first harmonic anyway) the
// pressure integration's first harmonic must match the corrected closed forms derived
// in paper_forces.cc; panels add ~0.2 %. Tolerance 1 % of each component's amplitude,
// with a floor of 1e-3 of the force or moment scale for components that vanish.
TEST(PaperHullForces, CorrectedMatchesPressureIntegration) {
  HullParams hp;
  hp.cog_m = Vec3(1.0, -0.5, 5.0);  // off-centre CoG: exercises the moment transfer
  const HullModel h = BuildHullModel(hp, kRho, kG);
  const double a = 0.05;
  for (double heading : {0.0, 30.0, 60.0, 90.0, 160.0}) {
    const WaveField sea = WaveField::FromParams(Regular(a, heading), 1);
    const WaveComponent c = sea.ComponentsAt(0).front();
    const PressureHullForces pressure(h, sea);
    const PaperHullForces paper(h, sea, PaperForceReading::kCorrected);
    const Pose pose = EquilibriumPose(h);
    const double f_scale = kRho * kG * a * 40 * 16, m_scale = f_scale * 40;
    for (int i = 0; i < 6; ++i) {
      const auto component = [&](const HullForceModelBase& m) {
        return [&, i](double t) {
          const Wrench w = m.Compute(pose, t);
          return i < 3 ? w.force_N[i] : w.moment_Nm[i - 3];
        };
      };
      const std::complex<double> p1 = FirstHarmonic(component(pressure), c.omega_rad_s);
      const std::complex<double> q1 = FirstHarmonic(component(paper), c.omega_rad_s);
      const double scale = i < 3 ? f_scale : m_scale;
      EXPECT_NEAR(std::abs(p1 - q1), 0.0, 0.01 * std::abs(q1) + 1e-3 * scale)
          << "heading " << heading << " component " << i << ": pressure " << p1 << " paper " << q1;
    }
  }
}

// oracle: superposition. The closed forms are linear in the wave, so through a change's
// cross-fade the paper model's wave wrench is (1 - r) that of the old components alone
// plus r that of the new (r the raised cosine of sea/wave_field.h: 0.5 at mid-ramp, 0.0955
// at 1 s in); each set keeps its own directions (Case 7's 45 -> 60 deg, spread JONSWAP).
// Tolerance 1e-9 of the force and moment scales: rounding of sums of 512 terms
TEST(PaperHullForces, FollowTheCrossFadeOfAChange) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.spreading_s = 10.0;
  p.directions = 8;
  p.ramp_s = 0.0;
  p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
  const WaveField sea = WaveField::FromParams(p, 2);
  const WaveField old_set = WaveField::FromComponents(sea.ComponentsAt(29.0), kRho, kG);
  const WaveField new_set = WaveField::FromComponents(sea.ComponentsAt(30.0), kRho, kG);
  const PaperHullForces both(h, sea, PaperForceReading::kCorrected);
  const PaperHullForces before(h, old_set, PaperForceReading::kCorrected);
  const PaperHullForces after(h, new_set, PaperForceReading::kCorrected);
  Pose pose = EquilibriumPose(h);
  pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));  // a yawed hull
  const double f_scale = kRho * kG * 2.0 * 40 * 16, m_scale = f_scale * 40;
  for (double t : {31.0, 35.0, 39.0}) {
    const double r = 0.5 * (1.0 - std::cos(kPi * (t - 30.0) / 10.0));
    const Wrench w = both.Compute(pose, t), w0 = before.Compute(pose, t), w1 = after.Compute(pose, t);
    // the hydrostatics is the same in all three: (1 - r) + r of it is itself
    EXPECT_NEAR((w.force_N - ((1 - r) * w0.force_N + r * w1.force_N)).norm(), 0.0, 1e-9 * f_scale) << t;
    EXPECT_NEAR((w.moment_Nm - ((1 - r) * w0.moment_Nm + r * w1.moment_Nm)).norm(), 0.0, 1e-9 * m_scale) << t;
    // and it is neither set alone
    EXPECT_GT((w.force_N - w1.force_N).norm(), 1e-6 * f_scale) << t;
  }
}

// oracle: the paper model's hydrostatics by definition: m g at rest, -K33 dz, -K44 roll,
// -K55 pitch (exact for the linear model)
TEST(PaperHullForces, LinearHydrostatics) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  SeaParams s = Regular(1.0, 45.0);
  s.ramp_s = 10.0;
  const WaveField sea = WaveField::FromParams(s, 1);
  const PaperHullForces paper(h, sea, PaperForceReading::kCorrected);
  Pose pose = EquilibriumPose(h);
  Wrench w = paper.Compute(pose, 0.0);
  EXPECT_EQ(w.force_N, Vec3(0, 0, h.mass_kg * kG));
  EXPECT_EQ(w.moment_Nm, Vec3::Zero());
  pose.position_m.z() -= 0.2;
  pose.orientation = Quat(Eigen::AngleAxisd(0.01, Vec3::UnitX()));
  w = paper.Compute(pose, 0.0);
  EXPECT_NEAR(w.force_N.z(), h.mass_kg * kG + 0.2 * h.heave_stiffness_Npm, 1e-6);
  EXPECT_NEAR(w.moment_Nm.x(), -0.01 * h.roll_stiffness_Nmprad, 1e-9 * h.roll_stiffness_Nmprad);
  pose.orientation =
      Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(-0.02, Vec3::UnitY()));
  w = paper.Compute(pose, 0.0);
  const Vec3 expected =
      Eigen::AngleAxisd(0.5, Vec3::UnitZ()) * Vec3(0, 0.02 * h.pitch_stiffness_Nmprad, 0);
  EXPECT_NEAR((w.moment_Nm - expected).norm(), 0.0, 1e-9 * h.pitch_stiffness_Nmprad);
}

// oracle: skipping the triangles above max |eta| changes nothing: the same integral
// over every triangle with the pressure at every vertex. Equal within 1e-11 of the
// weight, not bit for bit: the box hull takes its pressures from the body-axis tables,
// equal to the field's per-vertex evaluation to round-off (separable_pressure_test.cc)
TEST(PressureHullForces, DrySkipIsExact) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  const WaveField sea = WaveField::FromParams(Regular(2.46, 45.0), 1);
  const PressureHullForces forces(h, sea);
  Pose pose = EquilibriumPose(h);
  pose.position_m += Vec3(0.3, -0.2, 0.4);
  pose.orientation = Quat(Eigen::AngleAxisd(0.05, Vec3(1, 2, 0.5).normalized()));
  for (double t : {0.0, 2.0, 5.5}) {
    const Wrench w = forces.Compute(pose, t);
    const auto all = testing::FieldPressureIntegral(h, sea, pose, t);
    EXPECT_NEAR((w.force_N - all.force_N).norm(), 0.0, 1e-11 * h.mass_kg * kG);
    EXPECT_NEAR((w.moment_Nm - all.moment_Nm).norm(), 0.0, 1e-11 * h.mass_kg * kG * h.length_m);
    EXPECT_LT(forces.last_active_triangles(), static_cast<int>(h.mesh_body.triangles.size()));
  }
}

// the factory follows HullParams::forces
TEST(HullForces, Factory) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  const WaveField sea = WaveField::FromParams(Regular(1.0, 45.0), 1);
  HullParams p;
  EXPECT_NE(dynamic_cast<PressureHullForces*>(MakeHullForces(p, h, sea).get()), nullptr);
  p.forces = HullForceModel::kPaper;
  EXPECT_NE(dynamic_cast<PaperHullForces*>(MakeHullForces(p, h, sea).get()), nullptr);
}

}  // namespace
}  // namespace heavesim
