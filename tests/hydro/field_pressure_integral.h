// The reference the hull's pressure integral is checked against: the wave field's own
// pressure (WaveField::PressureAt) at every vertex of the hull in a pose, integrated over
// every triangle: no dry skip, no body-axis tables.
#pragma once

#include <vector>

#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"

namespace heavesim::testing {

inline hydro_internal::PressureIntegral FieldPressureIntegral(const HullModel& h, const WaveField& sea,
                                                              const Pose& pose, double t_s) {
  std::vector<Vec3> r, x;  // vertices about the CoG in the world frame, and in the world
  for (const Vec3& v : h.mesh_body.vertices_m) {
    r.push_back(pose.orientation.toRotationMatrix() * v);
    x.push_back(r.back() + pose.position_m);
  }
  std::vector<double> p;
  sea.PressureAt(x, t_s, p);
  const std::vector<double> areas = hydro_internal::TriangleAreas(h.mesh_body);
  return hydro_internal::IntegratePositivePressure(h.mesh_body.triangles, nullptr, r.data(), p.data(), areas.data());
}

}  // namespace heavesim::testing
