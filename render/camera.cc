#include "render/camera.h"

#include <cmath>
#include <stdexcept>

namespace heavesim::render {

const std::vector<std::string>& CameraPresetNames() {
  static const std::vector<std::string> kNames = {"side", "overview", "follow-load"};
  return kNames;
}

void CheckCameraPreset(const std::string& name) {
  for (const auto& n : CameraPresetNames())
    if (n == name) return;
  std::string valid;
  for (const auto& n : CameraPresetNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("render camera: unknown preset '" + name + "' (valid: " + valid + ")");
}

namespace {

// the boom's horizontal direction in the world: the hull's yaw plus the crane's slew in
// the hull frame (constant for a rigid crane), so roll and pitch do not shake the camera
float BoomAzimuth(const SceneSnapshot& s) {
  const Quatd& q = s.hull_orientation;
  const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
  // the tip in the hull frame: R^T (tip - position) + cog
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  const double w = q.w, x = -q.x, y = -q.y, z = -q.z;  // the inverse rotation (unit quaternion)
  const double px = s.boom_tip_m.x - s.hull_position_m.x, py = s.boom_tip_m.y - s.hull_position_m.y,
               pz = s.boom_tip_m.z - s.hull_position_m.z;
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const double cx = y * pz - z * py, cy = z * px - x * pz, cz = x * py - y * px;
  const double hx = px + (2 * w * cx + 2 * (y * cz - z * cy)) / n2;
  const double hy = py + (2 * w * cy + 2 * (z * cx - x * cz)) / n2;
  const double dx = hx + s.hull_cog_in_mesh_m.x - s.crane_base_in_mesh_m.x;
  const double dy = hy + s.hull_cog_in_mesh_m.y - s.crane_base_in_mesh_m.y;
  const double slew = (std::abs(dx) + std::abs(dy) > 1e-6) ? std::atan2(dy, dx) : 1.5707963;
  return static_cast<float>(yaw + slew);
}

}  // namespace

Camera MakeCamera(const std::string& name, const SceneSnapshot& scene) {
  CheckCameraPreset(name);
  // the hull's horizontal position only: its heave and roll show against a still camera
  const Eigen::Vector3f hull{float(scene.hull_position_m.x), float(scene.hull_position_m.y), 0.0f};
  const Eigen::Vector3f load = ToVector3f(scene.load_position_m);
  // u: along the boom (outboard), v: across it, to the right of u seen from above
  const float az = BoomAzimuth(scene);
  const Eigen::Vector3f u{std::cos(az), std::sin(az), 0.0f}, v{std::sin(az), -std::cos(az), 0.0f};
  Camera c;
  if (name == "side") {
    // level, square to the plane of boom and rope: the outreach and the rope over the side
    c.target_m = {0.5f * (hull.x() + load.x()), 0.5f * (hull.y() + load.y()), 14.0f};
    c.eye_m = c.target_m + v * 72.0f + Eigen::Vector3f{0.0f, 0.0f, 2.0f};
  } else if (name == "overview") {
    c.target_m = {0.5f * (hull.x() + load.x()), 0.5f * (hull.y() + load.y()), 8.0f};
    c.eye_m = c.target_m + v * 75.0f + u * 60.0f + Eigen::Vector3f{0.0f, 0.0f, 55.0f};
  } else {  // follow-load
    c.target_m = load + Eigen::Vector3f{0.0f, 0.0f, 2.0f};
    c.eye_m = load + v * 16.0f + u * 20.0f + Eigen::Vector3f{0.0f, 0.0f, 6.0f};
    c.fov_y_rad = 0.80f;
  }
  return c;
}

Eigen::Matrix4f ViewMatrix(const Camera& camera) { return LookAt(camera.eye_m, camera.target_m, camera.up); }

Eigen::Matrix4f ProjectionMatrix(const Camera& camera, float aspect) {
  return Perspective(camera.fov_y_rad, aspect, camera.near_m, camera.far_m);
}

}  // namespace heavesim::render
