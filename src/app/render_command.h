// `heavesim render RUN_DIR` and `heavesim run --render`: a run's poses as the renderer's
// SceneSnapshots, the sea from the run's own scenario (RUN_DIR/scenario.yaml).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "render/scene.h"
#include "scenario/scenario.h"
#include "sim/step.h"

namespace heavesim {

struct RenderRequest {
  std::string out_path;    // FILE.mp4, or empty with frames_dir
  std::string frames_dir;  // PNG frames instead of a video
  double fps = 30.0;
  int width_px = 1280, height_px = 720;
  std::string camera = "side";
  double from_s = 0.0;
  double to_s = -1.0;      // < 0: to the end
  std::string x264_preset = "veryfast";
  int crf = 23;
};

/// Parses "1280x720"; false on anything else.
bool ParseSize(const std::string& text, int* width, int* height);

/// Renders a saved run; returns the exit code (0, 2 bad input, 1 failure).
int RenderRunDirectory(const std::string& run_dir, const RenderRequest& request);

/// Renders while a run simulates: a RunObserver of the run.
class LiveRender final : public RunObserver {
 public:
  LiveRender(const Scenario& scenario, const RenderRequest& request);
  ~LiveRender() override;
  void OnStep(const Model& model, const Data& data) override;
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heavesim
