// Engine tests: the Bullet rope pendulum against closed forms.
#include "engine/engine.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace heavesim {
namespace {

constexpr double kG = 9.81;

EngineDef FixedCraneDef(double length_m, double alpha_deg) {
  EngineDef def;
  def.hull_fixed = true;
  def.hull_initial_pose.position_m = Vec3(0, 0, 0);
  def.boom_tip_from_cog_m = Vec3(0, 0, 40);
  def.payload_mass_kg = 1.0e4;
  def.payload_size_m = Vec3(0.2, 0.2, 0.2);  // near a point mass: I/(m L^2) ~ 1e-5
  def.rope_length_m = length_m;
  def.initial_alpha_rad = DegToRad(alpha_deg);
  def.gravity_mps2 = kG;
  def.time_step_s = 1e-3;
  return def;
}

// Times of upward zero crossings of alpha, linearly interpolated.
std::vector<double> UpwardCrossings(Engine& engine, double duration_s) {
  std::vector<double> crossings;
  double previous = SwingAnglesFromRope(engine.state().load.position_m - engine.state().boom_tip_m).alpha_rad;
  double t_prev = engine.state().time_s;
  while (engine.state().time_s < duration_s) {
    engine.Step();
    const auto& s = engine.state();
    const double a = SwingAnglesFromRope(s.load.position_m - s.boom_tip_m).alpha_rad;
    if (previous < 0.0 && a >= 0.0) crossings.push_back(t_prev + (s.time_s - t_prev) * (-previous) / (a - previous));
    previous = a;
    t_prev = s.time_s;
  }
  return crossings;
}

TEST(EngineTest, BulletIsDoublePrecision) {
  // Debian's bullet-float64: a float build would link and misbehave silently
  EXPECT_EQ(Engine::ScalarBytes(), 8);
  EXPECT_TRUE(Engine::LibraryLayoutAgrees());
}

TEST(EngineTest, SwingAnglesRoundTrip) {
  const SwingAngles a{0.3, -0.2};
  const SwingAngles b = SwingAnglesFromRope(RopeVectorFromAngles(25.0, a));
  EXPECT_NEAR(b.alpha_rad, a.alpha_rad, 1e-12);
  EXPECT_NEAR(b.beta_rad, a.beta_rad, 1e-12);
}

TEST(EngineTest, InitialPoseMatchesRequestedAngles) {
  EngineDef def = FixedCraneDef(25.0, 10.0);
  def.initial_beta_rad = DegToRad(-5.0);
  def.hull_initial_pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  Engine engine(def);
  const auto& s = engine.state();
  const Vec3 r = s.load.position_m - s.boom_tip_m;
  EXPECT_NEAR(r.norm(), 25.0, 1e-9);
  const SwingAngles a = SwingAnglesFromRope(r);
  EXPECT_NEAR(RadToDeg(a.alpha_rad), 10.0, 1e-9);
  EXPECT_NEAR(RadToDeg(a.beta_rad), -5.0, 1e-9);
}

TEST(EngineTest, SmallAnglePendulumPeriod) {
  // oracle: 2 pi sqrt(L/g); at 2 deg the finite-amplitude term (theta^2/16 = 8e-5)
  // and the load's own inertia (1e-5) sit well inside the 0.1 % the issue allows
  const double length = 25.0;
  Engine engine(FixedCraneDef(length, 2.0));
  const auto crossings = UpwardCrossings(engine, 65.0);
  ASSERT_GE(crossings.size(), 6u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double expected = 2.0 * kPi * std::sqrt(length / kG);
  EXPECT_NEAR(period / expected, 1.0, 1e-3);
}

TEST(EngineTest, RopeTensionAtRestIsWeight) {
  // oracle: a hanging load at rest, T = m g; 0.5 % tolerance per the issue
  Engine engine(FixedCraneDef(25.0, 0.0));
  for (int i = 0; i < 2000; ++i) engine.Step();
  EXPECT_NEAR(engine.state().rope_tension_N / (1.0e4 * kG), 1.0, 5e-3);
  EXPECT_NEAR(engine.state().rope_length_m, 25.0, 1e-6);
}

TEST(EngineTest, ElasticRopeTensionAtRestIsWeight) {
  EngineDef def = FixedCraneDef(25.0, 0.0);
  def.rope_axial_stiffness_N = 1.0e8;  // ~40 mm steel wire rope
  def.rope_axial_damping_ratio = 0.5;
  Engine engine(def);
  // it starts with its static stretch: no transient from the first step on
  engine.Step();
  EXPECT_NEAR(engine.state().rope_tension_N / (1.0e4 * kG), 1.0, 5e-3);
  for (int i = 0; i < 5000; ++i) engine.Step();
  EXPECT_NEAR(engine.state().rope_tension_N / (1.0e4 * kG), 1.0, 5e-3);
  // static stretch m g / (EA / L)
  EXPECT_NEAR(engine.state().rope_length_m - 25.0, 1.0e4 * kG * 25.0 / 1.0e8, 1e-4);
}

TEST(EngineTest, RopeAxialStepLimitIsWhereTheStepsAmplificationReachesOne) {
  // independent: the spectral radius of semi-implicit Euler's matrix on (x, v dt) for
  // x'' + 2 zeta w x' + w^2 x = 0, from Eigen's eigenvalues; 1e-3 either side of the limit
  auto radius = [](double w_dt, double zeta) {
    Eigen::Matrix2d a;
    a << 1.0 - w_dt * w_dt, 1.0 - 2.0 * zeta * w_dt, -w_dt * w_dt, 1.0 - 2.0 * zeta * w_dt;
    return a.eigenvalues().cwiseAbs().maxCoeff();
  };
  for (double zeta : {0.0, 0.05, 0.5, 1.0, 3.0}) {
    const double limit = RopeAxialStepLimit(zeta);
    EXPECT_LE(radius(0.999 * limit, zeta), 1.0 + 1e-12) << zeta;
    EXPECT_GT(radius(1.001 * limit, zeta), 1.0) << zeta;
  }
  EXPECT_DOUBLE_EQ(RopeAxialStepLimit(0.0), 2.0);
}

TEST(EngineTest, AnElasticRopeDivergesJustPastItsStepLimitAndHoldsJustBelow) {
  // Bullet's step is the semi-implicit Euler of RopeAxialStepLimit: a 0.01 mm pay-out step
  // rings the rope's axial mode (4 kN against a 98 kN weight: taut, linear), which decays
  // at 0.95 x the limit (|lambda| = 0.90 per step) and grows at 1.05 x (1.24 per step)
  for (double share : {0.95, 1.05}) {
    EngineDef def = FixedCraneDef(25.0, 0.0);
    def.rope_axial_damping_ratio = 0.05;
    def.time_step_s = 0.01;
    const double omega = share * RopeAxialStepLimit(0.05) / def.time_step_s;
    def.rope_axial_stiffness_N = omega * omega * def.payload_mass_kg * def.rope_length_m;
    Engine engine(def);
    EXPECT_NEAR(engine.state().rope_axial_mode_rad_s / omega, 1.0, 1e-12);
    EXPECT_NEAR(engine.state().rope_axial_step_ratio, share, 1e-12);
    engine.SetWinch(25.0 + 1e-5, 0.0);
    double late_swing_N = 0.0;
    for (int i = 0; i < 300 && std::isfinite(engine.state().rope_tension_N); ++i) {
      engine.Step();
      if (i >= 200) late_swing_N = std::max(late_swing_N, std::abs(engine.state().rope_tension_N - 1.0e4 * kG));
    }
    const double step_swing_N = def.rope_axial_stiffness_N / 25.0 * 1e-5;  // the first ring's size
    if (share < 1.0) EXPECT_LT(late_swing_N, 0.1 * step_swing_N);
    else EXPECT_TRUE(!(late_swing_N < 10.0 * step_swing_N)) << late_swing_N;  // NaN counts as grown
  }
}

TEST(EngineTest, FreeSwingEnergyDrift) {
  // a 10 deg swing of a rigid rope conserves energy; the issue allows 0.5 % drift over
  // 600 s, measured against the swing's own energy scale m g L (1 - cos a0)
  const double length = 25.0;
  const double alpha0 = DegToRad(10.0);
  Engine engine(FixedCraneDef(length, 10.0));
  const double e0 = engine.LoadEnergy();
  const double scale = 1.0e4 * kG * length * (1.0 - std::cos(alpha0));
  double worst = 0.0;
  while (engine.state().time_s < 600.0) {
    engine.Step();
    worst = std::max(worst, std::abs(engine.LoadEnergy() - e0));
  }
  EXPECT_LT(worst / scale, 5e-3);
}

TEST(EngineTest, WinchPaysOutAtCommandedSpeed) {
  Engine engine(FixedCraneDef(25.0, 0.0));
  double length = 25.0;
  const double speed = 0.2;
  for (int i = 0; i < 5000; ++i) {
    length += speed * 1e-3;
    engine.SetWinch(length, speed);
    engine.Step();
  }
  EXPECT_NEAR(engine.state().rope_length_m, 26.0, 1e-3);
  EXPECT_NEAR(engine.state().rope_rate_mps, speed, 1e-3);
  // constant pay-out speed: the load does not accelerate, tension stays m g
  EXPECT_NEAR(engine.state().rope_tension_N / (1.0e4 * kG), 1.0, 5e-3);
}

TEST(EngineTest, RopeGoesSlackWhenPaidOutFasterThanFreeFall) {
  Engine engine(FixedCraneDef(25.0, 0.0));
  // the winch jumps 1 m out: the load falls freely until the rope catches it
  engine.SetWinch(26.0, 0.0);
  engine.Step();
  EXPECT_NEAR(engine.state().rope_tension_N, 0.0, 1e-6);
  EXPECT_TRUE(engine.state().rope_slack);
  for (int i = 0; i < 100; ++i) engine.Step();
  // after 0.1 s of free fall the load has dropped g t^2 / 2
  EXPECT_NEAR(engine.state().rope_length_m - 25.0, 0.5 * kG * 0.101 * 0.101, 2e-3);
}

// A slack load flung over the boom tip: released at rest 5 m straight above it, it falls
// through the tip and the rope must catch it 5 m below, after a free fall of 10 m
// (t = sqrt(2 x 10 / g) = 1.43 s), then hold it there. Oracle: the geometry; 5 mm is the
// Baumgarte correction's residual after the catch (the rigid rope), and the static stretch
// m g l / EA plus the same for the elastic one.
void ExpectCaughtBelowTheTip(EngineDef def) {
  Engine engine(def);
  const double tip_z = engine.state().boom_tip_m.z();
  while (engine.state().time_s < 1.3) engine.Step();
  EXPECT_TRUE(engine.state().rope_slack);  // still falling freely
  while (engine.state().time_s < 8.0) engine.Step();
  const auto& s = engine.state();
  const double stretch = def.rope_axial_stiffness_N > 0 ? def.payload_mass_kg * kG * 5.0 / def.rope_axial_stiffness_N : 0.0;
  EXPECT_NEAR(s.rope_length_m, 5.0 + stretch, 5e-3);
  EXPECT_NEAR((s.load.position_m - s.boom_tip_m).norm(), 5.0 + stretch, 5e-3);
  EXPECT_LT(s.load.position_m.z(), tip_z - 4.9);  // below the tip, not falling on
  EXPECT_GT(s.rope_tension_N, 0.0);
}

TEST(EngineTest, ALoadFlungOverTheTipIsCaughtOnTheOtherSide) {
  ExpectCaughtBelowTheTip(FixedCraneDef(5.0, 180.0));
  EngineDef elastic = FixedCraneDef(5.0, 180.0);
  elastic.rope_axial_stiffness_N = 1.0e8;
  elastic.rope_axial_damping_ratio = 0.5;
  ExpectCaughtBelowTheTip(elastic);
}

}  // namespace
}  // namespace heavesim
