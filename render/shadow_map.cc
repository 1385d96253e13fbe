#include "render/shadow_map.h"

#include <stdexcept>
#include <string>

namespace heavesim::render {

namespace {

constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * u_model * vec4(a_position, 1.0); }
)";

constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// OpenGL's orthographic projection of the box [-r, r]^2 x [near, far] (depth to [-1, 1])
Eigen::Matrix4f Orthographic(float r, float near_m, float far_m) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 1.0f / r;
  m(1, 1) = 1.0f / r;
  m(2, 2) = -2.0f / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

}  // namespace

ShadowMap::ShadowMap(int size_px) : size_px_(size_px) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_px_, size_px_, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
               nullptr);
  // 2 x 2 percentage-closer filtering from the hardware compare, and lit beyond the map
  // (the border is the far plane)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!complete) throw std::runtime_error("render: shadow map framebuffer incomplete (" + std::to_string(size_px) + " px)");

  program_ = BuildProgram(kDepthVertex, kDepthFragment, "shadow map");
  model_at_ = glGetUniformLocation(program_, "u_model");
  light_at_ = glGetUniformLocation(program_, "u_light_view_proj");
}

ShadowMap::~ShadowMap() {
  if (program_) glDeleteProgram(program_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
}

void ShadowMap::Begin(const Eigen::Vector3f& sun, const Eigen::Vector3f& centre_m, float radius_m) {
  // the eye on the sun's side of the sphere, looking along the rays; the up vector any
  // direction off the rays
  const Eigen::Vector3f up = std::abs(sun.z()) < 0.99f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  const Eigen::Matrix4f view = LookAt(centre_m + sun * (2.0f * radius_m), centre_m, up);
  light_view_proj_ = Orthographic(radius_m, radius_m, 3.0f * radius_m) * view;
  // clip coordinates [-1, 1] to texture coordinates [0, 1]
  Eigen::Matrix4f bias = Eigen::Matrix4f::Identity() * 0.5f;
  bias(3, 3) = 1.0f;
  bias.block<3, 1>(0, 3).setConstant(0.5f);
  world_to_map_ = bias * light_view_proj_;

  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, size_px_, size_px_);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  // against shadow acne: surfaces facing the sun at a slant push their depth away
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  glUseProgram(program_);
  glUniformMatrix4fv(light_at_, 1, GL_FALSE, light_view_proj_.data());
}

void ShadowMap::Draw(const Eigen::Matrix4f& model, const GpuMesh& mesh) const {
  glUniformMatrix4fv(model_at_, 1, GL_FALSE, model.data());
  mesh.Draw();
}

void ShadowMap::End(GLuint frame_fbo, int width_px, int height_px) const {
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, frame_fbo);
  glViewport(0, 0, width_px, height_px);
}

}  // namespace heavesim::render
