// Engine state set between steps (engine_set.cc) against engines built in that state:
// a differential test, the constructor being the oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/engine.h"

namespace heavesim {
namespace {

EngineDef SwingingCrane(double length_m, double ea_N) {
  EngineDef def;
  def.hull_fixed = true;
  def.boom_tip_from_cog_m = Vec3(0, 12, 30);
  def.payload_mass_kg = 1.0e4;
  def.rope_length_m = length_m;
  def.rope_axial_stiffness_N = ea_N;
  def.initial_alpha_rad = 0.1;
  def.initial_beta_rad = -0.05;
  return def;
}

void ExpectSameBodies(const EngineState& a, const EngineState& b, double tol) {
  EXPECT_LE((a.hull_cog.position_m - b.hull_cog.position_m).norm(), tol);
  EXPECT_LE((a.boom_tip_m - b.boom_tip_m).norm(), tol);
  EXPECT_LE((a.load.position_m - b.load.position_m).norm(), tol);
  EXPECT_LE((a.load_twist.linear_mps - b.load_twist.linear_mps).norm(), tol);
  EXPECT_NEAR(a.rope_length_m, b.rope_length_m, tol);
  EXPECT_NEAR(a.winch_length_m, b.winch_length_m, tol);
  EXPECT_NEAR(a.rope_tension_N, b.rope_tension_N, tol * 1e4);
}

TEST(EngineSet, PaidOutIsTheEngineBuiltWithThatRope) {
  for (double ea : {0.0, 2.0e8}) {
    Engine built(SwingingCrane(30.0, ea));
    Engine set(SwingingCrane(25.0, ea));
    set.SetPaidOut(30.0);
    ExpectSameBodies(built.state(), set.state(), 0.0);
    for (int i = 0; i < 2000; ++i) {
      built.SetWinch(30.0, 0.0);
      set.SetWinch(30.0, 0.0);
      built.Step();
      set.Step();
    }
    ExpectSameBodies(built.state(), set.state(), 0.0);
  }
}

TEST(EngineSet, HullPoseIsTheEngineBuiltThereWithTheSameSwing) {
  // the constructor takes the swing angles in the world frame; the setter keeps the rope's
  // world direction: both put the load at the same place
  Pose pose;
  pose.position_m = Vec3(3.0, -4.0, 1.5);
  pose.orientation = Quat(Eigen::AngleAxisd(0.08, Vec3::UnitX()) * Eigen::AngleAxisd(-0.03, Vec3::UnitY()));
  EngineDef there = SwingingCrane(25.0, 0.0);
  there.hull_initial_pose = pose;
  Engine built(there);
  Engine set(SwingingCrane(25.0, 0.0));
  set.SetHullPose(pose);
  ExpectSameBodies(built.state(), set.state(), 1e-12);
  EXPECT_LE(built.state().hull_cog.orientation.angularDistance(set.state().hull_cog.orientation), 1e-12);
  for (int i = 0; i < 3000; ++i) {
    built.Step();
    set.Step();
  }
  // the joint's twist about the rope (unseen by a point load) may differ: rounding only
  ExpectSameBodies(built.state(), set.state(), 1e-9);
}

TEST(EngineSet, HullTwistMovesTheNextStep) {
  EngineDef def = SwingingCrane(25.0, 0.0);
  def.hull_fixed = false;
  Engine e(def);
  Twist twist;
  twist.linear_mps = Vec3(1.5, 0.0, 0.0);
  twist.angular_rad_s = Vec3(0.0, 0.0, 0.02);
  const Vec3 start = e.state().hull_cog.position_m;
  e.SetHullTwist(twist);
  EXPECT_EQ(e.state().hull_twist.linear_mps, twist.linear_mps);
  EXPECT_EQ(e.state().hull_twist.angular_rad_s, twist.angular_rad_s);
  const Vec3 tip = e.state().boom_tip_m - e.state().hull_cog.position_m;
  EXPECT_LE((e.state().boom_tip_velocity_mps - (twist.linear_mps + twist.angular_rad_s.cross(tip))).norm(), 1e-12);
  EXPECT_EQ(e.state().hull_acceleration_mps2, Vec3::Zero());  // a set is not an acceleration
  e.Step();
  // one step at 1.5 m/s: 1.5 mm east (the hull's weight and no buoyancy pull it down only)
  EXPECT_NEAR(e.state().hull_cog.position_m.x() - start.x(), 1.5e-3, 1e-6);
}

TEST(EngineSet, BadValuesAreRefusedAndChangeNothing) {
  Engine e(SwingingCrane(25.0, 0.0));
  const EngineState before = e.state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pose pose;
  pose.position_m = Vec3(nan, 0, 0);
  EXPECT_THROW(e.SetHullPose(pose), std::invalid_argument);
  pose.position_m = Vec3::Zero();
  pose.orientation = Quat(2.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(e.SetHullPose(pose), std::invalid_argument);
  Twist twist;
  twist.angular_rad_s = Vec3(0, nan, 0);
  EXPECT_THROW(e.SetHullTwist(twist), std::invalid_argument);
  EXPECT_THROW(e.SetPaidOut(0.0), std::invalid_argument);
  EXPECT_THROW(e.SetPaidOut(nan), std::invalid_argument);
  ExpectSameBodies(before, e.state(), 0.0);
  EXPECT_EQ(before.hull_cog.orientation.coeffs(), e.state().hull_cog.orientation.coeffs());
}

}  // namespace
}  // namespace heavesim
