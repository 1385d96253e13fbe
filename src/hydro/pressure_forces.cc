// PressureHullForces: integrate p = max(0, WaveField pressure) over the hull mesh.
//
// Per call: rotate the body vertices, drop the triangles that lie wholly above the
// highest the sea can reach (their pressure is negative everywhere), evaluate the sea's
// pressure once at each vertex the rest use, and integrate the linear interpolant of
// the vertex pressures exactly over each triangle's part where it is positive
// (pressure_integration.cc). Hydrostatics and Froude-Krylov come together: in still
// water (or at the start of the ramp) the same sum is the buoyancy and its moment.
// Departs from the paper: the paper's closed forms (2), (3) are linear and box-only;
// this follows the instantaneous wetted surface of any shape.
#include <algorithm>
#include <limits>

#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"

namespace heavesim {

PressureHullForces::PressureHullForces(const HullModel& hull, const WaveField& waves)
    : hull_(hull), waves_(waves), areas_(hydro_internal::TriangleAreas(hull.mesh_body)) {
  // all scratch sized once here, so Compute never allocates
  const std::size_t nv = hull.mesh_body.vertices_m.size();
  world_vertices_.resize(nv);
  pressure_.resize(nv);
  stamp_.assign(nv, 0u);
  active_.reserve(hull.mesh_body.triangles.size());
  point_vertex_.reserve(nv);
  points_.reserve(nv);
  point_pressure_.reserve(nv);
}

Wrench PressureHullForces::Compute(const Pose& cog_pose, double t_s) const {
  const HullMesh& mesh = hull_.mesh_body;
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  const Vec3& c = cog_pose.position_m;
  const std::size_t nv = mesh.vertices_m.size();

  // vertices relative to the CoG in world axes (the moment arms)
  for (std::size_t i = 0; i < nv; ++i) world_vertices_[i] = R * mesh.vertices_m[i];

  // a new stamp per call marks the vertices evaluated in this call (0 is never used)
  if (++generation_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }

  // triangles wholly above z = max |eta| are dry: there p <= rho g (sum a - z) < 0
  const double dry_above = waves_.MaxElevationBound() - c.z();  // in CoG-relative z
  active_.clear();
  points_.clear();
  point_vertex_.clear();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const double zmin = std::min(
        {world_vertices_[tri[0]].z(), world_vertices_[tri[1]].z(), world_vertices_[tri[2]].z()});
    if (zmin > dry_above) continue;
    active_.push_back(static_cast<int>(t));
    for (int v : tri) {
      if (stamp_[v] == generation_) continue;  // shared vertex: evaluated once
      stamp_[v] = generation_;
      point_vertex_.push_back(v);
      points_.push_back(world_vertices_[v] + c);
    }
  }

  // the sea's pressure at the distinct vertices in use, then back onto the vertices
  waves_.PressureAt(points_, t_s, point_pressure_);
  for (std::size_t j = 0; j < points_.size(); ++j) pressure_[point_vertex_[j]] = point_pressure_[j];

  const hydro_internal::PressureIntegral in = hydro_internal::IntegratePositivePressure(
      mesh.triangles, &active_, world_vertices_.data(), pressure_.data(), areas_.data());
  last_wetted_area_m2_ = in.wetted_area_m2;
  Wrench w;
  w.force_N = in.force_N;
  w.moment_Nm = in.moment_Nm;
  return w;
}

}  // namespace heavesim
