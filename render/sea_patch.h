// The sea's elevation under and around the hull as a small float texture, sampled from
// the SeaSurface callback each frame on a square of texels centred on the hull: the mesh
// program reads it per fragment to tell the hull's wetted part (below the local surface)
// from its dry part, and to draw the waterline where the waves meet the sides.
// Internal to render/ (GL).
#pragma once

#include "render/gl_util.h"
#include "render/scene.h"

namespace heavesim::render {

class SeaPatch {
 public:
  /// texels per side (the callback is called texels^2 times a frame)
  explicit SeaPatch(int texels);
  ~SeaPatch();
  SeaPatch(const SeaPatch&) = delete;
  SeaPatch& operator=(const SeaPatch&) = delete;

  /// Samples eta at the texel centres of the square of half-width half_width_m around
  /// (centre_x_m, centre_y_m) and uploads them.
  void Update(const SeaSurface& sea, double centre_x_m, double centre_y_m, double half_width_m);

  /// For the shader: (x0, y0, 1 / side, 1 / side), texture coordinates = (xy - x0y0) / side.
  Eigen::Vector4f rect() const { return rect_; }
  GLuint texture() const { return texture_; }

 private:
  int texels_;
  GLuint texture_ = 0;
  std::vector<float> heights_m_;
  Eigen::Vector4f rect_ = Eigen::Vector4f::Zero();
};

}  // namespace heavesim::render
