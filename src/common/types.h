// Plain value types shared by every block. World frame: x east, y north, z up
// (Bullet's convention); the paper's NED angles are converted where they are used.
#pragma once

#include <Eigen/Geometry>

namespace heavesim {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// A rigid body's placement: position of its reference point and its orientation,
/// both in the world frame.
struct Pose {
  Vec3 position_m = Vec3::Zero();
  Quat orientation = Quat::Identity();
};

/// Linear and angular velocity of a body in the world frame.
struct Twist {
  Vec3 linear_mps = Vec3::Zero();
  Vec3 angular_rad_s = Vec3::Zero();
};

/// A force and a moment about a stated point, world frame.
struct Wrench {
  Vec3 force_N = Vec3::Zero();
  Vec3 moment_Nm = Vec3::Zero();
  Wrench& operator+=(const Wrench& o) {
    force_N += o.force_N;
    moment_Nm += o.moment_Nm;
    return *this;
  }
};

inline constexpr double kPi = 3.14159265358979323846;
inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace heavesim
