#include "render/snapshot_util.h"

#include <algorithm>
#include <cmath>

namespace heavesim::render {

Quatd FromRollPitchYaw(double roll, double pitch, double yaw) {
  // q = q_z(yaw) q_y(pitch) q_x(roll)
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

Vec3d CraneBaseOnDeck(const Vec3d& tip, double length_m, double beam_m, double deck_z_m, double margin_m) {
  const double x_max = std::max(0.0, length_m / 2 - margin_m), y_max = std::max(0.0, beam_m / 2 - margin_m);
  return {std::clamp(tip.x, -x_max, x_max), std::clamp(tip.y, -y_max, y_max), deck_z_m};
}

}  // namespace heavesim::render
