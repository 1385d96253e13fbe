// Tests of the box mesh, mesh loading through assimp, refinement, volume and bounds.
#include "hydro/hull_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>

namespace heavesim {
namespace {

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "heavesim_" + name; }

void WriteObj(const HullMesh& mesh, const std::string& path, bool flip = false) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  for (const Vec3& v : mesh.vertices_m)
    std::fprintf(f, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
  for (const auto& t : mesh.triangles) {
    if (flip)
      std::fprintf(f, "f %d %d %d\n", t[0] + 1, t[2] + 1, t[1] + 1);
    else
      std::fprintf(f, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  }
  std::fclose(f);
}

// the 8-corner, 12-triangle box, counter-clockwise from outside
HullMesh CoarseBox(double L, double B, double D) {
  HullMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices_m.emplace_back((i & 1 ? 0.5 : -0.5) * L, (i & 2 ? 0.5 : -0.5) * B, i & 4 ? D : 0.0);
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

// a triangle as rotated-to-smallest vertex tuple on a 0.1 mm grid: equal meshes give
// equal multisets whatever their vertex numbering (assimp keeps floats: 1e-7 relative)
std::multiset<std::array<std::int64_t, 9>> TriangleSet(const HullMesh& m) {
  std::multiset<std::array<std::int64_t, 9>> out;
  for (const auto& t : m.triangles) {
    std::array<std::array<std::int64_t, 3>, 3> v;
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) v[i][c] = std::llround(m.vertices_m[t[i]][c] * 1e4);
    }
    int s = 0;
    for (int i = 1; i < 3; ++i)
      if (v[i] < v[s]) s = i;
    std::array<std::int64_t, 9> key;
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 3; ++c) key[3 * i + c] = v[(s + i) % 3][c];
    }
    out.insert(key);
  }
  return out;
}

double MaxEdge(const HullMesh& m) {
  double e = 0.0;
  for (const auto& t : m.triangles) {
    for (int i = 0; i < 3; ++i) {
      e = std::max(e, (m.vertices_m[t[i]] - m.vertices_m[t[(i + 1) % 3]]).norm());
    }
  }
  return e;
}

// every undirected edge used by exactly two triangles, once in each direction: a closed,
// consistently oriented surface (conforming refinement keeps this)
bool ClosedAndOriented(const HullMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    auto it = directed.find({e.second, e.first});
    if (it == directed.end() || it->second != 1) return false;
  }
  return true;
}

// oracle: V = L B D, centroid at (0, 0, D/2) (divergence theorem on an exact box; 1e-9
// relative covers the rounding of ~1000 tetrahedra); panel sides <= panel_size; outward
// normals (each points away from the box centre)
TEST(BoxHull, VolumePanelsAndNormals) {
  const double L = 40, B = 16, D = 5;
  const HullMesh m = MakeBoxHull(L, B, D, 2.0);
  EXPECT_EQ(m.triangles.size(), 2u * (2 * 20 * 8 + 2 * 20 * 3 + 2 * 8 * 3));
  const MeshVolume v = ComputeVolume(m);
  EXPECT_NEAR(v.volume_m3, L * B * D, 1e-9 * L * B * D);
  EXPECT_NEAR((v.centroid_m - Vec3(0, 0, D / 2)).norm(), 0.0, 1e-9 * L);
  const Bounds b = ComputeBounds(m);
  EXPECT_EQ(b.min_m, Vec3(-L / 2, -B / 2, 0));
  EXPECT_EQ(b.max_m, Vec3(L / 2, B / 2, D));
  const Vec3 centre(0, 0, D / 2);
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices_m[t[0]], &p = m.vertices_m[t[1]], &c = m.vertices_m[t[2]];
    const Vec3 n = (p - a).cross(c - a);
    EXPECT_GT(n.dot((a + p + c) / 3 - centre), 0.0);
    // axis-aligned panel sides (the two legs of the right triangle) <= 2 m
    const double legs[] = {(p - a).norm(), (c - p).norm(), (a - c).norm()};
    EXPECT_LE(*std::min_element(legs, legs + 3), 2.0 + 1e-12);
  }
  EXPECT_LE(MaxEdge(m), 2.0 * std::sqrt(2.0) + 1e-12);  // the diagonals
  EXPECT_THROW(MakeBoxHull(40, 16, 5, 0.0), std::invalid_argument);
}

// oracle: the box written to an OBJ and read back (no refinement: huge panel size) is
// the same set of triangles, orientation included; assimp keeps single precision, so
// volume to 1e-6 relative and vertices to 0.1 mm
TEST(LoadHullMesh, ObjEqualsTheBox) {
  const HullMesh box = MakeBoxHull(40, 16, 5, 2.0);
  const std::string path = TempPath("box.obj");
  WriteObj(box, path);
  const HullMesh loaded = LoadHullMesh(path, 1e9);
  EXPECT_EQ(loaded.triangles.size(), box.triangles.size());
  EXPECT_TRUE(TriangleSet(loaded) == TriangleSet(box));
  EXPECT_NEAR(ComputeVolume(loaded).volume_m3, 40 * 16 * 5, 1e-6 * 40 * 16 * 5);
  // the faces' shared edges are welded: the loaded surface is closed and oriented
  EXPECT_TRUE(ClosedAndOriented(loaded));
  EXPECT_FALSE(ClosedAndOriented(box));  // the box keeps its vertices per face
  std::remove(path.c_str());
}

// oracle: refinement of the 12-triangle box keeps it closed and oriented, its volume
// exactly (midpoint splits of flat faces) and brings every edge under the panel size
TEST(LoadHullMesh, CoarseObjIsRefined) {
  const std::string path = TempPath("coarse.obj");
  WriteObj(CoarseBox(40, 16, 5), path);
  const HullMesh m = LoadHullMesh(path, 2.0);
  EXPECT_LE(MaxEdge(m), 2.0);
  EXPECT_TRUE(ClosedAndOriented(m));
  EXPECT_NEAR(ComputeVolume(m).volume_m3, 3200.0, 1e-9 * 3200.0);
  // an inside-out file is turned round
  WriteObj(CoarseBox(40, 16, 5), path, /*flip=*/true);
  EXPECT_NEAR(ComputeVolume(LoadHullMesh(path, 2.0)).volume_m3, 3200.0, 1e-9 * 3200.0);
  std::remove(path.c_str());
}

// oracle: node transforms are applied and accumulated down the tree: a glTF whose mesh
// sits under translations (0, 0, 1) and (2, 0, 0) comes out shifted by (2, 0, 1)
TEST(LoadHullMesh, NodeTransformsApply) {
  const HullMesh box = CoarseBox(4, 2, 1);
  const std::string bin = TempPath("box.bin"), gltf = TempPath("box.gltf");
  {
    std::ofstream f(bin, std::ios::binary);
    for (const Vec3& v : box.vertices_m) {
      const float p[3] = {float(v.x()), float(v.y()), float(v.z())};
      f.write(reinterpret_cast<const char*>(p), sizeof p);
    }
    for (const auto& t : box.triangles) {
      const std::uint32_t i[3] = {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
      f.write(reinterpret_cast<const char*>(i), sizeof i);
    }
  }
  const int nv = 8, ni = 36;
  std::ofstream(gltf) << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"children": [1], "translation": [0, 0, 1]}, {"mesh": 0, "translation": [2, 0, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
  "buffers": [{"uri": "heavesim_box.bin", "byteLength": )"
                      << nv * 12 + ni * 4 << R"(}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )"
                      << nv * 12 << R"(},
                  {"buffer": 0, "byteOffset": )"
                      << nv * 12 << R"(, "byteLength": )" << ni * 4 << R"(}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                 "min": [-2, -1, 0], "max": [2, 1, 1]},
                {"bufferView": 1, "componentType": 5125, "count": 36, "type": "SCALAR"}]})";
  const HullMesh m = LoadHullMesh(gltf, 10.0);
  const Bounds b = ComputeBounds(m);
  EXPECT_NEAR((b.min_m - Vec3(0, -1, 1)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((b.max_m - Vec3(4, 1, 2)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(ComputeVolume(m).volume_m3, 8.0, 1e-6);
  std::remove(bin.c_str());
  std::remove(gltf.c_str());
}

// oracle: the documented message, "<path>: <assimp message>"
TEST(LoadHullMesh, MissingFileNamesThePath) {
  const std::string path = TempPath("does_not_exist.obj");
  try {
    LoadHullMesh(path, 2.0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    EXPECT_GT(std::string(e.what()).size(), path.size() + 2);
  }
}

}  // namespace
}  // namespace heavesim
