// Small float vector and matrix helpers for the renderer (column-major 4x4, as OpenGL
// reads them). Internal to render/: the scene arrives in doubles (scene.h) and is
// converted once per frame; single precision is plenty for pixels.
#pragma once

#include <cmath>

#include "render/scene.h"

namespace heavesim::render {

struct V3 {
  float x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float Dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 Cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float Length(V3 a) { return std::sqrt(Dot(a, a)); }
inline V3 Normalize(V3 a) {
  const float l = Length(a);
  return l > 0 ? a * (1.0f / l) : V3{0, 0, 1};
}
inline V3 ToV3(const Vec3d& v) { return {float(v.x), float(v.y), float(v.z)}; }

/// 4x4 matrix, column-major: m[col * 4 + row].
struct M4 {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

inline M4 operator*(const M4& a, const M4& b) {
  M4 r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
      r.m[c * 4 + row] = s;
    }
  return r;
}

/// Applies the matrix to a point (w = 1); returns x, y, z and writes w.
inline V3 TransformPoint(const M4& a, V3 p, float* w_out = nullptr) {
  const float x = a.m[0] * p.x + a.m[4] * p.y + a.m[8] * p.z + a.m[12];
  const float y = a.m[1] * p.x + a.m[5] * p.y + a.m[9] * p.z + a.m[13];
  const float z = a.m[2] * p.x + a.m[6] * p.y + a.m[10] * p.z + a.m[14];
  if (w_out) *w_out = a.m[3] * p.x + a.m[7] * p.y + a.m[11] * p.z + a.m[15];
  return {x, y, z};
}

/// Columns: the images of the x, y and z axes, then the translation.
inline M4 FromBasis(V3 ex, V3 ey, V3 ez, V3 origin) {
  M4 r;
  const V3 cols[4] = {ex, ey, ez, origin};
  for (int c = 0; c < 4; ++c) {
    r.m[c * 4 + 0] = cols[c].x;
    r.m[c * 4 + 1] = cols[c].y;
    r.m[c * 4 + 2] = cols[c].z;
    r.m[c * 4 + 3] = c == 3 ? 1.0f : 0.0f;
  }
  return r;
}

inline M4 Translate(V3 t) { return FromBasis({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, t); }
inline M4 Scale(V3 s) { return FromBasis({s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}, {}); }
inline M4 RotateZ(float a) {
  const float c = std::cos(a), s = std::sin(a);
  return FromBasis({c, s, 0}, {-s, c, 0}, {0, 0, 1}, {});
}

/// Rotation of a unit quaternion (w, x, y, z).
inline M4 Rotation(const Quatd& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
  const V3 ex{float(1 - 2 * (y * y + z * z)), float(2 * (x * y + w * z)), float(2 * (x * z - w * y))};
  const V3 ey{float(2 * (x * y - w * z)), float(1 - 2 * (x * x + z * z)), float(2 * (y * z + w * x))};
  const V3 ez{float(2 * (x * z + w * y)), float(2 * (y * z - w * x)), float(1 - 2 * (x * x + y * y))};
  return FromBasis(ex, ey, ez, {});
}

/// A frame whose x axis runs from `from` to `to` (length kept in the x column when
/// stretch is set), its z axis as close to `up` as x allows: booms, ropes, slings.
inline M4 AlongSegment(V3 from, V3 to, V3 up, bool stretch) {
  const V3 d = to - from;
  const float length = Length(d);
  const V3 ex = Normalize(d);
  V3 ey = Cross(up, ex);
  if (Length(ey) < 1e-4f) ey = Cross(V3{1, 0, 0}, ex);
  ey = Normalize(ey);
  const V3 ez = Cross(ex, ey);
  return FromBasis(stretch ? ex * length : ex, ey, ez, from);
}

inline M4 LookAt(V3 eye, V3 target, V3 up) {
  const V3 f = Normalize(target - eye);
  const V3 s = Normalize(Cross(f, up));
  const V3 u = Cross(s, f);
  M4 r;
  r.m[0] = s.x, r.m[4] = s.y, r.m[8] = s.z, r.m[12] = -Dot(s, eye);
  r.m[1] = u.x, r.m[5] = u.y, r.m[9] = u.z, r.m[13] = -Dot(u, eye);
  r.m[2] = -f.x, r.m[6] = -f.y, r.m[10] = -f.z, r.m[14] = Dot(f, eye);
  return r;
}

inline M4 Perspective(float fov_y_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(fov_y_rad / 2);
  M4 r;
  r.m[0] = t / aspect;
  r.m[5] = t;
  r.m[10] = (far_m + near_m) / (near_m - far_m);
  r.m[11] = -1;
  r.m[14] = 2 * far_m * near_m / (near_m - far_m);
  r.m[15] = 0;
  return r;
}

}  // namespace heavesim::render
