// The reference the hull's pressure integral is checked against: the wave field's own
// pressure (WaveField::PressureAt) at every vertex of the hull in a pose, integrated over
// every triangle in world axes: no dry skip, no body-axis tables, no precomputed arms.
// The clipping is its own too: each triangle is cut to the polygon where the linear
// pressure is positive (Sutherland-Hodgman against p = 0) and that polygon integrated as
// a fan, where src/hydro subtracts corner triangles.
#pragma once

#include <vector>

#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"

namespace heavesim::testing {

namespace field_integral_detail {

struct Node {
  Vec3 r;
  double p;
};

// int p dA and int p r dA of the linear p over one triangle (exact for linear p)
inline void AddTriangle(const Node& a, const Node& b, const Node& c, hydro_internal::PressureIntegral& out) {
  const Vec3 area_vector = 0.5 * (b.r - a.r).cross(c.r - a.r);
  const double area = area_vector.norm();
  if (area == 0.0) return;
  const double sp = a.p + b.p + c.p;
  const Vec3 g = (sp * (a.r + b.r + c.r) + a.p * a.r + b.p * b.r + c.p * c.r) / 12.0;  // int p r dA / A
  out.force_N -= (sp / 3.0) * area_vector;
  out.moment_Nm -= g.cross(area_vector);
  out.wetted_area_m2 += area;
}

}  // namespace field_integral_detail

inline hydro_internal::PressureIntegral FieldPressureIntegral(const HullModel& h, const WaveField& sea,
                                                              const Pose& pose, double t_s) {
  using field_integral_detail::Node;
  std::vector<Vec3> r, x;  // vertices about the CoG in the world frame, and in the world
  for (const Vec3& v : h.mesh_body.vertices_m) {
    r.push_back(pose.orientation.toRotationMatrix() * v);
    x.push_back(r.back() + pose.position_m);
  }
  std::vector<double> p;
  sea.PressureAt(x, t_s, p);
  hydro_internal::PressureIntegral out;
  for (const auto& tri : h.mesh_body.triangles) {
    // the part of the triangle where p > 0, as a polygon (at most 4 corners)
    std::vector<Node> poly;
    for (int i = 0; i < 3; ++i) {
      const Node cur{r[tri[i]], p[tri[i]]};
      const Node next{r[tri[(i + 1) % 3]], p[tri[(i + 1) % 3]]};
      if (cur.p > 0.0) poly.push_back(cur);
      if ((cur.p > 0.0) != (next.p > 0.0)) {
        const double s = cur.p / (cur.p - next.p);
        poly.push_back({cur.r + s * (next.r - cur.r), 0.0});
      }
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      field_integral_detail::AddTriangle(poly[0], poly[k], poly[k + 1], out);
  }
  return out;
}

}  // namespace heavesim::testing
