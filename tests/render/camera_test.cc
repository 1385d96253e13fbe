// Camera presets: names, and where each looks (oracle: the geometry of the presets).
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace heavesim::render {
namespace {

SceneSnapshot BoomToPort() {
  SceneSnapshot s;
  s.hull_position_m = {10, -5, 3};
  s.hull_cog_in_mesh_m = {0, 0, 5};
  s.crane_base_in_mesh_m = {0, 4, 5};
  s.boom_tip_m = {10, 7, 32};  // 12 m to port of the CoG
  s.load_position_m = {10, 7, 7};
  return s;
}

TEST(Camera, PresetNames) {
  EXPECT_EQ(CameraPresetNames(), (std::vector<std::string>{"side", "overview", "follow-load"}));
  for (const auto& n : CameraPresetNames()) EXPECT_NO_THROW(CheckCameraPreset(n));
  EXPECT_THROW(CheckCameraPreset("Side"), std::invalid_argument);
  EXPECT_THROW(MakeCamera("", BoomToPort()), std::invalid_argument);
}

TEST(Camera, SideLooksSquareToTheBoomPlane) {
  // boom to port (+y): the side camera sits ahead of the bow (+x), level, looking aft
  const Camera c = MakeCamera("side", BoomToPort());
  const Eigen::Vector3f d = UnitOr(c.target_m - c.eye_m);
  EXPECT_NEAR(d.x(), -1.0f, 0.01f);
  EXPECT_NEAR(d.y(), 0.0f, 1e-4f);
  EXPECT_GT(c.eye_m.x(), 50.0f);
}

TEST(Camera, FollowsTheHullYawAndTheLoad) {
  SceneSnapshot s = BoomToPort();
  // yaw the hull 90 degrees: the boom now points to -x in the world (tip moved with it)
  s.hull_orientation = {std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4)};
  s.boom_tip_m = {-2, -5, 32};
  const Camera c = MakeCamera("side", s);
  const Eigen::Vector3f d = UnitOr(c.target_m - c.eye_m);
  EXPECT_NEAR(d.y(), -1.0f, 0.01f);
  s.load_position_m = {-2, -5, 7};
  const Camera f = MakeCamera("follow-load", s);
  EXPECT_NEAR(f.target_m.x(), -2.0f, 1e-4f);
  EXPECT_NEAR(f.target_m.y(), -5.0f, 1e-4f);
  EXPECT_LT((f.eye_m - f.target_m).norm(), 40.0f);
}

}  // namespace
}  // namespace heavesim::render
