// Snapshot helpers (oracle: the rotation matrix entries that sim/recorder.cc reads the
// angles back from, and the paper's crane geometry).
#include "render/snapshot_util.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/transforms.h"

namespace heavesim::render {
namespace {

TEST(SnapshotUtil, RollPitchYawRoundTripsThroughTheRecorderFormulas) {
  const double roll = 0.1, pitch = -0.2, yaw = 0.7;
  const Eigen::Matrix4f r = Rotation(FromRollPitchYaw(roll, pitch, yaw));
  auto at = [&](int row, int col) { return double(r(row, col)); };
  // sim/recorder.cc: pitch = asin(-r20), roll = atan2(r21, r22), yaw = atan2(r10, r00)
  EXPECT_NEAR(std::asin(-at(2, 0)), pitch, 1e-6);
  EXPECT_NEAR(std::atan2(at(2, 1), at(2, 2)), roll, 1e-6);
  EXPECT_NEAR(std::atan2(at(1, 0), at(0, 0)), yaw, 1e-6);
}

TEST(SnapshotUtil, CraneBaseUnderTheTipInsideTheDeck) {
  const Vec3d base = CraneBaseOnDeck({0, 12, 34}, 40, 16, 5);
  EXPECT_DOUBLE_EQ(base.x, 0);
  EXPECT_DOUBLE_EQ(base.y, 4);
  EXPECT_DOUBLE_EQ(base.z, 5);
  const Vec3d bow = CraneBaseOnDeck({30, -2, 30}, 40, 16, 5);
  EXPECT_DOUBLE_EQ(bow.x, 16);
  EXPECT_DOUBLE_EQ(bow.y, -2);
}

}  // namespace
}  // namespace heavesim::render
