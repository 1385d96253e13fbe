// Tests of the regular sea, the evaluation paths, the ramp and the scheduled changes.
// Each test names its oracle and why its tolerance is what it is.
#include "sea/wave_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "regular_sea.h"

namespace heavesim {
namespace {


constexpr double kRho = 1025.0;
constexpr double kG = 9.81;

using testing_sea::RegularSea;

// oracle: a is the wave height by default (the paper's definition, sea state 4), so
// the amplitude is a / 2 = 1.23 m at 8 m/s
TEST(RegularSea, Formula1HeightReadingHalvesA) {
  SeaParams p = RegularSea();
  p.formula1_a = Formula1Reading::kHeight;
  EXPECT_NEAR(WaveField::FromParams(p, 1).ComponentsAt(0.0).front().amplitude_m, 1.23, 1e-12);
  EXPECT_EQ(SeaParams{}.formula1_a, Formula1Reading::kHeight);
}

// oracle: the polynomial of Formula (1) by hand at U = 8 m/s:
//   a = 0.015 * 64 + 1.5 = 2.46;  T = -0.0014 * 512 + 0.042 * 64 + 5.6 = 7.5712 (7.571 rounded)
// tolerance 1e-9: a few roundings of a cubic, nothing else
TEST(PaperFormula1, EightMetresPerSecond) {
  const RegularWaveFromWind w = PaperFormula1(8.0);
  EXPECT_NEAR(w.amplitude_m, 2.46, 1e-9);
  EXPECT_NEAR(w.period_s, 7.5712, 1e-9);
}

// oracle: deep-water dispersion w^2 = g k and docs/paper-notes.md's numbers (w = 0.830 rad/s,
// k = 0.0702 1/m, wavelength 89.5 m, all printed to 3 digits: tolerance half a unit there)
TEST(RegularSea, DispersionAndPaperNumbers) {
  const WaveField f = WaveField::FromParams(RegularSea(), 1);
  ASSERT_EQ(f.ComponentsAt(0.0).size(), 1u);
  const WaveComponent& c = f.ComponentsAt(0.0).front();
  EXPECT_NEAR(c.amplitude_m, 2.46, 1e-12);
  EXPECT_NEAR(c.omega_rad_s, 2.0 * kPi / 7.5712, 1e-12);
  EXPECT_NEAR(c.omega_rad_s * c.omega_rad_s, kG * c.wavenumber_rad_m, 1e-12);
  EXPECT_NEAR(c.omega_rad_s, 0.830, 5e-4);
  EXPECT_NEAR(c.wavenumber_rad_m, 0.0702, 5e-5);
  EXPECT_NEAR(2.0 * kPi / c.wavenumber_rad_m, 89.5, 0.05);
  EXPECT_NEAR(c.direction_rad, DegToRad(45.0), 1e-15);
  EXPECT_EQ(c.phase_rad, 0.0);
}

// oracle: the literal reading w = 1 / T; wavelength 2 pi g T^2 = 3.5 km (docs/paper-notes.md)
TEST(RegularSea, PaperReciprocalReading) {
  SeaParams p = RegularSea();
  p.frequency_reading = FrequencyReading::kPaperReciprocal;
  const WaveComponent c = WaveField::FromParams(p, 1).ComponentsAt(0.0).front();
  EXPECT_NEAR(c.omega_rad_s, 1.0 / 7.5712, 1e-12);
  EXPECT_NEAR(2.0 * kPi / c.wavenumber_rad_m, 3533.0, 1.0);
}

// oracle: each override replaces only its own value of Formula (1)
TEST(RegularSea, OverridesReplaceTheirOwnValue) {
  SeaParams p = RegularSea();
  p.amplitude_m = 1.0;
  WaveComponent c = WaveField::FromParams(p, 1).ComponentsAt(0.0).front();
  EXPECT_EQ(c.amplitude_m, 1.0);
  EXPECT_NEAR(c.omega_rad_s, 2.0 * kPi / 7.5712, 1e-12);
  p = RegularSea();
  p.period_s = 10.0;
  c = WaveField::FromParams(p, 1).ComponentsAt(0.0).front();
  EXPECT_NEAR(c.amplitude_m, 2.46, 1e-12);
  EXPECT_NEAR(c.omega_rad_s, 2.0 * kPi / 10.0, 1e-15);
}

// oracle: the closed forms eta = a cos(k (x cos th + y sin th) - w t) and
// p = rho g (-z + a e^{kz} cos(...)) below still water, rho g (-z + a cos(...)) above;
// tolerance 1e-9 of rho g a: only the phase wrapping differs from the direct formula
TEST(RegularSea, ElevationAndPressureMatchClosedForm) {
  const WaveField f = WaveField::FromParams(RegularSea(), 1);
  const WaveComponent c = f.ComponentsAt(0.0).front();
  const double a = c.amplitude_m, k = c.wavenumber_rad_m, w = c.omega_rad_s;
  const double th = c.direction_rad;
  const Vec3 points[] = {{0, 0, 0}, {10, -3, -2}, {-25, 40, -15}, {7, 7, 1.5}, {300, 200, -0.5}};
  for (double t : {0.0, 1.3, 17.9, 3600.2}) {
    for (const Vec3& x : points) {
      const double phase = k * (x.x() * std::cos(th) + x.y() * std::sin(th)) - w * t;
      EXPECT_NEAR(f.Elevation(x.x(), x.y(), t), a * std::cos(phase), 1e-9 * a);
      const double decay = x.z() < 0 ? std::exp(k * x.z()) : 1.0;
      const double p = kRho * kG * (-x.z() + a * decay * std::cos(phase));
      EXPECT_NEAR(f.Pressure(x, t), p, 1e-9 * kRho * kG * a);
      EXPECT_NEAR(f.DynamicPressure(x, t), p + kRho * kG * x.z(), 1e-9 * kRho * kG * a);
    }
  }
  // at the origin eta = a cos(w t): the phase is referenced there
  EXPECT_NEAR(f.Elevation(0, 0, 2.0), a * std::cos(w * 2.0), 1e-12);
}

// oracle: the deep-water default is the field of old where nothing changed: the sea of
// scenarios/paper/case1.yaml (Formula 1 at 8 m/s, heading 45 deg, the 10 s ramp, no
// depth, no changes) evaluated as the code before finite depth and the cross-fade did,
// written out here (ramp times the sum; e^{kz} below still water, 1 above; the phase
// wrapped to [-pi, pi] by the exact std::remainder). The field wraps with a rounded
// product instead (sea/wave_field.cc WrapPhase), ~1e-16 of the phase: 1e-13 of each
// quantity's scale bounds it with room; anything the finite-depth code changed would be
// far larger.
TEST(RegularSea, DeepWaterDefaultIsTheFieldOfOld) {
  SeaParams p;  // the defaults are Case 1's sea
  ASSERT_EQ(p.model, SeaModel::kRegular);
  ASSERT_FALSE(p.depth_m.has_value());
  const WaveField f = WaveField::FromParams(p, 1);
  const WaveComponent c = f.ComponentsAt(0.0).front();
  EXPECT_EQ(c.wavenumber_rad_m, c.omega_rad_s * c.omega_rad_s / kG);
  const double kx = c.wavenumber_rad_m * std::cos(c.direction_rad), ky = c.wavenumber_rad_m * std::sin(c.direction_rad);
  for (double t : {0.0, 3.7, 25.0, 1234.5}) {
    const double ramp = t >= 10.0 ? 1.0 : t <= 0.0 ? 0.0 : 0.5 * (1.0 - std::cos(kPi * t / 10.0));
    for (const Vec3& x : {Vec3(12, -4, -3), Vec3(0, 0, 0.5), Vec3(-30, 8, -12)}) {
      const double th = kx * x.x() + ky * x.y() + std::remainder(c.phase_rad - c.omega_rad_s * t, 2.0 * kPi);
      double eta = 0.0;
      eta += c.amplitude_m * std::cos(th);
      EXPECT_NEAR(f.Elevation(x.x(), x.y(), t), ramp * eta, 1e-13 * c.amplitude_m) << t;
      const double decay = x.z() < 0.0 ? std::exp(c.wavenumber_rad_m * x.z()) : 1.0;
      if (ramp == 0.0) continue;  // still water: no velocity, hydrostatic pressure only
      double pressure = -kRho * kG * x.z();
      pressure += ramp * (kRho * kG * c.amplitude_m) * decay * std::cos(th);
      EXPECT_NEAR(f.Pressure(x, t), pressure, 1e-13 * kRho * kG * (c.amplitude_m + std::abs(x.z()))) << t;
      const double s = ramp * c.amplitude_m * c.omega_rad_s * decay;
      const Vec3 along(std::cos(c.direction_rad), std::sin(c.direction_rad), 0.0);
      Vec3 velocity = Vec3::Zero(), acceleration = Vec3::Zero();
      velocity += s * std::cos(th) * along + Vec3(0.0, 0.0, s * std::sin(th));
      acceleration += s * c.omega_rad_s * (std::sin(th) * along - Vec3(0.0, 0.0, std::cos(th)));
      const WaveField::Kinematics k = f.KinematicsAt(x, t);
      EXPECT_LT((k.velocity_mps - velocity).norm(), 1e-13 * c.amplitude_m * c.omega_rad_s) << t;
      EXPECT_LT((k.acceleration_mps2 - acceleration).norm(),
                1e-13 * c.amplitude_m * c.omega_rad_s * c.omega_rad_s) << t;
    }
  }
}

// oracle: the batch path is the single-point path (same operations, same order): exact
TEST(RegularSea, PressureAtEqualsPressure) {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.components = 16;
  p.ramp_s = 10.0;
  const WaveField f = WaveField::FromParams(p, 3);
  std::vector<Vec3> pts;
  for (int i = 0; i < 50; ++i) pts.emplace_back(3.1 * i - 70, 1.7 * i - 40, 0.2 * i - 8);
  std::vector<double> out;
  for (double t : {0.0, 4.0, 25.0}) {
    f.PressureAt(pts, t, out);
    ASSERT_EQ(out.size(), pts.size());
    for (std::size_t j = 0; j < pts.size(); ++j) EXPECT_EQ(out[j], f.Pressure(pts[j], t));
  }
}

// oracle: at z = eta the total pressure vanishes to first order. With constant stretching
// it is exactly 0 under a crest and rho g eta (e^{k eta} - 1) under a trough, so
// |p| <= rho g k a^2 (the O(k a^2) bound), here ~1.3 kPa against rho g a = 25 kPa
TEST(RegularSea, PressureVanishesAtTheFreeSurface) {
  const WaveField f = WaveField::FromParams(RegularSea(), 1);
  const WaveComponent c = f.ComponentsAt(0.0).front();
  const double bound = kRho * kG * c.wavenumber_rad_m * c.amplitude_m * c.amplitude_m;
  for (int i = 0; i < 200; ++i) {
    const double x = -50.0 + 0.53 * i, y = 0.37 * i, t = 0.11 * i;
    const double eta = f.Elevation(x, y, t);
    EXPECT_LE(std::abs(f.Pressure(Vec3(x, y, eta), t)), bound) << "i = " << i;
    if (eta > 0) {
      EXPECT_NEAR(f.Pressure(Vec3(x, y, eta), t), 0.0, 1e-9);
    }
  }
}

// oracle: linear deep-water kinematics u = a w e^{kz} cos(.) along th, w = a w e^{kz} sin(.),
// and the kinematic surface condition w(z = 0) = d eta / dt (central difference, h = 1e-4 s:
// truncation (w h)^2 / 6 ~ 1e-9 relative, tolerance 1e-6 of a w)
TEST(RegularSea, ParticleVelocity) {
  const WaveField f = WaveField::FromParams(RegularSea(), 1);
  const WaveComponent c = f.ComponentsAt(0.0).front();
  const double a = c.amplitude_m, k = c.wavenumber_rad_m, w = c.omega_rad_s;
  const Vec3 x(12.0, -4.0, -6.0);
  const double t = 3.3;
  const double ph =
      k * (x.x() * std::cos(c.direction_rad) + x.y() * std::sin(c.direction_rad)) - w * t;
  const Vec3 v = f.ParticleVelocity(x, t);
  const double s = a * w * std::exp(k * x.z());
  EXPECT_NEAR(v.x(), s * std::cos(ph) * std::cos(c.direction_rad), 1e-9);
  EXPECT_NEAR(v.y(), s * std::cos(ph) * std::sin(c.direction_rad), 1e-9);
  EXPECT_NEAR(v.z(), s * std::sin(ph), 1e-9);
  const double h = 1e-4;
  const double deta_dt = (f.Elevation(5, 9, t + h) - f.Elevation(5, 9, t - h)) / (2 * h);
  EXPECT_NEAR(f.ParticleVelocity(Vec3(5, 9, 0), t).z(), deta_dt, 1e-6 * a * w);
}

TEST(RegularSea, KinematicsAtAgreesWithElevationVelocityAndTheirRate) {
  // oracle: Elevation and ParticleVelocity, and a central difference in time for du/dt
  // (after the ramp, whose own rate KinematicsAt leaves out)
  const WaveField f = WaveField::FromParams(RegularSea(), 1);
  const Vec3 x(12.0, -4.0, -3.0);
  const double t = 23.3, h = 1e-4;
  const WaveField::Kinematics k = f.KinematicsAt(x, t);
  EXPECT_NEAR(k.elevation_m, f.Elevation(x.x(), x.y(), t), 1e-12);
  EXPECT_NEAR((k.velocity_mps - f.ParticleVelocity(x, t)).norm(), 0.0, 1e-12);
  const Vec3 dudt = (f.ParticleVelocity(x, t + h) - f.ParticleVelocity(x, t - h)) / (2 * h);
  EXPECT_NEAR((k.acceleration_mps2 - dudt).norm(), 0.0, 1e-6);
}

// oracle: the raised cosine 0.5 (1 - cos(pi t / T_ramp)) at 0, T/2, T and beyond
TEST(Ramp, RaisedCosine) {
  SeaParams p = RegularSea();
  p.ramp_s = 10.0;
  const WaveField f = WaveField::FromParams(p, 1);
  EXPECT_EQ(f.RampFactor(-1.0), 0.0);
  EXPECT_EQ(f.RampFactor(0.0), 0.0);
  EXPECT_NEAR(f.RampFactor(5.0), 0.5, 1e-15);
  EXPECT_EQ(f.RampFactor(10.0), 1.0);
  EXPECT_EQ(f.RampFactor(99.0), 1.0);
  EXPECT_NEAR(
      f.Elevation(0, 0, 2.5),
      0.5 * (1 - std::cos(kPi / 4)) * 2.46 * std::cos(f.ComponentsAt(0)[0].omega_rad_s * 2.5),
      1e-12);
  // during the ramp's first instant the sea is still water
  EXPECT_EQ(f.Pressure(Vec3(1, 2, -3), 0.0), kRho * kG * 3.0);
  EXPECT_EQ(WaveField::FromParams(RegularSea(), 1).RampFactor(0.0), 1.0);  // ramp_s = 0: none
}

}  // namespace
}  // namespace heavesim
