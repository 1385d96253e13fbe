#include "render/mesh.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <stdexcept>

namespace heavesim::render {

namespace {

// the hull palette: a face looking up is deck, a face looking down is bottom
Eigen::Vector3f HullColour(Eigen::Vector3f normal) {
  if (normal.z() > 0.7f) return {0.55f, 0.56f, 0.58f};
  if (normal.z() < -0.7f) return {0.35f, 0.08f, 0.06f};
  return {0.50f, 0.10f, 0.08f};
}

void AddTriangle(CpuMesh& mesh, Eigen::Vector3f a, Eigen::Vector3f b, Eigen::Vector3f c, Eigen::Vector3f colour, bool hull) {
  const Eigen::Vector3f n = UnitOr((b - a).cross(c - a));
  const Eigen::Vector3f col = hull ? HullColour(n) : colour;
  mesh.vertices.push_back({a, n, col});
  mesh.vertices.push_back({b, n, col});
  mesh.vertices.push_back({c, n, col});
}

}  // namespace

void CpuMesh::Finish() {
  if (vertices.empty()) return;
  min_m = max_m = vertices.front().position_m;
  for (const auto& v : vertices) {
    min_m = min_m.cwiseMin(v.position_m);
    max_m = max_m.cwiseMax(v.position_m);
  }
}

CpuMesh LoadMesh(const std::string& path, Palette palette) {
  Assimp::Importer importer;
  // node transforms baked in; normals made flat where the file has none
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    throw std::runtime_error("render: cannot load mesh " + path + ": " +
                             (scene ? std::string("no meshes in the file") : importer.GetErrorString()));
  CpuMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    // the MTL diffuse colour, unless the file has no material (assimp's default one)
    Eigen::Vector3f colour{0.6f, 0.6f, 0.6f};
    bool by_normal = palette == Palette::kHull;
    const aiMaterial* mat = scene->mMaterials[in->mMaterialIndex];
    aiString name;
    mat->Get(AI_MATKEY_NAME, name);
    aiColor3D kd;
    if (std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME && mat->Get(AI_MATKEY_COLOR_DIFFUSE, kd) == AI_SUCCESS) {
      colour = {kd.r, kd.g, kd.b};
      by_normal = false;
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        const aiVector3D& p = in->mVertices[i];
        const aiVector3D& n = in->mNormals[i];
        mesh.vertices.push_back({{p.x, p.y, p.z}, UnitOr({n.x, n.y, n.z}), colour});
      }
      if (by_normal) {
        auto* v = &mesh.vertices[mesh.vertices.size() - 3];
        const Eigen::Vector3f c = HullColour(UnitOr((v[1].position_m - v[0].position_m).cross(v[2].position_m - v[0].position_m)));
        v[0].colour = v[1].colour = v[2].colour = c;
      }
    }
  }
  if (mesh.vertices.empty()) throw std::runtime_error("render: mesh " + path + " has no triangles");
  mesh.Finish();
  return mesh;
}

CpuMesh MakeBoxMesh(Eigen::Vector3f lo, Eigen::Vector3f hi, Eigen::Vector3f colour, bool hull) {
  CpuMesh mesh;
  // the eight corners, bit 0 = x, bit 1 = y, bit 2 = z
  Eigen::Vector3f c[8];
  for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z()};
  // each face counter-clockwise seen from outside
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
  for (const auto& f : faces) {
    AddTriangle(mesh, c[f[0]], c[f[1]], c[f[2]], colour, hull);
    AddTriangle(mesh, c[f[0]], c[f[2]], c[f[3]], colour, hull);
  }
  mesh.Finish();
  return mesh;
}

CpuMesh MakeUnitCylinderX(int segments, Eigen::Vector3f colour) {
  CpuMesh mesh;
  const float kTwoPi = 6.28318531f;
  for (int k = 0; k < segments; ++k) {
    const float a = kTwoPi * k / segments, b = kTwoPi * (k + 1) / segments;
    const Eigen::Vector3f na{0, std::cos(a), std::sin(a)}, nb{0, std::cos(b), std::sin(b)};
    const Eigen::Vector3f a0 = na, b0 = nb, a1 = na + Eigen::Vector3f{1, 0, 0}, b1 = nb + Eigen::Vector3f{1, 0, 0};
    // smooth sides (no caps: a rope's ends are hidden in the hook and the sheave)
    mesh.vertices.push_back({a0, na, colour});
    mesh.vertices.push_back({b1, nb, colour});
    mesh.vertices.push_back({b0, nb, colour});
    mesh.vertices.push_back({a0, na, colour});
    mesh.vertices.push_back({a1, na, colour});
    mesh.vertices.push_back({b1, nb, colour});
  }
  mesh.Finish();
  return mesh;
}

}  // namespace heavesim::render
