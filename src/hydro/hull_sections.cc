#include "hydro/hull_sections.h"

#include <algorithm>
#include <cmath>

namespace heavesim {

// Points are ordered by their angle about the centreline at mid-draft, which is the
// contour's order for any section star-shaped about that point (barge and ship sections
// are).
HalfSection SliceHalfSection(const HullMesh& mesh, double x_m, double waterline_m) {
  std::vector<Vec2> pts;
  const auto clip_add = [&](Vec2 a, Vec2 b) {
    // keep the part with y >= 0 and z <= waterline
    const auto clip = [](Vec2& p, Vec2& q, int axis, double bound, bool keep_below) -> bool {
      const double fp = keep_below ? bound - p(axis) : p(axis) - bound;
      const double fq = keep_below ? bound - q(axis) : q(axis) - bound;
      if (fp < 0.0 && fq < 0.0) return false;
      if (fp < 0.0) p = p + (q - p) * (fp / (fp - fq));
      if (fq < 0.0) q = q + (p - q) * (fq / (fq - fp));
      return true;
    };
    if (!clip(a, b, 0, 0.0, false)) return;
    if (!clip(a, b, 1, waterline_m, true)) return;
    pts.push_back(a);
    pts.push_back(b);
  };
  for (const auto& t : mesh.triangles) {
    Vec2 hits[3];
    int n = 0;
    for (int e = 0; e < 3 && n < 3; ++e) {
      const Vec3& p = mesh.vertices_m[t[e]];
      const Vec3& q = mesh.vertices_m[t[(e + 1) % 3]];
      const double fp = p.x() - x_m, fq = q.x() - x_m;
      if ((fp < 0.0) == (fq < 0.0)) continue;
      const double s = fp / (fp - fq);
      const Vec3 h = p + s * (q - p);
      hits[n++] = Vec2(h.y(), h.z());
    }
    if (n == 2) clip_add(hits[0], hits[1]);
  }
  HalfSection out;
  if (pts.empty()) return out;
  double z_min = waterline_m;
  for (const Vec2& p : pts) z_min = std::min(z_min, p.y());
  if (!(z_min < waterline_m - 1e-6)) return out;
  const double zc = 0.5 * (z_min + waterline_m);
  const auto angle = [&](const Vec2& p) { return std::atan2(p.x(), zc - p.y()); };
  std::sort(pts.begin(), pts.end(), [&](const Vec2& a, const Vec2& b) { return angle(a) < angle(b); });
  // drop repeats and points on a straight run (corners stay panel ends)
  std::vector<Vec2> chain;
  for (const Vec2& p : pts) {
    if (!chain.empty() && (p - chain.back()).norm() < 1e-6) continue;
    if (chain.size() >= 2) {
      const Vec2 u = chain.back() - chain[chain.size() - 2], v = p - chain.back();
      if (std::abs(u.x() * v.y() - u.y() * v.x()) < 1e-9 * u.norm() * v.norm() && u.dot(v) > 0.0) chain.back() = p;
      else chain.push_back(p);
    } else {
      chain.push_back(p);
    }
  }
  if (chain.size() < 2 || std::abs(chain.front().x()) > 1e-6 || std::abs(chain.back().y() - waterline_m) > 1e-6)
    return out;
  for (Vec2& p : chain) p.y() -= waterline_m;
  chain.front().x() = 0.0;
  chain.back().y() = 0.0;
  out.points_m = chain;
  return out;
}

}  // namespace heavesim
