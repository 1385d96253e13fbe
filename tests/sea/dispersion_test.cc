// Tests of the finite-depth dispersion and of the waves' depth profiles at a point and as
// a field (Laplace, the free-surface and seabed conditions). Each test names its oracle.
#include "sea/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sea/wave_field.h"

namespace heavesim {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1025.0;

double Omega(double period_s) { return 2.0 * kPi / period_s; }

// oracle: the roots of w^2 = g k tanh(k h) found independently by 200 bisections in
// Python (math.tanh), printed to 15 digits: T = 8 s at 25 m (k h = 1.68, the shipped
// landing's depth) and T = 20 s at 5 m (shallow, k h = 0.23); tolerance 1e-13 relative
// (the print's 15 digits and a few roundings); and each root satisfies the relation
// directly to 1e-14 relative
TEST(Dispersion, NewtonRootMatchesBisectionAndTheRelation) {
  EXPECT_NEAR(Wavenumber(Omega(8.0), kG, 25.0), 0.0673663928300194, 1e-13 * 0.0673);
  EXPECT_NEAR(Wavenumber(Omega(20.0), kG, 5.0), 0.0452365817900317, 1e-13 * 0.0452);
  for (double T : {2.0, 5.0, 8.0, 14.0, 30.0}) {
    for (double h : {0.5, 3.0, 25.0, 100.0, 1000.0}) {
      const double w = Omega(T), k = Wavenumber(w, kG, h);
      EXPECT_NEAR(kG * k * std::tanh(k * h), w * w, 1e-14 * w * w) << T << " s, " << h << " m";
    }
  }
}

// oracle: the limits. Deep water (depth unset, or k h beyond where tanh rounds to 1):
// exactly w^2 / g. Shallow water: tanh x = x - x^3 / 3 + ..., so k = w / sqrt(g h)
// (1 + (k h)^2 / 6 + O((k h)^4)); at k h ~ 0.03 the relative difference from the
// shallow-water wavenumber is (k h)^2 / 6 to within (k h)^4 (1e-6 of it)
TEST(Dispersion, DeepAndShallowLimits) {
  const double w = Omega(8.0);
  EXPECT_EQ(Wavenumber(w, kG, std::nullopt), w * w / kG);
  EXPECT_EQ(Wavenumber(w, kG, 5000.0), w * w / kG);
  const double h = 0.2, k = Wavenumber(Omega(60.0), kG, h);
  const double shallow = Omega(60.0) / std::sqrt(kG * h);
  const double kh = k * h;
  EXPECT_LT(kh, 0.05);
  EXPECT_NEAR(k / shallow - 1.0, kh * kh / 6.0, kh * kh * kh * kh);
}

// oracle: an independent closed form, You (2008, "A close approximation of wave
// dispersion relation for direct calculation of wavelength in any coastal water depth",
// Applied Ocean Research 30, Eqs. 2 and 3): with y0 = w^2 h / g,
//   x0 = sqrt(y0) (1 + y0 / 6 + y0^2 / 30),
//   k h = x0 (y0 + x0^2 / cosh^2 x0) / (x0 tanh x0 + x0^2 / cosh^2 x0),
// whose published maximum relative error is 1e-4 (0.01 %) over all depths; tolerance
// that 1e-4. Over k h from 0.03 to 20 (periods 4 to 60 s, depths 0.5 to 50 m).
TEST(Dispersion, MatchesYouClosedForm) {
  for (double T : {4.0, 6.0, 8.0, 10.0, 14.0, 20.0, 30.0, 60.0}) {
    for (double h : {0.5, 2.0, 5.0, 10.0, 25.0, 50.0}) {
      const double w = Omega(T), y0 = w * w * h / kG;
      const double x0 = std::sqrt(y0) * (1.0 + y0 / 6.0 + y0 * y0 / 30.0);
      const double s = std::pow(x0 / std::cosh(x0), 2);
      const double k_you = x0 * (y0 + s) / (x0 * std::tanh(x0) + s) / h;
      EXPECT_NEAR(Wavenumber(w, kG, h) / k_you, 1.0, 1e-4) << T << " s, " << h << " m";
    }
  }
}

SeaParams RegularAtDepth(double depth_m) {
  SeaParams p;
  p.model = SeaModel::kRegular;
  p.amplitude_m = 1.0;
  p.period_s = 8.0;
  p.ramp_s = 0.0;
  p.depth_m = depth_m;
  return p;
}

// oracle: the closed forms of dispersion.h evaluated by hand (Python, math.cosh / sinh,
// the bisected k) for a = 1 m, T = 8 s, h = 25 m, heading 45 deg, at (12, -4, -10) m and
// t = 3.3 s: p_dyn = -3351.52378686 Pa, u = (-0.198315589354, -0.198315589354,
// -0.288569169871) m/s, du/dt = (-0.209225554881 (x and y alike), 0.168722040657) m/s^2;
// tolerance 1e-9 relative (the printed 12 digits)
TEST(FiniteDepth, PressureAndKinematicsAtAPointByHand) {
  const WaveField f = WaveField::FromParams(RegularAtDepth(25.0), 1);
  const Vec3 x(12.0, -4.0, -10.0);
  const double t = 3.3;
  EXPECT_NEAR(f.DynamicPressure(x, t), -3351.52378686, 1e-9 * 3351.5);
  const WaveField::Kinematics k = f.KinematicsAt(x, t);
  EXPECT_NEAR(k.velocity_mps.x(), -0.198315589354, 1e-9);
  EXPECT_NEAR(k.velocity_mps.y(), -0.198315589354, 1e-9);
  EXPECT_NEAR(k.velocity_mps.z(), -0.288569169871, 1e-9);
  EXPECT_NEAR(k.acceleration_mps2.x(), -0.209225554881, 1e-9);
  EXPECT_NEAR(k.acceleration_mps2.y(), -0.209225554881, 1e-9);
  EXPECT_NEAR(k.acceleration_mps2.z(), 0.168722040657, 1e-9);
  EXPECT_EQ(f.ParticleVelocity(x, t), k.velocity_mps);
  // the deep-water sea of the same wave is another sea (k 7 % smaller, another profile
  // and phase: 42 Pa away here, against the 1e-5 Pa tolerance above)
  SeaParams deep = RegularAtDepth(25.0);
  deep.depth_m.reset();
  EXPECT_GT(std::abs(WaveField::FromParams(deep, 1).DynamicPressure(x, t) + 3351.52378686), 20.0);
}

// oracle: where every component has k h >= kDeepWaterKh the finite-depth field is the
// deep-water field bit for bit (same path, same k), at any depth of the column
TEST(FiniteDepth, DeepEnoughIsDeepWaterBitForBit) {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.spreading_s = 4.0;
  p.directions = 5;
  SeaParams q = p;
  q.depth_m = 3000.0;  // the lowest component, 0.5 wp: k h = 47
  const WaveField deep = WaveField::FromParams(p, 3), finite = WaveField::FromParams(q, 3);
  for (const WaveComponent& c : finite.ComponentsAt(0.0))
    ASSERT_GE(c.wavenumber_rad_m * 3000.0, kDeepWaterKh);
  for (const Vec3& x : {Vec3(3, 4, -1), Vec3(-20, 7, -300), Vec3(5, 5, 0.5)}) {
    for (double t : {12.0, 100.5}) {
      EXPECT_EQ(deep.Pressure(x, t), finite.Pressure(x, t));
      EXPECT_EQ(deep.KinematicsAt(x, t).velocity_mps, finite.KinematicsAt(x, t).velocity_mps);
      EXPECT_EQ(deep.KinematicsAt(x, t).acceleration_mps2,
                finite.KinematicsAt(x, t).acceleration_mps2);
    }
  }
}

// oracle: linear potential flow over a flat seabed. A three-component sea at h = 20 m
// (periods 5, 8 and 12 s, k h = 3.2 .. 0.7, three headings), checked by central
// differences (step 0.02 m in space, 1e-4 s in time; truncation ~ (k d)^2 / 6 < 1e-5
// relative, rounding ~ 1e-16 p / d^2, both far under the tolerances):
// - Laplace: the dynamic pressure is harmonic, lap p = 0, to 1e-6 rho g a k^2
// - continuity: div u = 0, to 1e-6 a w k
// - Euler: du/dt (the field's acceleration) = -grad p / rho, to 1e-6 a w^2: this holds
//   only if k satisfies the dispersion relation
// - seabed: u_z(-h) = 0, to 1e-12 a w
// - free surface (z = 0): p_dyn = rho g eta (dynamic) to 1e-9 rho g a, u_z = d eta / dt
//   (kinematic) to 1e-6 a w
TEST(FiniteDepth, FieldIsPotentialFlowOverTheSeabed) {
  const double h = 20.0;
  std::vector<WaveComponent> cs;
  const double periods[] = {5.0, 8.0, 12.0}, headings[] = {0.3, 1.2, -0.8}, amps[] = {0.4, 1.0, 0.6};
  for (int i = 0; i < 3; ++i) {
    WaveComponent c;
    c.amplitude_m = amps[i];
    c.omega_rad_s = Omega(periods[i]);
    c.wavenumber_rad_m = Wavenumber(c.omega_rad_s, kG, h);
    c.direction_rad = headings[i];
    c.phase_rad = 0.7 * i;
    cs.push_back(c);
  }
  const WaveField f = WaveField::FromComponents(cs, kRho, kG, 0.0, h);
  const double a = 1.0, w = Omega(5.0), k = Wavenumber(w, kG, h);  // largest scales
  const double d = 0.02, dt = 1e-4, t = 17.3;
  const auto p = [&](const Vec3& x) { return f.DynamicPressure(x, t); };
  const auto u = [&](const Vec3& x) { return f.ParticleVelocity(x, t); };
  const Vec3 ex(d, 0, 0), ey(0, d, 0), ez(0, 0, d);
  for (const Vec3& x : {Vec3(3, -2, -1.5), Vec3(-11, 6, -9.0), Vec3(25, 14, -18.5)}) {
    const double lap = (p(x + ex) + p(x - ex) + p(x + ey) + p(x - ey) + p(x + ez) + p(x - ez) -
                        6.0 * p(x)) / (d * d);
    EXPECT_NEAR(lap, 0.0, 1e-6 * kRho * kG * a * k * k);
    const double div = ((u(x + ex) - u(x - ex)).x() + (u(x + ey) - u(x - ey)).y() +
                        (u(x + ez) - u(x - ez)).z()) / (2.0 * d);
    EXPECT_NEAR(div, 0.0, 1e-6 * a * w * k);
    const Vec3 grad_p(p(x + ex) - p(x - ex), p(x + ey) - p(x - ey), p(x + ez) - p(x - ez));
    const Vec3 accel = f.KinematicsAt(x, t).acceleration_mps2;
    EXPECT_NEAR((accel + grad_p / (2.0 * d * kRho)).norm(), 0.0, 1e-6 * a * w * w);
    const Vec3 dudt = (f.ParticleVelocity(x, t + dt) - f.ParticleVelocity(x, t - dt)) / (2 * dt);
    EXPECT_NEAR((accel - dudt).norm(), 0.0, 1e-6 * a * w * w);
  }
  for (const Vec3& x : {Vec3(0, 0, 0), Vec3(7, -3, 0), Vec3(-30, 12, 0)}) {
    EXPECT_NEAR(f.ParticleVelocity(Vec3(x.x(), x.y(), -h), t).z(), 0.0, 1e-12 * a * w);
    const double eta = f.Elevation(x.x(), x.y(), t);
    EXPECT_NEAR(f.DynamicPressure(x, t), kRho * kG * eta, 1e-9 * kRho * kG * a);
    const double deta_dt = (f.Elevation(x.x(), x.y(), t + dt) - f.Elevation(x.x(), x.y(), t - dt)) / (2 * dt);
    EXPECT_NEAR(f.ParticleVelocity(x, t).z(), deta_dt, 1e-6 * a * w);
  }
  // below the seabed the profiles are held at the seabed's values
  EXPECT_NEAR(f.DynamicPressure(Vec3(1, 2, -h - 0.5), t), f.DynamicPressure(Vec3(1, 2, -h), t),
              1e-9 * kRho * kG * a);
}

// oracle: the batch path is the single-point path at finite depth too (exact)
TEST(FiniteDepth, PressureAtEqualsPressure) {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.components = 16;
  p.depth_m = 25.0;
  const WaveField f = WaveField::FromParams(p, 3);
  std::vector<Vec3> pts;
  for (int i = 0; i < 50; ++i) pts.emplace_back(3.1 * i - 70, 1.7 * i - 40, 0.6 * i - 28);
  std::vector<double> out;
  for (double t : {4.0, 25.0}) {
    f.PressureAt(pts, t, out);
    for (std::size_t j = 0; j < pts.size(); ++j) EXPECT_EQ(out[j], f.Pressure(pts[j], t));
  }
}

}  // namespace
}  // namespace heavesim
