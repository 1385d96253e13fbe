// The renderer's geometry on Eigen (single precision, column-major 4x4 as OpenGL reads
// them: Eigen::Matrix4f::data() goes straight to glUniformMatrix4fv). Internal to
// render/: the scene arrives in doubles (scene.h) and is converted once per frame. Eigen
// has the vectors, products and rotations; what it lacks is the few GL-style frames below
// (camera look-at, perspective projection, a frame along a segment).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/scene.h"

namespace heavesim::render {

/// The unit vector along a, or +z for a zero vector (a degenerate triangle's normal).
inline Eigen::Vector3f UnitOr(const Eigen::Vector3f& a) {
  const float l = a.norm();
  return l > 0 ? Eigen::Vector3f(a / l) : Eigen::Vector3f::UnitZ();
}

inline Eigen::Vector3f ToVector3f(const Vec3d& v) { return {float(v.x), float(v.y), float(v.z)}; }

/// Applies the matrix to a point (w = 1); returns x, y, z and writes w.
inline Eigen::Vector3f TransformPoint(const Eigen::Matrix4f& a, const Eigen::Vector3f& p, float* w_out = nullptr) {
  const Eigen::Vector4f h = a * p.homogeneous();
  if (w_out) *w_out = h.w();
  return h.head<3>();
}

/// Columns: the images of the x, y and z axes, then the translation.
inline Eigen::Matrix4f FromBasis(const Eigen::Vector3f& ex, const Eigen::Vector3f& ey, const Eigen::Vector3f& ez,
                                 const Eigen::Vector3f& origin) {
  Eigen::Matrix4f r = Eigen::Matrix4f::Identity();
  r.block<3, 1>(0, 0) = ex;
  r.block<3, 1>(0, 1) = ey;
  r.block<3, 1>(0, 2) = ez;
  r.block<3, 1>(0, 3) = origin;
  return r;
}

inline Eigen::Matrix4f Translate(const Eigen::Vector3f& t) {
  return Eigen::Affine3f(Eigen::Affine3f::Identity()).translate(t).matrix();
}
inline Eigen::Matrix4f Scale(const Eigen::Vector3f& s) {
  return Eigen::Affine3f(Eigen::Affine3f::Identity()).scale(s).matrix();
}
inline Eigen::Matrix4f RotateZ(float a) {
  return Eigen::Affine3f(Eigen::Affine3f::Identity()).rotate(Eigen::AngleAxisf(a, Eigen::Vector3f::UnitZ())).matrix();
}

/// Rotation of a quaternion (w, x, y, z), normalised first.
inline Eigen::Matrix4f Rotation(const Quatd& q) {
  Eigen::Matrix4f r = Eigen::Matrix4f::Identity();
  r.topLeftCorner<3, 3>() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix().cast<float>();
  return r;
}

/// A frame whose x axis runs from `from` to `to` (length kept in the x column when
/// stretch is set), its z axis as close to `up` as x allows: booms, ropes, slings.
inline Eigen::Matrix4f AlongSegment(const Eigen::Vector3f& from, const Eigen::Vector3f& to, const Eigen::Vector3f& up,
                                    bool stretch) {
  const Eigen::Vector3f d = to - from;
  const float length = d.norm();
  const Eigen::Vector3f ex = UnitOr(d);
  Eigen::Vector3f ey = up.cross(ex);
  if (ey.norm() < 1e-4f) ey = Eigen::Vector3f::UnitX().cross(ex);
  ey = UnitOr(ey);
  const Eigen::Vector3f ez = ex.cross(ey);
  return FromBasis(stretch ? Eigen::Vector3f(ex * length) : ex, ey, ez, from);
}

/// The view matrix of an eye looking at target (OpenGL convention: the camera looks down -z).
inline Eigen::Matrix4f LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = UnitOr(target - eye);
  const Eigen::Vector3f s = UnitOr(f.cross(up));
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f r = Eigen::Matrix4f::Identity();
  r.block<1, 3>(0, 0) = s.transpose();
  r.block<1, 3>(1, 0) = u.transpose();
  r.block<1, 3>(2, 0) = -f.transpose();
  r(0, 3) = -s.dot(eye);
  r(1, 3) = -u.dot(eye);
  r(2, 3) = f.dot(eye);
  return r;
}

/// OpenGL's perspective projection (depth to [-1, 1]).
inline Eigen::Matrix4f Perspective(float fov_y_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(fov_y_rad / 2);
  Eigen::Matrix4f r = Eigen::Matrix4f::Zero();
  r(0, 0) = t / aspect;
  r(1, 1) = t;
  r(2, 2) = (far_m + near_m) / (near_m - far_m);
  r(3, 2) = -1;
  r(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  return r;
}

}  // namespace heavesim::render
