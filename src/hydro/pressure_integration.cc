// Exact integration of a clipped linear pressure over a triangle.
//
// On a triangle with vertex pressures p0, p1, p2 (linear in between) and area A:
//   int p dA     = A (p0 + p1 + p2) / 3
//   int p r dA   = A / 12 [ (p0 + p1 + p2)(r0 + r1 + r2) + p0 r0 + p1 r1 + p2 r2 ]
// (int l_i l_j dA = A (1 + delta_ij) / 12 for the barycentric coordinates l). Where the
// sign of p changes, the zero line cuts off a corner triangle at the odd vertex k; its
// other corners sit at fractions t_i = p_k / (p_k - p_i) along the edges from k, so its
// area is t_i t_j A and its integrals follow from the same formulas with two zero
// pressures. One positive vertex: the corner is the wetted part. Two: the wetted quad is
// the whole triangle minus the (negative) corner, which is exact because p is linear.
//
// A wholly wet triangle's moment is linear in its vertex pressures: with c = r0 + r1 + r2
// and the vector area a, (int p r dA / A) x a = sum_i p_i (c + r_i) x a / 12. The three
// arms are fixed in the mesh's axes, so MakeIntegrationTriangles computes them once and a
// call integrates in the mesh's axes (the caller rotates the result): on the wet bottom
// and sides, most of a hull, a triangle then costs twelve multiply-adds.
#include "hydro/pressure_integration.h"

namespace heavesim::hydro_internal {
namespace {

// integrals over the corner at k, divided by the full area A: f = int p / A,
// g = int p r / A; returns the corner's area fraction
inline double Corner(const Vec3& rk, double pk, const Vec3& ri, double pi, const Vec3& rj,
                     double pj, double& f, Vec3& g) {
  const double ti = pk / (pk - pi), tj = pk / (pk - pj);
  const double frac = ti * tj;
  f = frac * pk / 3.0;
  g = (frac * pk / 12.0) * (4.0 * rk + ti * (ri - rk) + tj * (rj - rk));
  return frac;
}

}  // namespace

std::vector<IntegrationTriangle> MakeIntegrationTriangles(const HullMesh& mesh) {
  std::vector<IntegrationTriangle> out;
  out.reserve(mesh.triangles.size());
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Vec3& r0 = mesh.vertices_m[t[0]];
    const Vec3& r1 = mesh.vertices_m[t[1]];
    const Vec3& r2 = mesh.vertices_m[t[2]];
    IntegrationTriangle tri;
    tri.vertex = t;
    tri.vector_area_m2 = 0.5 * (r1 - r0).cross(r2 - r0);
    tri.area_m2 = tri.vector_area_m2.norm();
    const Vec3 c = r0 + r1 + r2;
    for (int i = 0; i < 3; ++i) tri.wet_arm[i] = (c + mesh.vertices_m[t[i]]).cross(tri.vector_area_m2) / 12.0;
    out.push_back(tri);
  }
  return out;
}

PressureIntegral IntegratePositivePressure(const std::vector<IntegrationTriangle>& triangles,
                                           const std::vector<int>* active, const Vec3* r,
                                           const double* p) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double wetted = 0.0;
  const std::size_t n = active ? active->size() : triangles.size();
  for (std::size_t s = 0; s < n; ++s) {
    const IntegrationTriangle& tri = triangles[active ? (*active)[s] : s];
    const int v0 = tri.vertex[0], v1 = tri.vertex[1], v2 = tri.vertex[2];
    const double p0 = p[v0], p1 = p[v1], p2 = p[v2];
    const int mask = (p0 > 0.0) | ((p1 > 0.0) << 1) | ((p2 > 0.0) << 2);
    if (mask == 0) continue;  // dry
    const Vec3& a = tri.vector_area_m2;
    if (mask == 7) {  // wholly wet: force -f a, moment -g x a
      force -= ((p0 + p1 + p2) / 3.0) * a;
      moment -= p0 * tri.wet_arm[0] + p1 * tri.wet_arm[1] + p2 * tri.wet_arm[2];
      wetted += tri.area_m2;
      continue;
    }
    const Vec3& r0 = r[v0];
    const Vec3& r1 = r[v1];
    const Vec3& r2 = r[v2];
    double f, frac;
    Vec3 g;
    if (mask == 1 || mask == 2 || mask == 4) {
      // one wet corner
      if (mask == 1)
        frac = Corner(r0, p0, r1, p1, r2, p2, f, g);
      else if (mask == 2)
        frac = Corner(r1, p1, r2, p2, r0, p0, f, g);
      else
        frac = Corner(r2, p2, r0, p0, r1, p1, f, g);
    } else {
      // one dry corner: the whole triangle minus it
      const double sp = p0 + p1 + p2;
      f = sp / 3.0;
      g = (sp * (r0 + r1 + r2) + p0 * r0 + p1 * r1 + p2 * r2) / 12.0;
      double fc;
      Vec3 gc;
      if (mask == 6)
        frac = 1.0 - Corner(r0, p0, r1, p1, r2, p2, fc, gc);
      else if (mask == 5)
        frac = 1.0 - Corner(r1, p1, r2, p2, r0, p0, fc, gc);
      else
        frac = 1.0 - Corner(r2, p2, r0, p0, r1, p1, fc, gc);
      f -= fc;
      g -= gc;
    }
    force -= f * a;
    moment -= g.cross(a);
    wetted += frac * tri.area_m2;
  }
  return {force, moment, wetted};
}

PressureIntegral StillWaterWrench(const HullMesh& mesh, const std::vector<IntegrationTriangle>& triangles,
                                  const Pose& pose, double rho_g, std::vector<double>& p) {
  const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
  const std::size_t n = mesh.vertices_m.size();
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = -rho_g * (pose.position_m.z() + R.row(2).dot(mesh.vertices_m[i]));
  PressureIntegral in = IntegratePositivePressure(triangles, nullptr, mesh.vertices_m.data(), p.data());
  in.force_N = R * in.force_N;
  in.moment_Nm = R * in.moment_Nm;
  return in;
}

}  // namespace heavesim::hydro_internal
