// What the renderer draws at one instant: plain poses and numbers, no physics. The
// sim side fills it from a run (live, or read back from DIR/timeseries.csv); the sea
// surface comes as a height callback so the renderer needs no wave model.
#pragma once

#include <array>
#include <functional>
#include <string>

namespace heavesim::render {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};

/// Orientation as a unit quaternion (w, x, y, z).
struct Quatd {
  double w = 1, x = 0, y = 0, z = 0;
};

struct SceneSnapshot {
  double time_s = 0.0;
  Vec3d hull_position_m;        // hull CoG, world frame (x east, y north, z up)
  Quatd hull_orientation;
  Vec3d hull_cog_in_mesh_m;     // where the CoG sits in the hull mesh's own frame
  Vec3d boom_tip_m;             // hoisting point A, world
  Vec3d crane_base_in_mesh_m;   // pedestal foot on deck, hull mesh frame
  Vec3d load_position_m;
  Quatd load_orientation;
  double rope_length_m = 0.0;
  double load_error_m = 0.0;    // the running compensation error d (overlay)
  bool has_load_error = false;
  double rope_tension_N = 0.0;  // overlay: the tension, and whether the lift calls it slack
  bool has_rope_tension = false;
  bool rope_slack = false;
};

/// The sea: elevation eta(x, y) at the snapshot's time, metres above still water.
/// Called at most (sea_cells + 1)^2 times per frame for the sea grid, from
/// RenderSettings::sea_threads threads, and once per texel of the hull's sea patch (a texel
/// every 4 m over the hull, render/sea_patch.h) from the drawing thread.
using SeaSurface = std::function<double(double x_m, double y_m)>;

struct RenderSettings {
  int width_px = 1280;
  int height_px = 720;
  double fps = 30.0;
  std::string camera = "side";  // side | overview | follow-load
  std::string hull_mesh_path;   // OBJ/glTF of the hull (the same one the hydro integrates)
  std::string assets_dir;       // crane, hook and payload meshes; empty: the data directory's assets/
  Vec3d payload_size_m{2, 2, 2};
  // additions of the render block (defaults suit the paper's cases)
  Vec3d hull_box_m{40, 16, 5};  // L, B, D of the generated box hull when hull_mesh_path is empty
  int msaa_samples = 0;         // 0 = no anti-aliasing; 4 smooths edges at ~2x the render time
  int sea_cells = 80;           // sea grid cells per side (the SeaSurface is called (n+1)^2 times)
  int sea_threads = 1;          // threads calling SeaSurface at once; > 1 only for a thread-safe
                                // callback (WaveField::Elevation is const: 2 is safe with it)
  double sea_radius_m = 400.0;  // half-width of the sea grid (spacing 2.5 m at the centre, grows outwards)
  double sea_height_bound_m = 30.0;  // |eta| stays below it: the sea is sampled and drawn only where
                                     // the camera can see it (a higher sea draws every cell); 0 = always all
  double haze_distance_m = 320.0;  // fog; 0 = none
  bool overlay = true;          // time, rope length, compensation error in the corner
};

}  // namespace heavesim::render
