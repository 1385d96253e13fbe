// The winch drum as a joint of the engine: the drive's inertia reflected onto the rope,
// solved together with the rope and the load.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/engine.h"

namespace heavesim {
namespace {

constexpr double kG = 9.81;
// the default drive (src/drive/drive_params.h): J = 0.0525 kg m^2 at the motor, G = 40,
// r = 0.25 m, so the drum joint's mass is J G^2 / r^2 = 1344 kg
constexpr double kShaftInertia = 0.0525, kGear = 40.0, kRadius = 0.25;

EngineDef HangingLoad(double payload_kg, double ea_N) {
  EngineDef def;
  def.hull_fixed = true;
  def.boom_tip_from_cog_m = Vec3(0, 0, 40);
  def.payload_mass_kg = payload_kg;
  def.payload_size_m = Vec3(1, 1, 1);
  def.rope_length_m = 25.0;
  def.rope_axial_stiffness_N = ea_N;
  def.gravity_mps2 = kG;
  def.time_step_s = 1e-3;
  def.drum.reflected_mass_kg = kShaftInertia * kGear * kGear / (kRadius * kRadius);
  return def;
}

TEST(DrumTest, ReleasedDrumAcceleratesAsTheReflectedInertiaSays) {
  // no motor torque, no friction: the load's weight turns the drum. At the motor,
  // w' = (m g r / G) / (J + m r^2 / G^2); the rope pays out at w' r / G.
  for (double m : {1000.0, 5000.0}) {
    Engine engine(HangingLoad(m, 0.0));
    engine.SetWinchForce(0.0);
    const int steps = 500;
    for (int k = 0; k < steps; ++k) engine.Step();
    const double t = steps * 1e-3;
    const double motor_accel = engine.state().winch_rate_mps / t * kGear / kRadius;
    const double expected = (m * kG * kRadius / kGear) / (kShaftInertia + m * kRadius * kRadius / (kGear * kGear));
    // 0.5 %: the engine integrates a constant acceleration, so only round-off and the
    // constraint's drift correction separate it from the closed form
    EXPECT_NEAR(motor_accel, expected, 5e-3 * expected) << m << " kg";
    // the rope stays taut and carries m (g - a): the load follows the drum
    const double a = engine.state().winch_rate_mps / t;
    EXPECT_NEAR(engine.state().rope_tension_N, m * (kG - a), 5e-3 * m * kG) << m << " kg";
    EXPECT_NEAR(engine.state().rope_length_m, engine.state().winch_length_m, 1e-6);
  }
}

TEST(DrumTest, ElasticRopeReleasedDrumHasTheSameMeanAcceleration) {
  // the spring between drum and load oscillates, but the pair's centre of mass moves
  // as the rigid case: after 2 s the drum has gained (m g / (m + M)) t of speed within
  // the oscillation's share of it
  const double m = 1000.0;
  Engine engine(HangingLoad(m, 1.2e7));
  engine.SetWinchForce(0.0);
  const int steps = 2000;
  double mean_rate = 0.0;
  for (int k = 0; k < steps; ++k) {
    engine.Step();
    mean_rate += engine.state().winch_rate_mps * engine.state().time_s;
  }
  const double M = HangingLoad(m, 0.0).drum.reflected_mass_kg;
  const double a_expected = m * kG / (m + M);
  const double t = steps * 1e-3;
  // least-squares slope of rate against time through the origin: sum(v t) / sum(t^2)
  const double sum_t2 = t * t * t / 3.0 / 1e-3;
  EXPECT_NEAR(mean_rate / sum_t2, a_expected, 0.02 * a_expected);
}

TEST(DrumTest, AForceEqualToTheWeightHoldsTheLoad) {
  for (double ea : {0.0, 1.2e7}) {
    const double m = 1000.0;
    Engine engine(HangingLoad(m, ea));
    engine.SetWinchForce(-m * kG);
    for (int k = 0; k < 3000; ++k) engine.Step();
    EXPECT_NEAR(engine.state().winch_rate_mps, 0.0, 1e-6) << ea;
    EXPECT_NEAR(engine.state().rope_tension_N, m * kG, 1e-3 * m * kG) << ea;
  }
}

TEST(DrumTest, RopeGoesSlackWhenTheDrumOutrunsGravity) {
  // paying out faster than g: a rope cannot push, so the load falls freely behind the drum
  const double m = 1000.0;
  Engine engine(HangingLoad(m, 0.0));
  const double M = engine.has_drum() ? HangingLoad(m, 0.0).drum.reflected_mass_kg : 0.0;
  engine.SetWinchForce(2.0 * M * kG);  // alone: 2 g on the drum
  for (int k = 0; k < 200; ++k) engine.Step();
  EXPECT_TRUE(engine.state().rope_slack);
  EXPECT_LT(engine.state().rope_length_m, engine.state().winch_length_m);
  EXPECT_NEAR(engine.state().load_twist.linear_mps.z(), -kG * 0.2, 1e-3 * kG * 0.2);
}

TEST(DrumTest, KinematicAndDrumCommandsAreNotMixed) {
  Engine drum(HangingLoad(1000.0, 0.0));
  EXPECT_THROW(drum.SetWinch(25.0, 0.0), std::logic_error);
  EngineDef def = HangingLoad(1000.0, 0.0);
  def.drum = {};
  Engine kinematic(def);
  EXPECT_FALSE(kinematic.has_drum());
  EXPECT_THROW(kinematic.SetWinchForce(0.0), std::logic_error);
}

}  // namespace
}  // namespace heavesim
