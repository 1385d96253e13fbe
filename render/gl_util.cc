#include "render/gl_util.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace heavesim::render {

namespace {

GLuint Compile(GLenum type, const char* src, const std::string& what) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &src, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error("render: " + what + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
                             " shader: " + log);
  }
  return shader;
}

}  // namespace

GLuint BuildProgram(const char* vertex_src, const char* fragment_src, const std::string& what) {
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex_src, what);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, fragment_src, what);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw std::runtime_error("render: " + what + " program: " + log);
  }
  return program;
}

GpuMesh::GpuMesh(const CpuMesh& mesh) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  count_ = static_cast<int>(mesh.vertices.size());
  glBufferData(GL_ARRAY_BUFFER, count_ * sizeof(MeshVertex), mesh.vertices.data(), GL_DYNAMIC_DRAW);
  const GLsizei stride = sizeof(MeshVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position_m)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() { Release(); }

GpuMesh::GpuMesh(GpuMesh&& o) noexcept { *this = std::move(o); }

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
  if (this != &o) {
    Release();
    std::swap(vao_, o.vao_);
    std::swap(vbo_, o.vbo_);
    std::swap(ibo_, o.ibo_);
    std::swap(count_, o.count_);
    std::swap(index_count_, o.index_count_);
  }
  return *this;
}

void GpuMesh::Release() {
  if (ibo_) glDeleteBuffers(1, &ibo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = ibo_ = 0;
}

void GpuMesh::Update(const MeshVertex* vertices, int count) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, std::min(count, count_) * sizeof(MeshVertex), vertices);
}

void GpuMesh::SetIndices(const unsigned* indices, int count) {
  glBindVertexArray(vao_);
  if (!ibo_) glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, count * sizeof(unsigned), indices, GL_STATIC_DRAW);
  index_count_ = count;
  glBindVertexArray(0);
}

void GpuMesh::Draw() const {
  glBindVertexArray(vao_);
  if (ibo_)
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  else
    glDrawArrays(GL_TRIANGLES, 0, count_);
  glBindVertexArray(0);
}

void NormalMatrix(const Eigen::Matrix4f& a, float out[9]) {
  // the cofactor matrix of the linear part: det(L) L^-T, the normals' transform up to scale
  const Eigen::Matrix3f l = a.topLeftCorner<3, 3>();
  Eigen::Map<Eigen::Matrix3f> n(out);
  n.col(0) = l.col(1).cross(l.col(2));
  n.col(1) = l.col(2).cross(l.col(0));
  n.col(2) = l.col(0).cross(l.col(1));
}

}  // namespace heavesim::render
