// `heavesim render RUN_DIR` and `heavesim run --render`: a run's poses as the renderer's
// SceneSnapshots, the sea from the run's own scenario (RUN_DIR/scenario.yaml).
//
// Both live in a module of their own, heavesim-render.so beside the program, which only these
// two commands load: OSMesa (with LLVM) and FFmpeg bring about 115 shared libraries, and
// mapping and relocating them at start cost every other command about 0.1 s, a fifth of a
// 60 s run of Case 1 (docs/architecture.md, "Modules").
#pragma once

#include <memory>
#include <string>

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

/// Renders while a run simulates: a RunObserver of the run, finished when the run ends.
class LiveRenderObserver : public RunObserver {
 public:
  virtual void Finish() = 0;
};

/// What the module offers. The program and the module are built from the same sources, so
/// C++ types cross between them; `version` catches a module left from another build.
struct RenderCommands {
  static constexpr int kVersion = 1;
  int version = kVersion;
  /// Renders a saved run; returns the exit code (0, 2 bad input, 1 failure).
  int (*render_run_directory)(const std::string& run_dir, const RenderRequest& request) = nullptr;
  std::unique_ptr<LiveRenderObserver> (*make_live_render)(const Scenario& scenario,
                                                          const RenderRequest& request) = nullptr;
};

/// Loads heavesim-render.so (common/shared_module.h), once; throws std::runtime_error naming
/// the file and the loader's reason when it cannot.
const RenderCommands& LoadRenderCommands();

}  // namespace heavesim

/// The module's one exported symbol.
extern "C" const heavesim::RenderCommands* heavesim_render_commands();
