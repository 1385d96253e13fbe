// The sea surface as a grid mesh whose heights come from the SeaSurface callback every
// frame. Spacing grows from the centre outwards (x = R (a u + (1 - a) u^3), u in [-1, 1]):
// about 2.5 m near the barge, where waves are seen up close, and tens of metres towards
// the horizon, so 80 x 80 cells reach 400 m without a visible edge (haze hides the rest).
// The wave model is called at every vertex within 90 m of the centre and at every other
// vertex beyond (the rest interpolated): ~2,900 calls a frame instead of 6,561.
#pragma once

#include <vector>

#include "render/gl_util.h"
#include "render/scene.h"

namespace heavesim::render {

class SeaGrid {
 public:
  /// cells per side and the half-width of the grid, metres
  SeaGrid(int cells, double radius_m, int threads);

  /// Re-samples the heights around (centre_x, centre_y), snapped to a coarse lattice so
  /// the vertices do not swim as the hull drifts, and uploads the vertices.
  void Update(const SeaSurface& sea, double centre_x_m, double centre_y_m);
  void Draw() const { gpu_.Draw(); }
  int triangle_count() const { return 2 * cells_ * cells_; }

 private:
  int cells_;
  double radius_m_;
  int threads_;
  std::vector<double> offsets_m_;  // grid line positions relative to the centre
  std::vector<MeshVertex> vertices_;
  GpuMesh gpu_;
};

}  // namespace heavesim::render
