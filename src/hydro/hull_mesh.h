// The hull's closed surface as triangles with outward normals. One mesh serves the
// hydrodynamics (pressure integration) and the renderer. Hull frame: origin at the
// keel, midship, centreline; x to the bow, y to port, z up; metres.
#pragma once

#include <array>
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

/// Loads a mesh file with assimp (all meshes of the file joined), then splits
/// triangles until no edge is longer than panel_size_m. Throws std::runtime_error
/// with the file name and assimp's message on failure.
HullMesh LoadHullMesh(const std::string& path, double panel_size_m);

/// Splits triangles (conformingly: both sides of an edge see the same split) until no
/// edge is longer than max_edge_m. Orientation is kept.
void SplitLongEdges(HullMesh& mesh, double max_edge_m);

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
