// Mesh files through assimp (OBJ, STL, glTF, ...): the reading half of LoadHullMesh
// (hydro/hull_mesh.h), in heavesim-import.so.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

#include "hydro/import_module.h"

namespace heavesim {
namespace {

void CollectNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                 HullMesh& out) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      out.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines survive triangulation
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                               base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    CollectNode(scene, node->mChildren[c], transform, out);
  }
}

}  // namespace

HullMesh import_module::ReadMeshTriangles(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw std::runtime_error(path + ": " + importer.GetErrorString());
  }
  // all meshes of the file, each placed by its node's accumulated transform
  HullMesh mesh;
  CollectNode(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  return mesh;
}

}  // namespace heavesim
