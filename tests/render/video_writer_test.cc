// VideoWriter: a two-second clip read back through libavformat (ProbeVideo).
#include "render/video_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "render/frame_renderer.h"

namespace heavesim::render {
namespace {

TEST(VideoWriter, TwoSecondsAt30FpsIsSixtyH264Frames) {
  RenderSettings settings;
  settings.width_px = 320;
  settings.height_px = 240;
  settings.camera = "follow-load";
  FrameRenderer renderer(settings);
  const auto path = std::filesystem::temp_directory_path() / "heavesim_video_test.mp4";
  {
    VideoWriter video(path.string(), 320, 240, 30.0);
    for (int k = 0; k < 60; ++k) {
      const double t = k / 30.0;
      SceneSnapshot s;
      s.time_s = t;
      s.hull_position_m = {0, 0, 3 + 0.5 * std::sin(t)};
      s.hull_cog_in_mesh_m = {0, 0, 5};
      s.crane_base_in_mesh_m = {0, 4, 5};
      s.boom_tip_m = {0, 12, 32 + 0.5 * std::sin(t)};
      s.load_position_m = {std::sin(2 * t), 12, 7};
      s.rope_length_m = 25;
      renderer.Draw(s, [t](double x, double) { return 0.5 * std::cos(0.08 * x - 0.9 * t); });
      video.AddFrame(renderer.rgb().data());
    }
    EXPECT_EQ(video.frames_written(), 60);
    video.Close();
    EXPECT_THROW(video.AddFrame(renderer.rgb().data()), std::logic_error);
  }
  const VideoInfo info = ProbeVideo(path.string());
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_EQ(info.frames_in_header, 60);
  EXPECT_EQ(info.packets, 60);
  EXPECT_NEAR(info.fps, 30.0, 1e-6);
  EXPECT_NEAR(info.duration_s, 2.0, 1e-6);
  std::filesystem::remove(path);
}

TEST(VideoWriter, KeepsTheColoursFromRgbAndRgba) {
  // left half the load's orange, right half sky blue: the first frame decodes to them,
  // whether it came as RGB or as RGBA (whose alpha the writer must skip)
  const int w = 128, h = 64;
  std::vector<uint8_t> rgb(w * h * 3), rgba(w * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgb[(y * w + x) * 3];
      const bool left = x < w / 2;
      p[0] = left ? 240 : 110, p[1] = left ? 100 : 160, p[2] = left ? 10 : 230;
      uint8_t* q = &rgba[(y * w + x) * 4];
      q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = 17;
    }
  for (const bool with_alpha : {false, true}) {
    const auto path = std::filesystem::temp_directory_path() / "heavesim_video_colour_test.mp4";
    {
      VideoWriter video(path.string(), w, h, 30.0);
      for (int k = 0; k < 10; ++k) with_alpha ? video.AddFrameRgba(rgba.data()) : video.AddFrame(rgb.data());
      video.Close();
    }
    int dw = 0, dh = 0;
    const std::vector<uint8_t> back = DecodeFirstFrameRgb(path.string(), &dw, &dh);
    ASSERT_EQ(dw, w);
    ASSERT_EQ(dh, h);
    for (const int x : {w / 4, 3 * w / 4}) {
      const uint8_t* want = &rgb[(h / 2 * w + x) * 3];
      const uint8_t* got = &back[(h / 2 * w + x) * 3];
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 8) << "x " << x << " channel " << c << (with_alpha ? " (RGBA)" : " (RGB)");
    }
    std::filesystem::remove(path);
  }
}

TEST(VideoWriter, RejectsOddSizesAndBadPaths) {
  EXPECT_THROW(VideoWriter("/tmp/x.mp4", 321, 240, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter("/tmp/x.mp4", 320, 240, 0.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter("/tmp/x.mp4", 320, 240, 30.0, "warp-speed"), std::invalid_argument);
  EXPECT_THROW(VideoWriter("/nonexistent-dir/x.mp4", 320, 240, 30.0), std::runtime_error);
  EXPECT_THROW(ProbeVideo("/nonexistent-dir/x.mp4"), std::runtime_error);
}

}  // namespace
}  // namespace heavesim::render
