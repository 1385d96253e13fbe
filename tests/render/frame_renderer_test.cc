// FrameRenderer on a known pose, checked on its pixels (oracle: the camera's own
// projection of the load, and the sky and sea colours of the shaders).
#include "render/frame_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "render/camera.h"
#include "render/overlay.h"

// LeakSanitizer (CI runs the suite with detect_leaks=1): Mesa's OSMesa keeps a few hundred
// bytes of framebuffer bookkeeping until exit. Only its own allocations are suppressed.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace heavesim::render {
namespace {

// the paper's Case 1 at rest: CoG 3 m above still water, boom tip (0, 12, 34) in the
// hull frame, 25 m of rope, the load hanging plumb over the port side
SceneSnapshot KnownPose() {
  SceneSnapshot s;
  s.time_s = 12.5;
  s.hull_position_m = {0, 0, 3};
  s.hull_cog_in_mesh_m = {0, 0, 5};
  s.crane_base_in_mesh_m = {0, 4, 5};
  s.boom_tip_m = {0, 12, 32};
  s.load_position_m = {0, 12, 7};
  s.rope_length_m = 25;
  s.load_error_m = 0.0123;
  s.has_load_error = true;
  return s;
}

double FlatSea(double, double) { return 0.0; }
double SwellSea(double x, double y) { return 0.8 * std::cos(0.06 * x + 0.03 * y); }

RenderSettings Small(const std::string& camera) {
  RenderSettings r;
  r.width_px = 480;
  r.height_px = 270;
  r.camera = camera;
  return r;
}

struct Pixel {
  int r, g, b;
};
Pixel At(const FrameRenderer& f, int x, int y) {
  const uint8_t* p = &f.rgb()[(static_cast<std::size_t>(y) * f.width() + x) * 3];
  return {p[0], p[1], p[2]};
}
bool IsOrange(Pixel p) { return p.r > 170 && p.g > 40 && p.g < 170 && p.b < 80 && p.r - p.b > 120; }
// orange in the shade too: red over green over blue, well apart
bool HasOrangeHue(Pixel p) { return p.r > p.g && p.g > p.b && p.r - p.b > 60; }

TEST(FrameRenderer, LoadShowsItsColourWhereItProjects) {
  for (const std::string camera : {"side", "overview", "follow-load"}) {
    FrameRenderer renderer(Small(camera));
    const SceneSnapshot scene = KnownPose();
    renderer.Draw(scene, SwellSea);
    double x = 0, y = 0;
    ASSERT_TRUE(renderer.Project(scene.load_position_m, &x, &y)) << camera;
    ASSERT_GT(x, 0);
    ASSERT_LT(x, renderer.width());
    ASSERT_GT(y, 0);
    ASSERT_LT(y, renderer.height());
    // the load's centre and its neighbours: a 2 m box is a few pixels wide even far away
    int orange = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) orange += IsOrange(At(renderer, int(x) + dx, int(y) + dy));
    const Pixel c = At(renderer, int(x), int(y));
    EXPECT_GE(orange, 7) << camera << ": centre pixel " << c.r << "," << c.g << "," << c.b;
  }
}

TEST(FrameRenderer, TheSubmergedPartOfTheLoadIsTintedAndSeenThroughTheSea) {
  // the 2 m load half under a flat sea: above the waterline its own orange, below it
  // the underwater tint blended over the sea, so neither orange nor the bare sea beside
  // it (oracle: the shaders' colours, at the camera's projection of points on the load)
  FrameRenderer renderer(Small("side"));
  SceneSnapshot scene = KnownPose();
  scene.load_position_m = {0, 12, 0.0};
  renderer.Draw(scene, FlatSea);
  double xd = 0, yd = 0, xw = 0, yw = 0, xs = 0, ys = 0;
  ASSERT_TRUE(renderer.Project({0, 12 - 1.0, 0.6}, &xd, &yd));   // dry: the face towards the camera
  ASSERT_TRUE(renderer.Project({0, 12 - 1.0, -0.6}, &xw, &yw));  // wet: the same face under water
  ASSERT_TRUE(renderer.Project({6, 12 - 1.0, 0.0}, &xs, &ys));   // the sea beside the load
  const Pixel dry = At(renderer, int(xd), int(yd));
  const Pixel wet = At(renderer, int(xw), int(yw));
  const Pixel sea = At(renderer, int(xs), int(ys) + 3);
  EXPECT_TRUE(HasOrangeHue(dry)) << dry.r << "," << dry.g << "," << dry.b;
  EXPECT_FALSE(HasOrangeHue(wet)) << wet.r << "," << wet.g << "," << wet.b;
  // bluer than the dry face, and not the sea's own colour (the load shows through)
  EXPECT_GT(wet.b - wet.r, dry.b - dry.r + 60) << wet.r << "," << wet.g << "," << wet.b;
  const int from_sea = std::abs(wet.r - sea.r) + std::abs(wet.g - sea.g) + std::abs(wet.b - sea.b);
  EXPECT_GT(from_sea, 30) << "wet " << wet.r << "," << wet.g << "," << wet.b << " sea " << sea.r << "," << sea.g
                          << "," << sea.b;
  // all dry: no tint anywhere on it
  scene.load_position_m = {0, 12, 7};
  renderer.Draw(scene, FlatSea);
  double x = 0, y = 0;
  ASSERT_TRUE(renderer.Project({0, 12 - 1.0, 6.4}, &x, &y));
  EXPECT_TRUE(HasOrangeHue(At(renderer, int(x), int(y))));
}

TEST(FrameRenderer, SkyAboveTheHorizonSeaBelow) {
  FrameRenderer renderer(Small("side"));
  renderer.Draw(KnownPose(), FlatSea);
  // a point high in the sky straight ahead, and one on the water in front of the camera
  const Camera cam = MakeCamera("side", KnownPose());
  const Eigen::Vector3f ahead = UnitOr(cam.target_m - cam.eye_m);
  const Eigen::Vector3f sky = cam.eye_m + ahead * 500.0f + Eigen::Vector3f{0, 0, 150};
  // 50 m ahead and 25 m to the left: open water off the bow, inside the field of view
  const Eigen::Vector3f level = UnitOr(Eigen::Vector3f{ahead.x(), ahead.y(), 0});
  const Eigen::Vector3f left = Eigen::Vector3f::UnitZ().cross(level);
  const Eigen::Vector3f water = cam.eye_m + level * 50.0f + left * 25.0f - Eigen::Vector3f{0, 0, cam.eye_m.z()};
  double sx, sy, wx, wy;
  ASSERT_TRUE(renderer.Project({sky.x(), sky.y(), sky.z()}, &sx, &sy));
  ASSERT_TRUE(renderer.Project({water.x(), water.y(), water.z()}, &wx, &wy));
  ASSERT_GT(sy, 0);
  ASSERT_LT(wy, renderer.height());
  ASSERT_GT(wx, 0);
  EXPECT_LT(sy, wy);
  const Pixel s = At(renderer, renderer.width() - 20, 10);  // top right: clear of the overlay
  EXPECT_GT(s.b, 150);
  EXPECT_GT(s.b, s.r + 30);
  EXPECT_GE(s.b, s.g);
  const Pixel s2 = At(renderer, int(sx), int(sy));
  EXPECT_GT(s2.b, s2.r + 30);
  // the sea: blue-green and darker than the sky
  const Pixel w = At(renderer, int(wx), int(wy));
  EXPECT_GT(w.b, w.r);
  EXPECT_LT(w.r + w.g + w.b, s.r + s.g + s.b);
}

TEST(FrameRenderer, FrameIsNotBlankAndRepeats) {
  FrameRenderer renderer(Small("overview"));
  renderer.Draw(KnownPose(), SwellSea);
  const std::vector<uint8_t> first = renderer.rgb();
  ASSERT_EQ(first.size(), 480u * 270u * 3u);
  std::set<uint32_t> colours;
  for (std::size_t i = 0; i < first.size(); i += 3)
    colours.insert(uint32_t(first[i]) << 16 | uint32_t(first[i + 1]) << 8 | first[i + 2]);
  EXPECT_GT(colours.size(), 500u);
  // the same snapshot gives the same bytes (llvmpipe is deterministic), with the sea
  // sampled by one thread or two
  renderer.Draw(KnownPose(), SwellSea);
  EXPECT_EQ(first, renderer.rgb());
  RenderSettings two = Small("overview");
  two.sea_threads = 2;
  FrameRenderer parallel(two);
  parallel.Draw(KnownPose(), SwellSea);
  EXPECT_EQ(first, parallel.rgb());
}

TEST(FrameRenderer, SeaCellsOutOfViewAreLeftOutWithoutChangingAPixel) {
  // the swell is 0.8 m high: with that bound the cells out of view are neither sampled nor
  // drawn; with 0 every cell is; with a bound below the swell the renderer notices and
  // draws every cell. All three must give the same bytes, from every camera.
  for (const char* camera : {"side", "overview", "follow-load"}) {
    RenderSettings all = Small(camera), culled = Small(camera), too_low = Small(camera);
    all.sea_height_bound_m = 0.0;
    culled.sea_height_bound_m = 0.8;
    too_low.sea_height_bound_m = 0.1;
    FrameRenderer a(all), c(culled), t(too_low);
    a.Draw(KnownPose(), SwellSea);
    c.Draw(KnownPose(), SwellSea);
    t.Draw(KnownPose(), SwellSea);
    EXPECT_EQ(a.rgb(), c.rgb()) << camera;
    EXPECT_EQ(a.rgb(), t.rgb()) << camera;
    EXPECT_EQ(a.drawn_triangle_count(), a.triangle_count()) << camera;
    EXPECT_EQ(t.drawn_triangle_count(), t.triangle_count()) << camera;
    EXPECT_LT(c.drawn_triangle_count(), c.triangle_count()) << camera;
  }
}

TEST(FrameRenderer, RgbaIsTheRgbFrameWithAlpha) {
  FrameRenderer renderer(Small("side"));
  renderer.Draw(KnownPose(), SwellSea);
  const std::vector<uint8_t>& rgba = renderer.rgba();
  const std::vector<uint8_t>& rgb = renderer.rgb();
  ASSERT_EQ(rgba.size(), 480u * 270u * 4u);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < 480u * 270u; ++k)
    for (int c = 0; c < 3; ++c) differ += rgba[4 * k + c] != rgb[3 * k + c];
  EXPECT_EQ(differ, 0u);
}

TEST(FrameRenderer, OverlayWritesWhiteTextTopLeft) {
  RenderSettings settings = Small("side");
  FrameRenderer with(settings);
  settings.overlay = false;
  FrameRenderer without(settings);
  with.Draw(KnownPose(), FlatSea);
  without.Draw(KnownPose(), FlatSea);
  int white = 0, differ = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 200; ++x) {
      const Pixel a = At(with, x, y), b = At(without, x, y);
      white += a.r == 255 && a.g == 255 && a.b == 255;
      differ += a.r != b.r || a.g != b.g || a.b != b.b;
    }
  EXPECT_GT(white, 100);
  EXPECT_GT(differ, 1000);
  const auto lines = OverlayLines(KnownPose());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t = 12.50 s");
  EXPECT_EQ(lines[1], "rope length = 25.00 m");
  EXPECT_EQ(lines[2], "compensation error d = +0.012 m");
}

TEST(FrameRenderer, OverlayShowsTheTensionAndSlack) {
  SceneSnapshot scene = KnownPose();
  scene.has_rope_tension = true;
  scene.rope_tension_N = 9810.0;
  auto lines = OverlayLines(scene);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[3], "rope tension T = 9.8 kN");
  scene.rope_tension_N = 120.0;
  scene.rope_slack = true;
  lines = OverlayLines(scene);
  EXPECT_EQ(lines[3], "rope tension T = 0.1 kN  SLACK");
}

TEST(FrameRenderer, HullMeshFromFileAndPng) {
  RenderSettings settings = Small("side");
  settings.hull_mesh_path = HEAVESIM_SOURCE_DIR "/assets/hull/raked_barge.obj";
  settings.msaa_samples = 4;
  FrameRenderer renderer(settings);
  renderer.Draw(KnownPose(), SwellSea);
  const auto path = std::filesystem::temp_directory_path() / "heavesim_render_test_frame.png";
  std::string error;
  ASSERT_TRUE(renderer.WritePng(path.string(), &error)) << error;
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {0};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, head));
  EXPECT_EQ((head[16] << 24 | head[17] << 16 | head[18] << 8 | head[19]), 480);
  EXPECT_EQ((head[20] << 24 | head[21] << 16 | head[22] << 8 | head[23]), 270);
  std::filesystem::remove(path);
  EXPECT_FALSE(renderer.WritePng("/nonexistent-dir/x.png", &error));
  EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos);
}

TEST(FrameRenderer, BadSettingsSayWhat) {
  try {
    FrameRenderer renderer(Small("top"));
    FAIL() << "unknown camera accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'top'"), std::string::npos) << what;
    for (const auto& name : CameraPresetNames()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
  RenderSettings settings = Small("side");
  settings.hull_mesh_path = "/nonexistent/hull.obj";
  EXPECT_THROW(FrameRenderer{settings}, std::runtime_error);
  settings = Small("side");
  settings.width_px = 4;
  EXPECT_THROW(FrameRenderer{settings}, std::invalid_argument);
}

}  // namespace
}  // namespace heavesim::render
