// The sea surface as a grid mesh whose heights come from the SeaSurface callback every
// frame. Spacing grows from the centre outwards (x = R (a u + (1 - a) u^3), u in [-1, 1]):
// about 2.5 m near the barge, where waves are seen up close, and tens of metres towards
// the horizon, so 80 x 80 cells reach 400 m without a visible edge (haze hides the rest).
// The wave model is called at every vertex within 90 m of the centre and at every other
// vertex beyond (the rest interpolated): ~2,900 calls a frame instead of 6,561.
//
// Only the cells the camera can see are sampled and drawn. A cell is left out when the
// column over it, from -height_bound to +height_bound, lies outside one plane of the view
// frustum: its triangles could not have reached a pixel, so the frame is the same. From
// the side camera about half the grid is behind the camera or beside the view.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/gl_util.h"
#include "render/scene.h"

namespace heavesim::render {

class SeaGrid {
 public:
  /// cells per side and the half-width of the grid, metres
  /// height_bound_m: |eta| never exceeds it (<= 0: every cell is sampled and drawn)
  SeaGrid(int cells, double radius_m, int threads, double height_bound_m);

  /// Re-samples the heights around (centre_x, centre_y), snapped to a coarse lattice so
  /// the vertices do not swim as the hull drifts, where `view_proj` can see them, and
  /// uploads the vertices and the cells to draw.
  void Update(const SeaSurface& sea, double centre_x_m, double centre_y_m, const Eigen::Matrix4f& view_proj);
  void Draw() const { gpu_.Draw(); }
  int triangle_count() const { return 2 * cells_ * cells_; }
  /// the triangles the last Update kept
  int drawn_triangle_count() const { return static_cast<int>(indices_.size() / 3); }

 private:
  int cells_;
  double radius_m_;
  int threads_;
  double height_bound_m_;
  std::vector<double> offsets_m_;  // grid line positions relative to the centre
  std::vector<MeshVertex> vertices_;
  std::vector<uint8_t> needed_;     // per vertex: a drawn cell uses its height or normal
  std::vector<unsigned> indices_;   // the drawn cells' triangles, in grid order

  // marks the cells in view (indices_) and the vertices they need (needed_)
  void CullCells(double cx, double cy, const Eigen::Matrix4f& view_proj);
  void AllCells();
  GpuMesh gpu_;
};

}  // namespace heavesim::render
