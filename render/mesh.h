// Triangle meshes on the CPU side: loaded with assimp (OBJ + MTL colours, glTF) or made
// here (boxes, cylinders). Flat arrays of vertices, three per triangle, no indices: the
// meshes are a few hundred triangles each, and flat shading needs split vertices anyway.
#pragma once

#include <string>
#include <vector>

#include "render/transforms.h"

namespace heavesim::render {

struct MeshVertex {
  Eigen::Vector3f position_m;
  Eigen::Vector3f normal;
  Eigen::Vector3f colour;  // linear RGB, 0..1
};

struct CpuMesh {
  std::vector<MeshVertex> vertices;  // three per triangle
  Eigen::Vector3f min_m = Eigen::Vector3f::Zero(), max_m = Eigen::Vector3f::Zero();  // bounds, set by Finish()
  void Finish();                     // computes the bounds
};

/// How a loaded mesh without materials is coloured.
enum class Palette {
  kGrey,  // one neutral grey
  kHull,  // by the face normal: deck grey on top, red topsides, dark red bottom
};

/// Loads every mesh of a file (node transforms applied), triangulated, with the MTL
/// diffuse colours. Throws std::runtime_error with the path and assimp's message.
CpuMesh LoadMesh(const std::string& path, Palette palette);

/// An axis-aligned box; colour_by_normal as for Palette::kHull when `hull` is set.
CpuMesh MakeBoxMesh(Eigen::Vector3f lo_m, Eigen::Vector3f hi_m, Eigen::Vector3f colour, bool hull);

/// A cylinder of radius 1 along +x from x = 0 to x = 1 (ropes and slings, stretched).
CpuMesh MakeUnitCylinderX(int segments, Eigen::Vector3f colour);

}  // namespace heavesim::render
