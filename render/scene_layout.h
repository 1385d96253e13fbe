// Where each part is drawn for a snapshot: the model matrices of hull, crane, rope,
// hook, slings and load, from the poses alone (no GL here).
//
//   hull      T(hull_position) R(hull_orientation) T(-hull_cog_in_mesh)
//   pedestal  hull * T(crane_base_in_mesh) Rz(slew), slew towards the boom tip
//   boom      from the top centre of the pedestal mesh to boom_tip_m, stretched
//   payload   T(load_position) R(load_orientation) S(payload_size_m)
//   slings    from the hook's lowest point to the payload's four top corners
//   hook      hanging on the rope's line, its lowest point a sling height above the payload
//   rope      boom tip to hook, a thin cylinder (at least ~1.5 px wide on screen)
#pragma once

#include <vector>

#include "render/camera.h"
#include "render/scene.h"
#include "render/transforms.h"

namespace heavesim::render {

enum class Part { kHull, kPedestal, kBoom, kHook, kPayload, kRope, kSling };

struct PartInstance {
  Part part;
  Eigen::Matrix4f model;
};

/// Sizes read from the meshes once.
struct PartDims {
  float boom_foot_z_m = 8.0f;  // top of the pedestal mesh, above its foot
  float hook_depth_m = 2.0f;   // rope end (hook origin) to the hook's lowest point
  Eigen::Vector3f pedestal_lo_m{-1.5f, -1.5f, 0.0f}, pedestal_hi_m{1.5f, 1.5f, 8.0f};  // its bounding box
  float boom_radius_m = 0.6f;  // half the smaller side of the boom mesh's section
};

std::vector<PartInstance> LayoutScene(const SceneSnapshot& scene, const RenderSettings& settings, const PartDims& dims,
                                      const Camera& camera);

/// A capsule standing in for a part in the sun's shadow test: the points within radius_m
/// of the segment a-b.
struct ShadowCaster {
  Part part;
  Eigen::Vector3f a_m, b_m;
  float radius_m;
};

/// The pedestal (its bounding box's smaller half-width, foot to top), the boom (its
/// section, foot to tip) and the load (upright, half its larger horizontal side), from
/// the laid-out parts. The hull casts none: convex, it shades itself by its normals alone.
std::vector<ShadowCaster> ShadowCasters(const std::vector<PartInstance>& parts, const RenderSettings& settings,
                                        const PartDims& dims);

}  // namespace heavesim::render
