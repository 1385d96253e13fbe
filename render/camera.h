// Camera presets: where the eye is for a snapshot. Stateless (a frame's camera depends
// on that frame only), so rendering a saved run from any time gives the same picture.
#pragma once

#include <string>
#include <vector>

#include "render/scene.h"
#include "render/transforms.h"

namespace heavesim::render {

struct Camera {
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero(), target_m = Eigen::Vector3f::Zero(), up = Eigen::Vector3f::UnitZ();
  float fov_y_rad = 0.70f;  // 40 degrees
  float near_m = 0.5f, far_m = 3000.0f;
};

/// The preset names, in the order the help text lists them: side, overview, follow-load.
const std::vector<std::string>& CameraPresetNames();

/// Throws std::invalid_argument naming the valid presets when `name` is not one of them.
void CheckCameraPreset(const std::string& name);

/// Framed on the boom's horizontal direction (hull yaw + crane slew). side: level and
/// square to the plane of boom and rope (for a boom to port: from ahead of the bow);
/// overview: high three-quarter view from outboard; follow-load: close to the load.
Camera MakeCamera(const std::string& name, const SceneSnapshot& scene);

/// View and projection matrices of a camera for a frame of the given aspect (w / h).
Eigen::Matrix4f ViewMatrix(const Camera& camera);
Eigen::Matrix4f ProjectionMatrix(const Camera& camera, float aspect);

}  // namespace heavesim::render
