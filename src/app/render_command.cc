// The render module (heavesim-render.so, app/render_command.h): what `heavesim render` and
// `heavesim run --render` do, with the renderer and the video writer linked in.
#include "app/render_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>

#include "app/progress.h"
#include "common/parse_number.h"
#include "engine/engine.h"
#include "hydro/hull_forces.h"
#include "plot/csv_table.h"
#include "render/frame_renderer.h"
#include "render/snapshot_util.h"
#include "render/video_writer.h"
#include "scenario/scenario_loader.h"
#include "sea/wave_field.h"
#include "sim/lift_metrics.h"
#include "sim/recorder.h"
#include "sim/simulation.h"

namespace heavesim {

namespace {

namespace fs = std::filesystem;

render::Vec3d V(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// What the renderer needs of the hull and crane, from the scenario alone.
struct Staging {
  render::RenderSettings settings;
  render::Vec3d cog_in_mesh;
  render::Vec3d crane_base;
  double slack_threshold_N = 0.0;  // the scenario's slack criterion (lift.*), for the overlay
};

// sea_height_bound_m: a bound on |eta| (WaveField::MaxElevationBound), so that the renderer
// samples and draws only the sea in view
Staging Stage(const Scenario& s, const RenderRequest& r, double sea_height_bound_m) {
  Staging out;
  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  out.settings.width_px = r.width_px;
  out.settings.height_px = r.height_px;
  out.settings.fps = r.fps;
  out.settings.camera = r.camera;
  out.settings.hull_mesh_path = s.hull.mesh_path;
  out.settings.payload_size_m = V(PayloadBoundingBox(s.payload));  // a cylinder or sphere is drawn as its box
  out.settings.hull_box_m = {s.hull.length_m, s.hull.beam_m, s.hull.depth_m};
  out.settings.sea_threads = 2;  // WaveField::Elevation is const and thread-safe
  out.settings.sea_height_bound_m = sea_height_bound_m;
  out.cog_in_mesh = V(hull.cog_in_hull_m);
  out.crane_base = render::CraneBaseOnDeck(V(s.crane.boom_tip_m), hull.length_m, hull.beam_m, s.hull.depth_m);
  const double g = s.sea.gravity_mps2;
  const double submerged_N = (s.payload.mass_kg - s.sea.water_density_kgpm3 * PayloadVolume(s.payload)) * g;
  out.slack_threshold_N = SlackThresholdN(s.lift, s.payload.mass_kg, submerged_N, g);
  return out;
}

render::Quatd RopeOrientation(const Vec3& tip, const Vec3& load) {
  const Vec3 r = load - tip;
  const Quat q = r.norm() > 0 ? Quat::FromTwoVectors(Vec3(0, 0, -1), r) : Quat::Identity();
  return {q.w(), q.x(), q.y(), q.z()};
}

// One instant of a run, from a SimSample or a timeseries.csv row.
render::SceneSnapshot Snapshot(const Staging& st, double t, const Vec3& hull, const Vec3& rpy, const Vec3& tip,
                               const Vec3& load, double rope_length, double load_error, bool has_error,
                               double tension_N) {
  render::SceneSnapshot s;
  s.time_s = t;
  s.hull_position_m = V(hull);
  s.hull_orientation = render::FromRollPitchYaw(rpy.x(), rpy.y(), rpy.z());
  s.hull_cog_in_mesh_m = st.cog_in_mesh;
  s.boom_tip_m = V(tip);
  s.crane_base_in_mesh_m = st.crane_base;
  s.load_position_m = V(load);
  s.load_orientation = RopeOrientation(tip, load);
  s.rope_length_m = rope_length;
  s.load_error_m = load_error;
  s.has_load_error = has_error;
  s.rope_tension_N = tension_N;
  s.has_rope_tension = true;
  s.rope_slack = tension_N < st.slack_threshold_N;
  return s;
}

// Writes frames to an MP4 or to numbered PNGs.
class FrameSink {
 public:
  FrameSink(const RenderRequest& r) : request_(r) {
    if (!r.frames_dir.empty()) {
      fs::create_directories(r.frames_dir);
    } else {
      video_ = std::make_unique<render::VideoWriter>(r.out_path, r.width_px, r.height_px, r.fps, r.x264_preset,
                                                     r.crf);
    }
  }
  void Add(const render::FrameRenderer& renderer) {
    if (video_) {
      video_->AddFrameRgba(renderer.rgba().data());
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05ld.png", count_);
      renderer.WritePng((fs::path(request_.frames_dir) / name).string());
    }
    ++count_;
  }
  void Close() {
    if (video_) video_->Close();
  }
  long count() const { return count_; }

 private:
  RenderRequest request_;
  std::unique_ptr<render::VideoWriter> video_;
  long count_ = 0;
};

int RenderRunDirectory(const std::string& run_dir, const RenderRequest& request) {
  const fs::path dir(run_dir);
  std::ifstream yaml_in(dir / "scenario.yaml");
  if (!yaml_in) {
    std::cerr << run_dir << ": not a run directory (no scenario.yaml; make one with heavesim run)\n";
    return 2;
  }
  std::stringstream yaml;
  yaml << yaml_in.rdbuf();
  const ScenarioLoad load = LoadScenarioFromString(yaml.str(), (dir / "scenario.yaml").string());
  if (!load.ok()) {
    for (const auto& d : load.errors) std::cerr << d.Format() << "\n";
    return 2;
  }
  plot::CsvTable table;
  std::string error;
  if (!plot::ReadCsv((dir / "timeseries.csv").string(), &table, &error)) {
    std::cerr << error << "\n";
    return 2;
  }
  const Scenario& s = *load.scenario;
  const WaveField waves = WaveField::FromParams(s.sea, s.seed);
  const Staging st = Stage(s, request, waves.MaxElevationBound());
  render::FrameRenderer renderer(st.settings);
  FrameSink sink(request);

  const auto& time = table.Column("time_s");
  auto col = [&](const char* name) { return &table.Column(name); };
  const std::vector<double>* c[] = {col("hull_x_m"), col("hull_y_m"), col("hull_z_m"), col("hull_roll_rad"),
                                    col("hull_pitch_rad"), col("hull_yaw_rad"), col("boom_tip_x_m"), col("boom_tip_y_m"),
                                    col("boom_tip_z_m"), col("load_x_m"), col("load_y_m"), col("load_z_m"),
                                    col("rope_length_m"), col("rope_tension_N")};
  const std::vector<double>* err = table.Has("load_error_m") ? &table.Column("load_error_m") : nullptr;
  const double end = request.to_s >= 0 ? std::min(request.to_s, time.back()) : time.back();
  ProgressBar bar("render", "frames");
  const long frames = static_cast<long>(std::floor((end - request.from_s) * request.fps + 1e-9)) + 1;
  std::size_t row = 0;
  for (long f = 0; f < frames; ++f) {
    const double t = request.from_s + f / request.fps;
    while (row + 1 < time.size() && time[row + 1] <= t) ++row;
    // linear between the two rows around t
    const std::size_t next = std::min(row + 1, time.size() - 1);
    const double w = next == row ? 0.0 : std::clamp((t - time[row]) / (time[next] - time[row]), 0.0, 1.0);
    auto at = [&](int i) { return (*c[i])[row] + w * ((*c[i])[next] - (*c[i])[row]); };
    const double e = err ? (*err)[row] + w * ((*err)[next] - (*err)[row]) : 0.0;
    const auto snap = Snapshot(st, t, Vec3(at(0), at(1), at(2)), Vec3(at(3), at(4), at(5)), Vec3(at(6), at(7), at(8)),
                               Vec3(at(9), at(10), at(11)), at(12), e, err != nullptr, at(13));
    renderer.Draw(snap, [&](double x, double y) { return waves.Elevation(x, y, t); });
    sink.Add(renderer);
    bar.Update(double(f + 1), double(frames));
  }
  sink.Close();
  std::cerr << "wrote " << sink.count() << " frames to "
            << (request.frames_dir.empty() ? request.out_path : request.frames_dir) << "\n";
  return 0;
}

class LiveRender final : public LiveRenderObserver {
 public:
  LiveRender(const Scenario& s, const RenderRequest& r)
      : request_(r),
        staging_(Stage(s, r, WaveField::FromParams(s.sea, s.seed).MaxElevationBound())),
        renderer_(staging_.settings),
        sink_(r) {}

  void OnStep(const Model& model, const Data& data) override {
    const double t = data.time_s();
    if (t + 1e-9 < request_.from_s + next_frame_ / request_.fps) return;
    if (request_.to_s >= 0 && t > request_.to_s + 1e-9) return;
    const SimSample s = Sample(model, data);
    const EngineState& e = s.engine;
    const Vec3 rpy = RollPitchYaw(e.hull_cog.orientation);
    const auto snap = Snapshot(staging_, t, e.hull_cog.position_m, rpy, e.boom_tip_m, e.load.position_m,
                               e.rope_length_m, s.load_error_m, true, e.rope_tension_N);
    const WaveField& waves = model.waves;
    renderer_.Draw(snap, [&](double x, double y) { return waves.Elevation(x, y, t); });
    sink_.Add(renderer_);
    ++next_frame_;
  }
  void Finish() override { sink_.Close(); }

 private:
  RenderRequest request_;
  Staging staging_;
  render::FrameRenderer renderer_;
  FrameSink sink_;
  long next_frame_ = 0;
};

std::unique_ptr<LiveRenderObserver> MakeLiveRender(const Scenario& s, const RenderRequest& r) {
  return std::make_unique<LiveRender>(s, r);
}

}  // namespace

}  // namespace heavesim

extern "C" __attribute__((visibility("default"))) const heavesim::RenderCommands* heavesim_render_commands() {
  static const heavesim::RenderCommands commands{heavesim::RenderCommands::kVersion,
                                                 heavesim::RenderRunDirectory, heavesim::MakeLiveRender};
  return &commands;
}
