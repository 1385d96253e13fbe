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

// a file of `text`, for the meshes a user might give by mistake
std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// the coarse box as OBJ text, with triangle `skip` left out and `extra` lines added
std::string BoxObj(int skip = -1, const std::string& extra = "", bool flip_first = false) {
  const HullMesh box = CoarseBox(2, 2, 2);
  std::string text;
  char line[128];
  for (const Vec3& v : box.vertices_m) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (int i = 0; i < static_cast<int>(box.triangles.size()); ++i) {
    if (i == skip) continue;
    const auto& t = box.triangles[i];
    if (flip_first && i == 0)
      std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[2] + 1, t[1] + 1);
    else
      std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    text += line;
  }
  return text + extra;
}

// what ReadClosedMesh says of the file `text`, without its path
std::string FaultOf(const std::string& name, const std::string& text) {
  const std::string path = WriteText(name, text);
  try {
    ReadClosedMesh(path);
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": " + e.fault());
    std::remove(path.c_str());
    return e.fault();
  }
  std::remove(path.c_str());
  return "no fault";
}

bool StartsWith(const std::string& text, const std::string& start) { return text.rfind(start, 0) == 0; }

// oracle: each fault a user's file may have, named by its kind, with the position of the
// first one counted by hand in the file written here
TEST(ReadClosedMesh, RefusesFilesThatAreNoClosedSurface) {
  EXPECT_TRUE(StartsWith(FaultOf("garbage.obj", "\x7f\x45\x4c\x46 this is not a mesh \x01\x02\n"),
                         "cannot read the mesh: "));
  EXPECT_TRUE(StartsWith(FaultOf("empty.obj", ""), "cannot read the mesh: "));
  EXPECT_TRUE(StartsWith(FaultOf("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "cannot read the mesh: "));
  // the second vertex of the box is (1, -1, 0); here it is NaN, then infinite, then far out
  const std::string box = BoxObj();
  const auto with_vertex2 = [&](const std::string& v) {
    const size_t second = box.find('\n') + 1;
    return box.substr(0, second) + "v " + v + "\n" + box.substr(box.find('\n', second) + 1);
  };
  EXPECT_EQ(FaultOf("nan.obj", with_vertex2("nan 0 0")), "a vertex is not finite: (nan, 0, 0)");
  EXPECT_EQ(FaultOf("inf.obj", with_vertex2("1 inf 0")), "a vertex is not finite: (1, inf, 0)");
  EXPECT_EQ(FaultOf("far.obj", with_vertex2("1e7 0 0")), "a vertex (1e+07, 0, 0) is more than 1e6 m from the origin");
  // a face naming a 99th vertex of 8
  EXPECT_TRUE(StartsWith(FaultOf("bad_index.obj", box + "f 1 2 99\n"), "cannot read the mesh: ")) << FaultOf("bad_index.obj", box + "f 1 2 99\n");
  // the box without its deck's first triangle {4, 5, 7}: the deck's other one, {4, 7, 6},
  // now the 3rd, is the first with an edge of one triangle, its diagonal 4 -> 7
  EXPECT_EQ(FaultOf("open.obj", BoxObj(2)),
            "is open: the edge (-1, -1, 2) - (1, 1, 2) (triangle 3) bounds one triangle only (3 open edges, 0 of "
            "more than two triangles, 0 run the same way by both; a volume needs a closed, consistently oriented "
            "surface)");
  // a fin on the bottom's diagonal 0 - 3: three triangles at that edge, the first of them
  // triangle 1, {0, 2, 3}, which runs it 3 -> 0
  EXPECT_TRUE(StartsWith(FaultOf("fin.obj", box + "v 0 0 -3\nf 1 4 9\n"),
                         "is not edge-manifold: the edge (1, 1, 0) - (-1, -1, 0) (triangle 1) is shared by 3 triangles"));
  // the first triangle turned round: its three edges run the same way as its neighbours'
  EXPECT_EQ(FaultOf("flipped.obj", BoxObj(-1, "", true)),
            "is not consistently oriented: the two triangles at the edge (-1, -1, 0) - (1, 1, 0) (triangle 1) run it the "
            "same way (0 open edges, 0 of more than two triangles, 3 run the same way by both; a volume needs a closed, "
            "consistently oriented surface)");
  // a sheet of two triangles back to back: closed and oriented, but no volume
  EXPECT_EQ(FaultOf("sheet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"),
            "encloses no volume (0 m^3 in a 0 m^3 bounding box)");
}

// oracle: the closed files ReadClosedMesh is for: the shipped hull and payload meshes, an
// inside-out box (turned round), and a box whose vertices are written as -0 and 0
TEST(ReadClosedMesh, AcceptsClosedSurfaces) {
  for (const char* asset : {"assets/hull/raked_barge.obj", "assets/hull/box_barge.obj",
                            "assets/payload/subsea_module.obj", "assets/payload/payload.obj"}) {
    const std::string path = std::string(HEAVESIM_SOURCE_DIR) + "/" + asset;
    EXPECT_NO_THROW(ReadClosedMesh(path)) << asset;
  }
  EXPECT_EQ(FaultOf("box.obj", BoxObj()), "no fault");
  const std::string path = TempPath("inside_out.obj");
  WriteObj(CoarseBox(2, 2, 2), path, /*flip=*/true);
  EXPECT_NEAR(ComputeVolume(ReadClosedMesh(path)).volume_m3, 8.0, 1e-12);
  // -0 and 0 are one position: welded, the two triangles close the surface
  WriteText("signed_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -0 -0 -0\n"
                               "f 5 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  EXPECT_NEAR(ComputeVolume(ReadClosedMesh(TempPath("signed_zero.obj"))).volume_m3, 1.0 / 6.0, 1e-15);
  std::remove(path.c_str());
}

// oracle: the bound on triangles, 1e6, counted before each refinement pass: the 12-triangle
// box splits into 12 x 4^k; at 2 m edges of a 40 x 16 x 5 m box it stays far below
TEST(ReadClosedMesh, RefinementStopsBeforeTheTriangleBound) {
  HullMesh box = CoarseBox(1, 1, 1);
  // one pass on the unit box marks every edge longer than 0.9 (all): 12 -> 12 + 3 x ... per triangle
  EXPECT_THROW(SplitLongEdges(box, 0.01, 1000), MeshError);
  try {
    SplitLongEdges(box, 0.01, 1000);
  } catch (const MeshError& e) {
    EXPECT_TRUE(StartsWith(e.fault(), "splitting edges longer than 0.01 m makes more than 1000 triangles")) << e.fault();
  }
  const std::string path = TempPath("coarse_bound.obj");
  WriteObj(CoarseBox(40, 16, 5), path);
  EXPECT_LE(LoadHullMesh(path, 2.0).triangles.size(), kMaxMeshTriangles);
  try {
    LoadHullMesh(path, 0.01);
    FAIL() << "no exception";
  } catch (const MeshError& e) {
    EXPECT_TRUE(StartsWith(e.fault(), "splitting edges longer than 0.01 m makes more than 1000000 triangles"))
        << e.fault();
    EXPECT_TRUE(StartsWith(e.what(), path + ": "));
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace heavesim
