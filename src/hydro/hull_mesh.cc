// Hull meshes: the generated box, files (read by heavesim-import.so), refinement, volume and
// bounds.
#include "hydro/hull_mesh.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "hydro/import_module.h"

namespace heavesim {
namespace {

// a coordinate i/n of the way from lo to hi, exactly hi at i = n
double Lerp(double lo, double hi, int i, int n) { return i == n ? hi : lo + (hi - lo) * i / n; }

int PanelCount(double length_m, double panel_m) {
  return std::max(1, static_cast<int>(std::ceil(length_m / panel_m - 1e-9)));
}

// one face of the box: the grid origin + s u + t v (s, t in [0, 1]) with vertices shared
// inside the face; u x v points outwards, so (s, t) order gives counter-clockwise triangles
void AddGridFace(HullMesh& mesh, const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv) {
  const int base = static_cast<int>(mesh.vertices_m.size());
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        // lerp along u then v per coordinate, landing exactly on the far edges
        const double along_u = Lerp(origin[c], origin[c] + u[c], i, nu);
        p[c] = Lerp(along_u, along_u + v[c], j, nv);
      }
      mesh.vertices_m.push_back(p);
    }
  }
  const auto id = [&](int i, int j) { return base + j * (nu + 1) + i; };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
}

// a mesh is in metres about its vessel or load: a coordinate beyond 1000 km is a unit or
// file mistake, and its squares would overflow the volume sums long before 1e300
constexpr double kMaxCoordinateM = 1e6;

// an edge a -> b of non-negative vertex indices as one key
std::uint64_t EdgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// a coordinate's bits, with -0 as +0: equal keys exactly when the (finite) values are equal
std::uint64_t CoordinateBits(double v) { return std::bit_cast<std::uint64_t>(v + 0.0); }

std::string Point(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf;
}

// finite vertices and indices that name one: what the welding and every later step index
std::string VertexAndIndexFault(const HullMesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& v = mesh.vertices_m[i];
    // the reader's numbering, not the file's: the position says which
    if (!v.allFinite()) return "a vertex is not finite: " + Point(v);
    if (v.cwiseAbs().maxCoeff() > kMaxCoordinateM) return "a vertex " + Point(v) + " is more than 1e6 m from the origin";
  }
  const auto n = static_cast<long long>(mesh.vertices_m.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const int v : mesh.triangles[t]) {
      if (v < 0 || v >= n)
        return "triangle " + std::to_string(t + 1) + " names vertex " + std::to_string(static_cast<long long>(v) + 1) +
               " of " + std::to_string(n);
    }
  }
  return {};
}

// merges vertices at bit-identical positions (separate meshes of one file, or vertices
// assimp kept apart for their normals) and drops triangles that collapse; the vertices
// are finite (keys of NaN would break the map's ordering)
void WeldAndClean(HullMesh& mesh) {
  std::map<std::array<std::uint64_t, 3>, int> index;
  std::vector<int> remap(mesh.vertices_m.size());
  std::vector<Vec3> welded;
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& p = mesh.vertices_m[i];
    const std::array<std::uint64_t, 3> key = {CoordinateBits(p.x()), CoordinateBits(p.y()), CoordinateBits(p.z())};
    auto [it, inserted] = index.try_emplace(key, static_cast<int>(welded.size()));
    if (inserted) welded.push_back(p);
    remap[i] = it->second;
  }
  std::vector<std::array<int, 3>> tris;
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[2] == r[0]) continue;
    const Vec3 n = (welded[r[1]] - welded[r[0]]).cross(welded[r[2]] - welded[r[0]]);
    if (n.squaredNorm() == 0.0) continue;
    tris.push_back(r);
  }
  mesh.vertices_m = std::move(welded);
  mesh.triangles = std::move(tris);
}

}  // namespace

HullMesh MakeBoxHull(double length_m, double beam_m, double depth_m, double panel_size_m) {
  if (!(length_m > 0) || !(beam_m > 0) || !(depth_m > 0) || !(panel_size_m > 0)) {
    throw std::invalid_argument(
        "hull: length_m, beam_m, depth_m and panel_size_m must be > 0, "
        "got " +
        std::to_string(length_m) + ", " + std::to_string(beam_m) + ", " + std::to_string(depth_m) +
        ", " + std::to_string(panel_size_m));
  }
  const double L = length_m, B = beam_m, D = depth_m, x0 = -0.5 * L, y0 = -0.5 * B;
  const int nx = PanelCount(L, panel_size_m), ny = PanelCount(B, panel_size_m),
            nz = PanelCount(D, panel_size_m);
  HullMesh mesh;
  AddGridFace(mesh, {x0, y0, 0}, {0, B, 0}, {L, 0, 0}, ny, nx);   // bottom, -z
  AddGridFace(mesh, {x0, y0, D}, {L, 0, 0}, {0, B, 0}, nx, ny);   // deck, +z
  AddGridFace(mesh, {-x0, y0, 0}, {0, B, 0}, {0, 0, D}, ny, nz);  // bow, +x
  AddGridFace(mesh, {x0, y0, 0}, {0, 0, D}, {0, B, 0}, nz, ny);   // stern, -x
  AddGridFace(mesh, {x0, -y0, 0}, {0, 0, D}, {L, 0, 0}, nz, nx);  // port, +y
  AddGridFace(mesh, {x0, y0, 0}, {L, 0, 0}, {0, 0, D}, nx, nz);   // starboard, -y
  return mesh;
}

std::string ClosedSurfaceFault(const HullMesh& mesh) {
  if (std::string fault = VertexAndIndexFault(mesh); !fault.empty()) return fault;
  if (mesh.triangles.empty()) return "has no triangles";
  // a closed, edge-manifold, consistently oriented surface runs every edge once each way
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[EdgeKey(t[e], t[(e + 1) % 3])];
  const auto count = [&](int a, int b) {
    auto it = directed.find(EdgeKey(a, b));
    return it == directed.end() ? 0 : it->second;
  };
  // the first fault in the file's order of triangles
  std::string first;
  for (std::size_t i = 0; i < mesh.triangles.size() && first.empty(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int e = 0; e < 3 && first.empty(); ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      const int along = count(a, b), against = count(b, a);
      if (along == 1 && against == 1) continue;
      const std::string edge = "the edge " + Point(mesh.vertices_m[a]) + " - " + Point(mesh.vertices_m[b]) +
                               " (triangle " + std::to_string(i + 1) + ")";
      if (along + against == 1)
        first = "is open: " + edge + " bounds one triangle only";
      else if (along + against > 2)
        first = "is not edge-manifold: " + edge + " is shared by " + std::to_string(along + against) + " triangles";
      else
        first = "is not consistently oriented: the two triangles at " + edge + " run it the same way";
    }
  }
  if (first.empty()) return {};
  // and how many edges of each kind, each undirected edge counted once
  long open = 0, shared = 0, reversed = 0;
  for (const auto& [k, along] : directed) {
    const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
    const int against = count(b, a);
    if (a > b && against > 0) continue;  // seen as b -> a
    const int sides = along + against;
    open += sides == 1;
    shared += sides > 2;
    reversed += sides == 2 && against != 1;
  }
  return first + " (" + std::to_string(open) + " open edges, " + std::to_string(shared) +
         " of more than two triangles, " + std::to_string(reversed) +
         " run the same way by both; a volume needs a closed, consistently oriented surface)";
}

HullMesh ReadClosedMesh(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    throw MeshError(path, "file too large for a mesh (" + std::to_string(bytes) + " bytes, at most " +
                              std::to_string(kMaxMeshFileBytes) + ")");
  HullMesh mesh;
  try {
    mesh = LoadImportCommands().read_mesh_triangles(path);
  } catch (const std::exception& e) {
    // the reader's message starts with the path
    std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
    throw MeshError(path, "cannot read the mesh: " + what);
  }
  if (std::string fault = VertexAndIndexFault(mesh); !fault.empty()) throw MeshError(path, fault);
  if (mesh.triangles.size() > kMaxMeshTriangles)
    throw MeshError(path, "has " + std::to_string(mesh.triangles.size()) + " triangles, at most " +
                              std::to_string(kMaxMeshTriangles));
  WeldAndClean(mesh);
  if (mesh.triangles.empty()) throw MeshError(path, "no triangles in the file");
  if (std::string fault = ClosedSurfaceFault(mesh); !fault.empty()) throw MeshError(path, fault);
  // an inside-out file (clockwise triangles) encloses a negative volume: turn it round
  if (ComputeVolume(mesh).volume_m3 < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  const double volume = ComputeVolume(mesh).volume_m3;
  const Bounds b = ComputeBounds(mesh);
  const double box = (b.max_m - b.min_m).prod();
  // closed and oriented, the volume no longer depends on the origin; a flat one is none
  if (!(box > 0.0) || !(volume > 1e-9 * box)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "encloses no volume (%.4g m^3 in a %.4g m^3 bounding box)", volume, box);
    throw MeshError(path, buf);
  }
  return mesh;
}

HullMesh LoadHullMesh(const std::string& path, double panel_size_m) {
  HullMesh mesh = ReadClosedMesh(path);
  try {
    SplitLongEdges(mesh, panel_size_m);
  } catch (const MeshError& e) {
    throw MeshError(path, e.fault());
  }
  return mesh;
}

void SplitLongEdges(HullMesh& mesh, double max_edge_m, std::size_t max_triangles) {
  if (!(max_edge_m > 0.0)) {
    throw std::invalid_argument("hull.panel_size_m: must be > 0, got " +
                                std::to_string(max_edge_m));
  }
  const double limit2 = max_edge_m * max_edge_m;
  const auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
           static_cast<std::uint32_t>(std::max(a, b));
  };
  // each pass marks every edge that is too long and splits it at its midpoint; a
  // triangle becomes 2, 3 or 4 by its number of marked edges, so neighbours agree
  for (int pass = 0; pass < 64; ++pass) {
    std::unordered_map<std::uint64_t, int> mid;
    for (const auto& t : mesh.triangles) {
      for (int e = 0; e < 3; ++e) {
        const int a = t[e], b = t[(e + 1) % 3];
        if ((mesh.vertices_m[a] - mesh.vertices_m[b]).squaredNorm() > limit2)
          mid.emplace(key(a, b), -1);
      }
    }
    if (mid.empty()) return;
    const auto marked_edges = [&](const std::array<int, 3>& t) {
      int n = 0;
      for (int e = 0; e < 3; ++e) n += mid.count(key(t[e], t[(e + 1) % 3])) ? 1 : 0;
      return n;
    };
    // a triangle of m marked edges becomes m + 1
    std::size_t next = 0;
    for (const auto& t : mesh.triangles) next += 1 + static_cast<std::size_t>(marked_edges(t));
    if (next > max_triangles) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "splitting edges longer than %g m makes more than %zu triangles (%zu at pass %d)",
                    max_edge_m, max_triangles, next, pass + 1);
      throw MeshError("", buf);
    }
    for (auto& [k, index] : mid) {
      const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
      index = static_cast<int>(mesh.vertices_m.size());
      mesh.vertices_m.push_back(0.5 * (mesh.vertices_m[a] + mesh.vertices_m[b]));
    }
    const auto midpoint = [&](int a, int b) {
      auto it = mid.find(key(a, b));
      return it == mid.end() ? -1 : it->second;
    };
    std::vector<std::array<int, 3>> out;
    out.reserve(mesh.triangles.size() * 2);
    for (const auto& t : mesh.triangles) {
      const int m[3] = {midpoint(t[0], t[1]), midpoint(t[1], t[2]), midpoint(t[2], t[0])};
      const int marked = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
      if (marked == 0) {
        out.push_back(t);
      } else if (marked == 3) {
        out.push_back({t[0], m[0], m[2]});
        out.push_back({m[0], t[1], m[1]});
        out.push_back({m[2], m[1], t[2]});
        out.push_back({m[0], m[1], m[2]});
      } else if (marked == 1) {
        // rotate so that the split edge is (a, b), c opposite
        const int e = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
        const int a = t[e], b = t[(e + 1) % 3], c = t[(e + 2) % 3], mab = m[e];
        out.push_back({a, mab, c});
        out.push_back({mab, b, c});
      } else {
        // rotate so that (c, a) is the unsplit edge: (a, b) and (b, c) carry midpoints
        const int e = m[0] < 0 ? 1 : (m[1] < 0 ? 2 : 0);
        const int a = t[e], b = t[(e + 1) % 3], c = t[(e + 2) % 3];
        const int mab = m[e], mbc = m[(e + 1) % 3];
        out.push_back({mab, b, mbc});
        // the quad (a, mab, mbc, c) split along its shorter diagonal
        const auto& V = mesh.vertices_m;
        if ((V[a] - V[mbc]).squaredNorm() <= (V[mab] - V[c]).squaredNorm()) {
          out.push_back({a, mab, mbc});
          out.push_back({a, mbc, c});
        } else {
          out.push_back({a, mab, c});
          out.push_back({mab, mbc, c});
        }
      }
    }
    mesh.triangles = std::move(out);
  }
  throw std::runtime_error("SplitLongEdges: did not converge in 64 passes");
}

MeshVolume ComputeVolume(const HullMesh& mesh) {
  // divergence theorem: sum of signed tetrahedra (o, a, b, c), o the bounds centre to keep
  // the terms small; the centroid is the volume-weighted mean of the tetrahedra's
  MeshVolume out;
  if (mesh.vertices_m.empty()) return out;
  const Bounds b = ComputeBounds(mesh);
  const Vec3 o = 0.5 * (b.min_m + b.max_m);
  double v6 = 0.0;
  Vec3 m = Vec3::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices_m[t[0]] - o, bb = mesh.vertices_m[t[1]] - o,
               c = mesh.vertices_m[t[2]] - o;
    const double d = a.dot(bb.cross(c));
    v6 += d;
    m += d * (a + bb + c);
  }
  out.volume_m3 = v6 / 6.0;
  out.centroid_m = v6 != 0.0 ? Vec3(o + m / (4.0 * v6)) : o;
  return out;
}

Bounds ComputeBounds(const HullMesh& mesh) {
  Bounds b;
  if (mesh.vertices_m.empty()) return b;
  b.min_m = b.max_m = mesh.vertices_m.front();
  for (const Vec3& p : mesh.vertices_m) {
    b.min_m = b.min_m.cwiseMin(p);
    b.max_m = b.max_m.cwiseMax(p);
  }
  return b;
}

}  // namespace heavesim
