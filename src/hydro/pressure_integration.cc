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

PressureIntegral IntegratePositivePressure(const std::vector<std::array<int, 3>>& triangles,
                                           const std::vector<int>* active, const Vec3* r,
                                           const double* p, const double* area) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double wetted = 0.0;
  const std::size_t n = active ? active->size() : triangles.size();
  for (std::size_t s = 0; s < n; ++s) {
    const int t = active ? (*active)[s] : static_cast<int>(s);
    const std::array<int, 3>& tri = triangles[t];
    const double p0 = p[tri[0]], p1 = p[tri[1]], p2 = p[tri[2]];
    const int mask = (p0 > 0.0) | ((p1 > 0.0) << 1) | ((p2 > 0.0) << 2);
    if (mask == 0) continue;  // dry
    const Vec3& r0 = r[tri[0]];
    const Vec3& r1 = r[tri[1]];
    const Vec3& r2 = r[tri[2]];
    double f;
    Vec3 g;
    double frac = 1.0;
    if (mask == 7) {
      // wholly wet
      const double sp = p0 + p1 + p2;
      f = sp / 3.0;
      g = (sp * (r0 + r1 + r2) + p0 * r0 + p1 * r1 + p2 * r2) / 12.0;
    } else if (mask == 1 || mask == 2 || mask == 4) {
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
    // vector area a = A n; force -f a, moment -g x a (g = int p r dA / A)
    const Vec3 a = 0.5 * (r1 - r0).cross(r2 - r0);
    force -= f * a;
    moment -= g.cross(a);
    wetted += frac * area[t];
  }
  return {force, moment, wetted};
}

std::vector<double> TriangleAreas(const HullMesh& mesh) {
  std::vector<double> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices_m[t[0]];
    out.push_back(0.5 * (mesh.vertices_m[t[1]] - a).cross(mesh.vertices_m[t[2]] - a).norm());
  }
  return out;
}

PressureIntegral StillWaterWrench(const HullMesh& mesh, const std::vector<double>& areas,
                                  const Pose& pose, double rho_g, std::vector<Vec3>& r,
                                  std::vector<double>& p) {
  const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
  const std::size_t n = mesh.vertices_m.size();
  r.resize(n);
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = R * mesh.vertices_m[i];
    p[i] = -rho_g * (pose.position_m.z() + r[i].z());
  }
  return IntegratePositivePressure(mesh.triangles, nullptr, r.data(), p.data(), areas.data());
}

}  // namespace heavesim::hydro_internal
