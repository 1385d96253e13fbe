// The look of a frame on a known pose, checked on its pixels: the sun's shadow of the
// pedestal on the deck, the hull's waterline at a known calm-sea draft, and frames that
// depend on their own snapshot only. Oracles: the camera's projection of points whose
// place follows from the geometry (the pose, the sun's direction), and the same frame
// drawn again.
#include "render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace heavesim::render {
namespace {

// the paper's Case 1 at rest: the 40 x 16 x 5 m box hull, its CoG 3 m above still water
// (keel at -2 m, deck at +3 m: a 2 m draft), the pedestal's foot on deck at (0, 4)
SceneSnapshot CalmPose() {
  SceneSnapshot s;
  s.time_s = 5.0;
  s.hull_position_m = {0, 0, 3};
  s.hull_cog_in_mesh_m = {0, 0, 5};
  s.crane_base_in_mesh_m = {0, 4, 5};
  s.boom_tip_m = {0, 12, 32};
  s.load_position_m = {0, 12, 7};
  s.rope_length_m = 25;
  return s;
}

double FlatSea(double, double) { return 0.0; }

struct Pixel {
  int r = 0, g = 0, b = 0;
  int sum() const { return r + g + b; }
};

Pixel At(const FrameRenderer& f, const Vec3d& world_m) {
  double x = 0, y = 0;
  EXPECT_TRUE(f.Project(world_m, &x, &y));
  const int i = int(x), j = int(y);
  EXPECT_TRUE(i >= 0 && i < f.width() && j >= 0 && j < f.height()) << world_m.x << "," << world_m.y << "," << world_m.z;
  const uint8_t* p = &f.rgb()[(static_cast<std::size_t>(j) * f.width() + i) * 3];
  return {p[0], p[1], p[2]};
}

RenderSettings Settings() {
  RenderSettings r;
  r.width_px = 640;
  r.height_px = 360;
  r.overlay = false;
  return r;
}

TEST(FrameLook, ThePedestalShadowsTheDeckWhereTheSunProjectsIt) {
  FrameRenderer renderer(Settings());
  renderer.Draw(CalmPose(), FlatSea);
  // a point on the pedestal's axis 3 m above the deck (z = 3) falls on the deck along the
  // sun's rays; the same deck 4.75 m across is in the sun (the pedestal is 3.4 m wide)
  const Vec3d sun = SunDirection();
  const double h_m = 3.0;
  const Vec3d shade{0 - h_m * sun.x / sun.z, 4 - h_m * sun.y / sun.z, 3.0};
  const Vec3d sunlit{shade.x, shade.y - 4.75, 3.0};
  const Pixel in_shade = At(renderer, shade), in_sun = At(renderer, sunlit);
  EXPECT_LT(in_shade.sum(), 0.75 * in_sun.sum()) << "shade " << in_shade.r << "," << in_shade.g << "," << in_shade.b
                                                  << " sun " << in_sun.r << "," << in_sun.g << "," << in_sun.b;
  // the deck's grey in both: a shadow dims the sun, it does not tint
  EXPECT_LT(std::abs(in_shade.r - in_shade.b), 40);
  EXPECT_LT(std::abs(in_sun.r - in_sun.b), 40);
  // the same deck point with the pedestal moved aft out of the way is in the sun
  SceneSnapshot moved = CalmPose();
  moved.crane_base_in_mesh_m = {-14, 4, 5};
  moved.boom_tip_m = {-14, 12, 32};
  moved.load_position_m = {-14, 12, 7};
  renderer.Draw(moved, FlatSea);
  const Pixel unshaded = At(renderer, shade);
  EXPECT_GT(unshaded.sum(), in_shade.sum() + 60) << unshaded.r << "," << unshaded.g << "," << unshaded.b;
}

TEST(FrameLook, TheHullBelowTheWaterlineDiffersFromAboveIt) {
  // the side camera looks at the bow (x = +20 m) from ahead: above the 2 m draft the
  // bow's red, below it the hull seen through the sea, darker and bluer, fading with depth
  FrameRenderer renderer(Settings());
  renderer.Draw(CalmPose(), FlatSea);
  const Pixel dry = At(renderer, {20, 0, 1.2});
  const Pixel wet = At(renderer, {20, 0, -0.4});
  const Pixel deep = At(renderer, {20, 0, -1.7});
  EXPECT_GT(dry.r, dry.g + 50) << dry.r << "," << dry.g << "," << dry.b;
  EXPECT_GT(dry.r, dry.b + 50) << dry.r << "," << dry.g << "," << dry.b;
  EXPECT_LT(wet.r, wet.b) << wet.r << "," << wet.g << "," << wet.b;
  EXPECT_GT(std::abs(wet.r - dry.r) + std::abs(wet.g - dry.g) + std::abs(wet.b - dry.b), 80);
  // the submerged bow shows through: it is not the bare sea beside the hull on that row
  double x = 0, y = 0;
  ASSERT_TRUE(renderer.Project({20, -8, -0.4}, &x, &y));
  double x_right = 0, y_right = 0;
  ASSERT_TRUE(renderer.Project({20, 8, -0.4}, &x_right, &y_right));
  const int beside = int(std::min(x, x_right)) - 8;
  ASSERT_GT(beside, 0);
  const uint8_t* p = &renderer.rgb()[(static_cast<std::size_t>(int(y)) * renderer.width() + beside) * 3];
  const Pixel sea{p[0], p[1], p[2]};
  EXPECT_GT(std::abs(wet.r - sea.r) + std::abs(wet.g - sea.g) + std::abs(wet.b - sea.b), 20)
      << "wet " << wet.r << "," << wet.g << "," << wet.b << " sea " << sea.r << "," << sea.g << "," << sea.b;
  // deeper, nearer the sea's own colour than just below the surface
  auto from_sea = [&](Pixel q) { return std::abs(q.r - sea.r) + std::abs(q.g - sea.g) + std::abs(q.b - sea.b); };
  EXPECT_LT(from_sea(deep), from_sea(wet));
  // out of the water (the hull lifted 3 m), the same point of the bow is its dry red
  SceneSnapshot lifted = CalmPose();
  lifted.hull_position_m.z += 3;
  lifted.boom_tip_m.z += 3;
  lifted.load_position_m.z += 3;
  renderer.Draw(lifted, FlatSea);
  const Pixel lifted_point = At(renderer, {20, 0, -0.4 + 3});
  EXPECT_GT(lifted_point.r, lifted_point.b + 50) << lifted_point.r << "," << lifted_point.g << "," << lifted_point.b;
}

TEST(FrameLook, AFrameDependsOnItsOwnSnapshotOnly) {
  // the shadow casters and the sea patch are set anew every frame: a frame drawn after another
  // pose is byte for byte the frame of a fresh renderer, from every camera
  auto swell = [](double x, double y) { return 0.9 * std::cos(0.07 * x + 0.02 * y) + 0.3 * std::sin(0.21 * y); };
  for (const char* camera : {"side", "overview", "follow-load"}) {
    RenderSettings settings = Settings();
    settings.camera = camera;
    FrameRenderer fresh(settings), used(settings);
    fresh.Draw(CalmPose(), swell);
    SceneSnapshot other = CalmPose();
    other.hull_position_m = {30, -10, 2};
    other.load_position_m = {30, 2, 0.2};
    other.boom_tip_m = {30, 2, 31};
    used.Draw(other, FlatSea);
    used.Draw(CalmPose(), swell);
    EXPECT_EQ(fresh.rgb(), used.rgb()) << camera;
  }
}

}  // namespace
}  // namespace heavesim::render
