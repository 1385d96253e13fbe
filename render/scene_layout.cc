#include "render/scene_layout.h"

#include <algorithm>
#include <cmath>

namespace heavesim::render {

namespace {

// a frame with z along `z_axis` (the hook hangs on the rope's line)
M4 FrameAlongZ(V3 origin, V3 z_axis) {
  const V3 ez = Normalize(z_axis);
  V3 ex = Cross(V3{0, 1, 0}, ez);
  if (Length(ex) < 1e-4f) ex = Cross(V3{0, 0, 1}, ez);
  ex = Normalize(ex);
  return FromBasis(ex, Cross(ez, ex), ez, origin);
}

// a cylinder of the given radius from a to b (the unit cylinder runs along +x)
M4 Cylinder(V3 a, V3 b, float radius_m) {
  return AlongSegment(a, b, V3{0, 0, 1}, true) * Scale({1.0f, radius_m, radius_m});
}

}  // namespace

std::vector<PartInstance> LayoutScene(const SceneSnapshot& s, const RenderSettings& settings, const PartDims& dims,
                                      const Camera& camera) {
  std::vector<PartInstance> parts;
  const M4 hull_rotation = Rotation(s.hull_orientation);
  const M4 hull = Translate(ToV3(s.hull_position_m)) * hull_rotation * Translate(ToV3(s.hull_cog_in_mesh_m) * -1.0f);
  parts.push_back({Part::kHull, hull});

  // the pedestal turns (slews) to face the boom tip, seen in the hull frame
  const V3 tip = ToV3(s.boom_tip_m);
  const V3 base = ToV3(s.crane_base_in_mesh_m);
  const V3 rel = tip - ToV3(s.hull_position_m);
  const V3 ex{hull_rotation.m[0], hull_rotation.m[1], hull_rotation.m[2]};
  const V3 ey{hull_rotation.m[4], hull_rotation.m[5], hull_rotation.m[6]};
  const V3 ez{hull_rotation.m[8], hull_rotation.m[9], hull_rotation.m[10]};
  const V3 tip_in_hull = V3{Dot(rel, ex), Dot(rel, ey), Dot(rel, ez)} + ToV3(s.hull_cog_in_mesh_m);
  const float slew = std::atan2(tip_in_hull.y - base.y, tip_in_hull.x - base.x);
  const M4 pedestal = hull * Translate(base) * RotateZ(slew);
  parts.push_back({Part::kPedestal, pedestal});

  // the boom: foot at the pedestal's top centre, stretched to the tip, its z near the hull's up
  const V3 foot = TransformPoint(pedestal, {0, 0, dims.boom_foot_z_m});
  parts.push_back({Part::kBoom, AlongSegment(foot, tip, ez, true)});

  // the payload box and its top corners
  const V3 load = ToV3(s.load_position_m);
  const V3 size = ToV3(settings.payload_size_m);
  const M4 payload = Translate(load) * Rotation(s.load_orientation) * Scale(size);
  parts.push_back({Part::kPayload, payload});

  // the hook on the line from the load to the boom tip, a sling height above the payload
  const V3 up_rope = Normalize(tip - load);
  const V3 top = TransformPoint(payload, {0, 0, 0.5f});
  const float sling_h = 0.6f * std::max(size.x, size.y);
  const V3 sling_point = top + up_rope * sling_h;
  const V3 hook_origin = sling_point + up_rope * dims.hook_depth_m;
  parts.push_back({Part::kHook, FrameAlongZ(hook_origin, up_rope)});

  // ropes at least ~1.5 px wide at their distance: a 0.1 m wire would vanish in a wide shot
  const float px_per_m_at_1m = settings.height_px / (2.0f * std::tan(camera.fov_y_rad / 2));
  auto radius = [&](V3 a, V3 b, float r_m) {
    const float d = Length((a + b) * 0.5f - camera.eye_m);
    return std::max(r_m, 0.75f * d / px_per_m_at_1m);
  };
  parts.push_back({Part::kRope, Cylinder(tip, hook_origin, radius(tip, hook_origin, 0.05f))});
  for (float cx : {-0.5f, 0.5f})
    for (float cy : {-0.5f, 0.5f}) {
      const V3 corner = TransformPoint(payload, {cx * 0.95f, cy * 0.95f, 0.5f});
      parts.push_back({Part::kSling, Cylinder(sling_point, corner, radius(sling_point, corner, 0.03f))});
    }
  return parts;
}

}  // namespace heavesim::render
