// Render + encode speed: N frames of a synthetic moving scene (a barge in a 64-component
// irregular sea, the load swinging on 25 m of rope) at 1280x720, encoded to H.264.
// Prints frames per second and the ratio of clip length to wall time (target: >= 2).
//
//   bench_render [--frames N] [--size WxH] [--fps F] [--camera NAME] [--msaa S]
//                [--out FILE.mp4] [--encode 0|1] [--preset X264_PRESET] [--components N] [--sea-cells C]
//                [--sea-threads T]
//                [--png FILE.png --at SECONDS]   (one still instead of a clip)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "common/parse_number.h"
#include "render/frame_renderer.h"
#include "render/video_writer.h"

namespace {

using heavesim::render::FrameRenderer;
using heavesim::render::Quatd;
using heavesim::render::RenderSettings;
using heavesim::render::SceneSnapshot;
using heavesim::render::Vec3d;

constexpr double kPi = 3.14159265358979;

// a fixed irregular sea as the scenario's default JONSWAP has it (64 components):
// amplitudes on a bump around 8 s, Hs about 2 m, headings spread +-30 degrees
struct Component {
  double amplitude_m, kx, ky, omega, phase;
};
int kComponentCount = 64;
const std::vector<Component>& Components() {
  static const std::vector<Component> kComponents = [] {
    std::vector<Component> c;
    for (int k = 0; k < kComponentCount; ++k) {
      const double period = 5.0 + 7.0 * k / (kComponentCount - 1);
      const double omega = 2 * kPi / period, wavenumber = omega * omega / 9.81;
      const double heading = (-30.0 + 60.0 * ((k * 7) % kComponentCount) / (kComponentCount - 1)) * kPi / 180;
      c.push_back({0.35 * std::sqrt(12.0 / kComponentCount) * std::exp(-std::pow((period - 8.0) / 2.0, 2)),
                   wavenumber * std::cos(heading), wavenumber * std::sin(heading), omega, 1.3 * k});
    }
    return c;
  }();
  return kComponents;
}

double Elevation(double x, double y, double t) {
  double eta = 0;
  for (const Component& c : Components()) eta += c.amplitude_m * std::cos(c.kx * x + c.ky * y - c.omega * t + c.phase);
  return eta;
}

Quatd FromRollPitch(double roll, double pitch) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  return {cr * cp, sr * cp, cr * sp, -sr * sp};
}

// the paper's Case 1 geometry: CoG 5 m above the keel at z = 3, boom tip (0, 12, 34) in the hull
SceneSnapshot MakeScene(double t) {
  SceneSnapshot s;
  s.time_s = t;
  const double heave = 0.6 * std::sin(2 * kPi * t / 8.0), roll = 0.03 * std::sin(2 * kPi * t / 9.0 + 0.4);
  const double pitch = 0.01 * std::sin(2 * kPi * t / 7.0);
  s.hull_position_m = {0, 0, 3.0 + heave};
  s.hull_orientation = FromRollPitch(roll, pitch);
  s.hull_cog_in_mesh_m = {0, 0, 5};
  s.crane_base_in_mesh_m = {0, 4, 5};
  // the boom tip moves with the hull: z up 29 m above the CoG, 12 m to port (small-angle roll)
  s.boom_tip_m = {0.0, 12.0 - 29.0 * roll, 32.0 + heave + 12.0 * roll};
  s.rope_length_m = 25.0 + 0.4 * std::sin(2 * kPi * t / 8.0);
  const double alpha = 0.05 * std::sin(2 * kPi * t / 10.0), beta = 0.04 * std::cos(2 * kPi * t / 10.0);
  s.load_position_m = {s.boom_tip_m.x + s.rope_length_m * std::sin(alpha),
                       s.boom_tip_m.y - s.rope_length_m * std::sin(beta),
                       s.boom_tip_m.z - s.rope_length_m * std::cos(alpha) * std::cos(beta)};
  s.load_error_m = 0.03 * std::sin(2 * kPi * t / 8.0 + 1.0);
  s.has_load_error = true;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  RenderSettings settings;
  int frames = 1800;  // the target clip: 60 s at 30 fps
  // the clip goes to the temporary directory unless asked: a benchmark run from the source
  // tree must not leave a video in it
  std::string out = (std::filesystem::temp_directory_path() / "heavesim_bench_render.mp4").string(), png;
  double at_s = 6.0;
  bool encode = true;
  std::string preset = "veryfast";
  // numbers through std::from_chars (no locale); a bad number is a usage error
  bool ok = true;
  auto number = [&](const std::string& v, auto* out) {
    if constexpr (std::is_same_v<std::remove_pointer_t<decltype(out)>, int>)
      ok = heavesim::ParseInt(v, out) && ok;
    else
      ok = heavesim::ParseDouble(v, out) && ok;
  };
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--frames") {
      number(value, &frames);
    } else if (key == "--size") {
      const auto x = value.find('x');
      ok = x != std::string::npos && heavesim::ParseInt(value.substr(0, x), &settings.width_px) &&
           heavesim::ParseInt(value.substr(x + 1), &settings.height_px) && ok;
    } else if (key == "--fps") {
      number(value, &settings.fps);
    } else if (key == "--camera") {
      settings.camera = value;
    } else if (key == "--msaa") {
      number(value, &settings.msaa_samples);
    } else if (key == "--sea-cells") {
      number(value, &settings.sea_cells);
    } else if (key == "--sea-threads") {
      number(value, &settings.sea_threads);
    } else if (key == "--out") {
      out = value;
    } else if (key == "--png") {
      png = value;
    } else if (key == "--at") {
      number(value, &at_s);
    } else if (key == "--encode") {
      encode = value != "0";
    } else if (key == "--preset") {
      preset = value;
    } else if (key == "--components") {
      number(value, &kComponentCount);
      kComponentCount = std::max(1, kComponentCount);
    } else {
      std::fprintf(stderr, "bench_render: unknown option %s\n", key.c_str());
      return 2;
    }
    if (!ok) {
      std::fprintf(stderr, "bench_render: %s: not a number: %s\n", key.c_str(), value.c_str());
      return 2;
    }
  }
  try {
    FrameRenderer renderer(settings);
    auto sea_at = [](double t) { return [t](double x, double y) { return Elevation(x, y, t); }; };
    if (!png.empty()) {
      renderer.Draw(MakeScene(at_s), sea_at(at_s));
      std::string error;
      if (!renderer.WritePng(png, &error)) throw std::runtime_error(error);
      std::printf("wrote %s (%dx%d, t = %.2f s)\n", png.c_str(), settings.width_px, settings.height_px, at_s);
      return 0;
    }
    heavesim::render::VideoWriter video(out, settings.width_px, settings.height_px, settings.fps, preset);
    double render_s = 0, encode_s = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k) {
      const double t = k / settings.fps;
      const auto a = std::chrono::steady_clock::now();
      renderer.Draw(MakeScene(t), sea_at(t));
      const auto b = std::chrono::steady_clock::now();
      if (encode) video.AddFrameRgba(renderer.rgba().data());
      const auto c = std::chrono::steady_clock::now();
      render_s += std::chrono::duration<double>(b - a).count();
      encode_s += std::chrono::duration<double>(c - b).count();
    }
    video.Close();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double clip_s = frames / settings.fps;
    std::printf(
        "bench_render: %d frames %dx%d, %d triangles (%d drawn in the last), msaa %d, camera %s, x264 %s, sea of %d "
        "components\n",
        frames, settings.width_px, settings.height_px, renderer.triangle_count(), renderer.drawn_triangle_count(),
        settings.msaa_samples,
                settings.camera.c_str(), preset.c_str(), kComponentCount);
    std::printf("  render %.1f ms/frame, encode %.1f ms/frame, total %.2f s\n", 1e3 * render_s / frames,
                1e3 * encode_s / frames, wall_s);
    std::printf("  %.1f frames/s; clip %.1f s / wall %.2f s = %.2f x real time\n", frames / wall_s, clip_s, wall_s,
                clip_s / wall_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
