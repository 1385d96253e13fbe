// The hull's closed surface as triangles with outward normals. One mesh serves the
// hydrodynamics (pressure integration) and the renderer. Hull frame: origin at the
// keel, midship, centreline; x to the bow, y to port, z up; metres.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/types.h"

namespace heavesim {

struct HullMesh {
  std::vector<Vec3> vertices_m;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

/// A box L x B x D, bottom at z = 0, split into panels no longer than panel_size_m.
HullMesh MakeBoxHull(double length_m, double beam_m, double depth_m, double panel_size_m);

/// The most triangles a mesh may have, as read and after refinement: the bound of the
/// generated box's panels (src/scenario/scenario_keys_hull.cc), 1000 x its default 976.
/// The pressure integration visits every triangle at each hydro step and the compile
/// bisects the waterline over all of them: the raked barge scaled 30x at 5 m panels, under
/// the bound, took 12 s and 200 MB for 20 steps on 2 busy cores.
constexpr std::size_t kMaxMeshTriangles = 1000000;
/// The largest mesh file read: an ASCII STL of 1e6 triangles is ~250 MB.
constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;

/// A mesh file that cannot serve as a closed surface. what() is "PATH: FAULT"; fault()
/// alone serves a message that names the file otherwise (a scenario key).
class MeshError : public std::runtime_error {
 public:
  MeshError(const std::string& path, const std::string& fault)
      : std::runtime_error(path.empty() ? fault : path + ": " + fault), fault_(fault) {}
  const std::string& fault() const { return fault_; }

 private:
  std::string fault_;
};

/// Reads a mesh file with assimp (all meshes of the file joined, vertices at equal
/// positions welded) and checks it is a closed surface that encloses a volume: at most
/// kMaxMeshFileBytes, finite vertices, valid indices, 1 to kMaxMeshTriangles triangles,
/// every edge shared by exactly two triangles that run it in opposite directions (closed,
/// edge-manifold, consistently oriented), and a positive volume once an inside-out file
/// is turned round. Throws MeshError naming the file and the first fault.
HullMesh ReadClosedMesh(const std::string& path);

/// ReadClosedMesh, then SplitLongEdges to panel_size_m within kMaxMeshTriangles.
HullMesh LoadHullMesh(const std::string& path, double panel_size_m);

/// The first fault of `mesh` as ReadClosedMesh words it (without the path), or empty for a
/// closed, oriented surface of finite vertices and valid indices.
std::string ClosedSurfaceFault(const HullMesh& mesh);

/// Splits triangles (conformingly: both sides of an edge see the same split) until no
/// edge is longer than max_edge_m. Orientation is kept. Throws MeshError before a pass
/// would make more than max_triangles.
void SplitLongEdges(HullMesh& mesh, double max_edge_m, std::size_t max_triangles = kMaxMeshTriangles);

/// Volume enclosed (divergence theorem) and its centroid; a check that the mesh is closed.
struct MeshVolume {
  double volume_m3 = 0.0;
  Vec3 centroid_m = Vec3::Zero();
};
MeshVolume ComputeVolume(const HullMesh& mesh);

/// Axis-aligned bounds of the vertices.
struct Bounds {
  Vec3 min_m = Vec3::Zero();
  Vec3 max_m = Vec3::Zero();
};
Bounds ComputeBounds(const HullMesh& mesh);

}  // namespace heavesim
