// Mesh files through assimp (OBJ, STL, glTF, ...): the reading half of LoadHullMesh
// (hydro/hull_mesh.h), in heavesim-import.so.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hydro/import_module.h"

namespace heavesim {
namespace {

// the vertices of all meshes are numbered by int (hydro/hull_mesh.h)
constexpr std::size_t kMaxVertices = std::numeric_limits<int>::max();

void CollectNode(const std::string& path, const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                 HullMesh& out) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    if (node->mMeshes[m] >= scene->mNumMeshes) throw std::runtime_error(path + ": a node names a mesh the file lacks");
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    if (mesh->mNumVertices > kMaxVertices - out.vertices_m.size())
      throw std::runtime_error(path + ": more vertices than a mesh can number");
    const int base = static_cast<int>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      // a transform would spread a NaN to every coordinate: such a vertex stays as written
      const aiVector3D& raw = mesh->mVertices[v];
      const bool finite = std::isfinite(raw.x) && std::isfinite(raw.y) && std::isfinite(raw.z);
      const aiVector3D p = finite ? transform * raw : raw;
      out.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines survive triangulation
      std::array<int, 3> t;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw std::runtime_error(path + ": a face names vertex " + std::to_string(face.mIndices[k] + 1ull) +
                                   " of a mesh of " + std::to_string(mesh->mNumVertices));
        t[k] = base + static_cast<int>(face.mIndices[k]);
      }
      out.triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    CollectNode(path, scene, node->mChildren[c], transform, out);
  }
}

}  // namespace

HullMesh import_module::ReadMeshTriangles(const std::string& path) {
  Assimp::Importer importer;
  // the validation refuses out-of-range indices and the like before the steps after it
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw std::runtime_error(path + ": " + importer.GetErrorString());
  }
  // all meshes of the file, each placed by its node's accumulated transform
  HullMesh mesh;
  CollectNode(path, scene, scene->mRootNode, aiMatrix4x4(), mesh);
  return mesh;
}

}  // namespace heavesim
