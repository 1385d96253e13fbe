// The sun's shadow map: the depth of the hull, crane, rope, hook and load seen from the sun,
// drawn each frame into a depth texture (an orthographic view of a sphere around the
// scene, the sun's rays being parallel), then read by the mesh and sea programs: a
// fragment farther from the sun than the map's depth at its place is in shadow.
// Internal to render/ (GL).
#pragma once

#include "render/gl_util.h"

namespace heavesim::render {

class ShadowMap {
 public:
  /// A size_px x size_px depth texture and its framebuffer; throws std::runtime_error if
  /// the framebuffer is incomplete.
  explicit ShadowMap(int size_px);
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  /// Binds the map's framebuffer and clears it, for a view from `sun` (unit vector
  /// towards the sun) of the sphere (centre_m, radius_m); the caller then draws with
  /// Draw and ends with End (which restores `frame_fbo` and the viewport w x h).
  void Begin(const Eigen::Vector3f& sun, const Eigen::Vector3f& centre_m, float radius_m);
  void Draw(const Eigen::Matrix4f& model, const GpuMesh& mesh) const;
  void End(GLuint frame_fbo, int width_px, int height_px) const;

  /// World to shadow-texture coordinates: x, y in [0, 1] on the map, z the depth to
  /// compare, in [0, 1].
  const Eigen::Matrix4f& world_to_map() const { return world_to_map_; }
  GLuint texture() const { return texture_; }

 private:
  int size_px_;
  GLuint fbo_ = 0, texture_ = 0, program_ = 0;
  GLint model_at_ = -1, light_at_ = -1;
  Eigen::Matrix4f light_view_proj_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f world_to_map_ = Eigen::Matrix4f::Identity();
};

}  // namespace heavesim::render
