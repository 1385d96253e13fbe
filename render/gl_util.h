// OpenGL helpers for the renderer: shader programs and meshes on the GPU. Internal to
// render/ (the only folder that sees GL and OSMesa headers). Core profile 4.5 through
// OSMesa; the GL entry points come from libOSMesa itself (GL_GLEXT_PROTOTYPES).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

#include "render/transforms.h"
#include "render/mesh.h"

namespace heavesim::render {

/// Compiles and links a vertex + fragment program; throws std::runtime_error with the
/// GLSL log and `what` on failure.
GLuint BuildProgram(const char* vertex_src, const char* fragment_src, const std::string& what);

/// A vertex array for MeshVertex data: attribute 0 position, 1 normal, 2 colour.
class GpuMesh {
 public:
  GpuMesh() = default;
  explicit GpuMesh(const CpuMesh& mesh);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh& operator=(GpuMesh&& other) noexcept;

  /// Replaces the vertices (same count: a dynamic buffer for the sea).
  void Update(const MeshVertex* vertices, int count);
  /// Indexed triangles (the sea grid); without them Draw() draws vertex triples.
  void SetIndices(const unsigned* indices, int count);
  void Draw() const;
  int vertex_count() const { return count_; }

 private:
  void Release();
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  int count_ = 0, index_count_ = 0;
};

/// Cofactor matrix of the upper 3x3 (the normal matrix up to a positive factor), as
/// nine floats column-major.
void NormalMatrix(const Eigen::Matrix4f& model, float out[9]);

}  // namespace heavesim::render
