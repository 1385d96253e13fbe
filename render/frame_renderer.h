// Off-screen frames of a scene snapshot: OSMesa (Mesa's software GL, no display and no
// GPU needed), OpenGL 4.5 core. Draws sky, sea, hull, crane, rope, hook and load, then
// the text overlay. No GL or OSMesa header leaks out of this interface.
//
//   FrameRenderer r(settings);          // context, framebuffers, meshes
//   r.Draw(snapshot, sea);              // one frame
//   encoder.AddFrameRgba(r.rgba().data());  // width * height * 4 bytes, top row first
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/scene.h"

namespace heavesim::render {

class FrameRenderer {
 public:
  /// Creates the OSMesa context and loads the meshes. Throws std::invalid_argument for
  /// bad settings (unknown camera: the message lists the valid ones) and
  /// std::runtime_error when a mesh or the GL context cannot be made.
  explicit FrameRenderer(const RenderSettings& settings);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Renders one frame; the sea callback is called once per sea-grid vertex.
  void Draw(const SceneSnapshot& scene, const SeaSurface& sea);

  /// The last frame, RGBA, top row first, width * height * 4 bytes: as the renderer
  /// leaves it, no copy (the alpha is what blending left: not an image's alpha).
  const std::vector<uint8_t>& rgba() const;
  /// The last frame, RGB, top row first, width * height * 3 bytes (made on the first call
  /// after a Draw).
  const std::vector<uint8_t>& rgb() const;
  int width() const;
  int height() const;

  /// Writes the last frame as an 8-bit RGB PNG. False (and *error) on failure.
  bool WritePng(const std::string& path, std::string* error = nullptr) const;

  /// Where a world point lands in the last frame, in pixels (x right, y down from the
  /// top row). False if the point is behind the camera.
  bool Project(const Vec3d& world_m, double* x_px, double* y_px) const;

  /// Triangles of the scene (sea grid + meshes), and those the last frame drew (the sea
  /// cells out of view are left out), for the benchmark.
  int triangle_count() const;
  int drawn_triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The unit vector towards the sun, world frame (40 degrees up, from the bow quarter of a
/// hull heading east): what the lighting and the shadow map use.
Vec3d SunDirection();

/// Writes top-down RGB pixels as a PNG (libpng). False (and *error) on failure.
bool WriteRgbPng(const std::string& path, const uint8_t* rgb, int width, int height, std::string* error = nullptr);

}  // namespace heavesim::render
