// The drive-sizing rule (sim/sizing.h) on a reference whose peaks are known in closed form.
#include "sim/sizing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/scenario_loader.h"

namespace heavesim {
namespace {

Scenario Defaults() {
  ScenarioLoad load = LoadScenarioFromString("control: {controller: mptp}\n", "size.yaml");
  EXPECT_TRUE(load.ok());
  return *load.scenario;
}

// l(t) = 25 + A sin(w t) at the control period, 60 s
PassiveRecord Sinusoid(const Scenario& s, double amplitude_m, double w_radps) {
  PassiveRecord r;
  const double T = s.control.period_s;
  for (int n = 0; n <= static_cast<int>(60.0 / T); ++n) r.reference_m.push_back(25.0 + amplitude_m * std::sin(w_radps * n * T));
  return r;
}

const SizingLine& Line(const SizingReport& r, const std::string& what) {
  for (const SizingLine& l : r.lines)
    if (l.what == what) return l;
  throw std::runtime_error("no line " + what);
}

TEST(SizingTest, SinusoidalReferenceGivesItsClosedFormPeaks) {
  // oracle: v = A w cos, a = -A w^2 sin; at the motor the torque is
  //   T_e = J k a - T_L + b k v,  k = G / r,  T_L = m g r / (G eta)
  // whose peak magnitude is T_L + k sqrt((J A w^2)^2 + (b A w)^2). Tolerance 1e-3:
  // central differences at w T = 0.0083 err by (w T)^2 / 6 ~ 1e-5, and the samples
  // pass within w T / 2 of each peak, 1 - cos(0.004) ~ 1e-5.
  const Scenario s = Defaults();
  const double A = 0.8, w = 0.83;  // 0.66 m/s, inside |W| <= 1 m/s
  const SizingReport r = SizeDriveForSea(s, Sinusoid(s, A, w));
  const DriveParams& d = s.drive;
  const double k = d.winch.gear_ratio / d.winch.drum_radius_m;
  const double j = ShaftInertia(d.winch, d.motor.rotor_inertia_kgm2);
  const double kt = 1.5 * d.motor.pole_pairs * d.motor.psi_f_Wb;
  const double load_torque = s.payload.mass_kg * s.sea.gravity_mps2 * d.winch.drum_radius_m / d.winch.gear_ratio;
  const double torque = load_torque + k * std::hypot(j * A * w * w, d.winch.viscous_friction_Nmsprad * A * w);
  EXPECT_NEAR(Line(r, "rope speed").sea_need, A * w, 1e-3 * A * w);
  EXPECT_NEAR(Line(r, "rope acceleration").sea_need, A * w * w, 1e-3 * A * w * w);
  EXPECT_NEAR(Line(r, "motor torque").sea_need, torque, 1e-3 * torque);
  EXPECT_NEAR(Line(r, "motor current").sea_need, torque / kt, 1e-3 * torque / kt);
  EXPECT_NEAR(r.hover_current_A, load_torque / kt, 1e-12);
  // within the W limit nothing is clipped here
  EXPECT_DOUBLE_EQ(Line(r, "rope speed").need, Line(r, "rope speed").sea_need);
  EXPECT_TRUE(r.Warnings().empty());
}

TEST(SizingTest, SpeedBeyondTheLimitIsClippedAndWarned) {
  // 2 m/s of rope against Formula 37's 1 m/s: within W the speed is the limit, and the
  // drive cannot follow the sea (a warning naming control.speed_max_mps)
  const Scenario s = Defaults();
  const SizingReport r = SizeDriveForSea(s, Sinusoid(s, 2.4, 0.83));
  EXPECT_NEAR(Line(r, "rope speed").need, s.control.speed_max_mps, 1e-12);
  EXPECT_GT(Line(r, "rope speed").sea_need, 1.9);
  ASSERT_FALSE(r.Warnings().empty());
  EXPECT_NE(r.Warnings().front().find("control.speed_max_mps"), std::string::npos) << r.Warnings().front();
}

TEST(SizingTest, VoltageLimitedSpeedMeetsTheInverterLimit) {
  // oracle: at the reported speed, hoisting the weight, |u| = V_dc / sqrt(3)
  const Scenario s = Defaults();
  const SizingReport r = SizeDriveForSea(s, Sinusoid(s, 0.8, 0.83));
  const DriveParams& d = s.drive;
  const double w = -Line(r, "rope speed").capability * d.winch.gear_ratio / d.winch.drum_radius_m;
  const double i = -r.hover_current_A;
  const double w_e = d.motor.pole_pairs * w;
  const double u = std::hypot(d.motor.electrical.R_s_ohm * i + w_e * d.motor.psi_f_Wb, w_e * d.motor.electrical.L_q_H * i);
  EXPECT_NEAR(u, VoltageLimit(d), 1e-6 * VoltageLimit(d));
}

TEST(SizingTest, SizedOnlyWhenEveryMarginReachesTheRule) {
  const Scenario s = Defaults();
  const SizingReport gentle = SizeDriveForSea(s, Sinusoid(s, 0.8, 0.83));
  EXPECT_TRUE(gentle.sized()) << gentle.Table();
  Scenario weak = s;
  weak.drive.inverter.current_limit_A = 30.0;  // 1.15 x the 26.2 A hover current
  EXPECT_FALSE(SizeDriveForSea(weak, Sinusoid(weak, 0.8, 0.83)).sized());
}

}  // namespace
}  // namespace heavesim
