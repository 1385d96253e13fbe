#include "render/sea_patch.h"

#include <cmath>

namespace heavesim::render {

SeaPatch::SeaPatch(int texels) : texels_(texels), heights_m_(static_cast<std::size_t>(texels) * texels, 0.0f) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, texels_, texels_, 0, GL_RED, GL_FLOAT, heights_m_.data());
  // bilinear between the samples, as the sea mesh is linear between its vertices
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

SeaPatch::~SeaPatch() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void SeaPatch::Update(const SeaSurface& sea, double centre_x_m, double centre_y_m, double half_width_m) {
  const double side_m = 2.0 * half_width_m, step_m = side_m / texels_;
  const double x0 = centre_x_m - half_width_m, y0 = centre_y_m - half_width_m;
  // texel (i, j) holds eta at its centre, which is where GL_LINEAR returns it exactly
  for (int j = 0; j < texels_; ++j)
    for (int i = 0; i < texels_; ++i) {
      double z = sea ? sea(x0 + (i + 0.5) * step_m, y0 + (j + 0.5) * step_m) : 0.0;
      if (!std::isfinite(z)) z = 0.0;
      heights_m_[static_cast<std::size_t>(j) * texels_ + i] = float(z);
    }
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, texels_, texels_, GL_RED, GL_FLOAT, heights_m_.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  rect_ = {float(x0), float(y0), float(1.0 / side_m), float(1.0 / side_m)};
}

}  // namespace heavesim::render
