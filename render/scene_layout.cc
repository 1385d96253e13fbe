#include "render/scene_layout.h"

#include <algorithm>
#include <cmath>

namespace heavesim::render {

namespace {

// a frame with z along `z_axis` (the hook hangs on the rope's line)
Eigen::Matrix4f FrameAlongZ(Eigen::Vector3f origin, Eigen::Vector3f z_axis) {
  const Eigen::Vector3f ez = UnitOr(z_axis);
  Eigen::Vector3f ex = Eigen::Vector3f::UnitY().cross(ez);
  if (ex.norm() < 1e-4f) ex = Eigen::Vector3f::UnitZ().cross(ez);
  ex = UnitOr(ex);
  return FromBasis(ex, ez.cross(ex), ez, origin);
}

// a cylinder of the given radius from a to b (the unit cylinder runs along +x)
Eigen::Matrix4f Cylinder(Eigen::Vector3f a, Eigen::Vector3f b, float radius_m) {
  return AlongSegment(a, b, Eigen::Vector3f{0, 0, 1}, true) * Scale({1.0f, radius_m, radius_m});
}

}  // namespace

std::vector<PartInstance> LayoutScene(const SceneSnapshot& s, const RenderSettings& settings, const PartDims& dims,
                                      const Camera& camera) {
  std::vector<PartInstance> parts;
  const Eigen::Matrix4f hull_rotation = Rotation(s.hull_orientation);
  const Eigen::Matrix4f hull = Translate(ToVector3f(s.hull_position_m)) * hull_rotation * Translate(ToVector3f(s.hull_cog_in_mesh_m) * -1.0f);
  parts.push_back({Part::kHull, hull});

  // the pedestal turns (slews) to face the boom tip, seen in the hull frame
  const Eigen::Vector3f tip = ToVector3f(s.boom_tip_m);
  const Eigen::Vector3f base = ToVector3f(s.crane_base_in_mesh_m);
  const Eigen::Vector3f rel = tip - ToVector3f(s.hull_position_m);
  const Eigen::Matrix3f axes = hull_rotation.topLeftCorner<3, 3>();  // columns: the hull's x, y, z
  const Eigen::Vector3f ez = axes.col(2);
  const Eigen::Vector3f tip_in_hull = axes.transpose() * rel + ToVector3f(s.hull_cog_in_mesh_m);
  const float slew = std::atan2(tip_in_hull.y() - base.y(), tip_in_hull.x() - base.x());
  const Eigen::Matrix4f pedestal = hull * Translate(base) * RotateZ(slew);
  parts.push_back({Part::kPedestal, pedestal});

  // the boom: foot at the pedestal's top centre, stretched to the tip, its z near the hull's up
  const Eigen::Vector3f foot = TransformPoint(pedestal, {0, 0, dims.boom_foot_z_m});
  parts.push_back({Part::kBoom, AlongSegment(foot, tip, ez, true)});

  // the payload box and its top corners
  const Eigen::Vector3f load = ToVector3f(s.load_position_m);
  const Eigen::Vector3f size = ToVector3f(settings.payload_size_m);
  const Eigen::Matrix4f payload = Translate(load) * Rotation(s.load_orientation) * Scale(size);
  parts.push_back({Part::kPayload, payload});

  // the hook on the line from the load to the boom tip, a sling height above the payload
  const Eigen::Vector3f up_rope = UnitOr(tip - load);
  const Eigen::Vector3f top = TransformPoint(payload, {0, 0, 0.5f});
  const float sling_h = 0.6f * std::max(size.x(), size.y());
  const Eigen::Vector3f sling_point = top + up_rope * sling_h;
  const Eigen::Vector3f hook_origin = sling_point + up_rope * dims.hook_depth_m;
  parts.push_back({Part::kHook, FrameAlongZ(hook_origin, up_rope)});

  // ropes at least ~1.5 px wide at their distance: a 0.1 m wire would vanish in a wide shot
  const float px_per_m_at_1m = settings.height_px / (2.0f * std::tan(camera.fov_y_rad / 2));
  auto radius = [&](Eigen::Vector3f a, Eigen::Vector3f b, float r_m) {
    const float d = ((a + b) * 0.5f - camera.eye_m).norm();
    return std::max(r_m, 0.75f * d / px_per_m_at_1m);
  };
  parts.push_back({Part::kRope, Cylinder(tip, hook_origin, radius(tip, hook_origin, 0.05f))});
  for (float cx : {-0.5f, 0.5f})
    for (float cy : {-0.5f, 0.5f}) {
      const Eigen::Vector3f corner = TransformPoint(payload, {cx * 0.95f, cy * 0.95f, 0.5f});
      parts.push_back({Part::kSling, Cylinder(sling_point, corner, radius(sling_point, corner, 0.03f))});
    }
  return parts;
}

std::vector<ShadowCaster> ShadowCasters(const std::vector<PartInstance>& parts, const RenderSettings& settings,
                                        const PartDims& dims) {
  std::vector<ShadowCaster> casters;
  for (const PartInstance& p : parts) {
    if (p.part == Part::kPedestal) {
      const Eigen::Vector3f lo = dims.pedestal_lo_m, hi = dims.pedestal_hi_m;
      const float r = 0.5f * std::min(hi.x() - lo.x(), hi.y() - lo.y());
      const float cx = 0.5f * (lo.x() + hi.x()), cy = 0.5f * (lo.y() + hi.y());
      casters.push_back({p.part, TransformPoint(p.model, {cx, cy, lo.z()}),
                         TransformPoint(p.model, {cx, cy, std::max(lo.z(), hi.z() - r)}), r});
    } else if (p.part == Part::kBoom) {
      casters.push_back({p.part, TransformPoint(p.model, {0, 0, 0}), TransformPoint(p.model, {1, 0, 0}), dims.boom_radius_m});
    } else if (p.part == Part::kPayload) {
      // the unit cube scaled to the payload's size: upright through its centre
      const Vec3d& size = settings.payload_size_m;
      const float r = 0.5f * float(std::max(size.x, size.y));
      const float half = std::max(0.0f, 0.5f * float(size.z) - r) / float(size.z);  // in the unit cube
      casters.push_back({p.part, TransformPoint(p.model, {0, 0, -half}), TransformPoint(p.model, {0, 0, half}), r});
    }
  }
  return casters;
}

}  // namespace heavesim::render
