// hull.mesh and payload.mesh read and checked by the loader (src/scenario/scenario_keys_hull.cc,
// scenario_keys_payload.cc through hydro/hull_mesh.h's ReadClosedMesh): a file that is no
// closed surface is an error at the key that names it, as is a mesh refined past the
// triangle bound and a hull mass the mesh cannot float. The meshes are written here.
// Oracle: positions counted by hand; volumes of boxes.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::BoxObj;
using testing_util::Contains;
using testing_util::Joined;
using testing_util::Messages;
using testing_util::ScratchDir;

// the only diagnostic of `yaml` loaded as dir/run.yaml, after the file's own path
std::string OnlyErrorIn(const ScratchDir& dir, const std::string& yaml) {
  const std::string top = dir.Write("run.yaml", yaml);
  const std::vector<std::string> errors = Messages(LoadScenario(top));
  EXPECT_EQ(errors.size(), 1u) << ::testing::PrintToString(errors);
  if (errors.empty() || errors[0].rfind(top, 0) != 0) return errors.empty() ? "" : errors[0];
  return errors[0].substr(top.size());
}

const char* const kHull = "hull:\n  mesh: hull.obj\n  mass_kg: 1.0e6\n";
const char* const kPayload = "payload:\n  shape: mesh\n  mesh: load.obj\n";

TEST(ScenarioKeysHullMeshTest, EachFaultOfTheFileIsAnErrorAtTheKey) {
  ScratchDir dir;
  const auto hull_error = [&](const std::string& obj) {
    dir.Write("hull.obj", obj);
    return OnlyErrorIn(dir, kHull);
  };
  EXPECT_TRUE(Contains(hull_error("not a mesh at all \x01\n"), ":2:9: hull.mesh: cannot read the mesh: "));
  EXPECT_TRUE(Contains(hull_error(""), ":2:9: hull.mesh: cannot read the mesh: "));
  const std::string box = BoxObj(40, 16, 5);
  EXPECT_EQ(hull_error("v nan 0 0\n" + box.substr(box.find('\n') + 1)),
            ":2:9: hull.mesh: a vertex is not finite: (nan, 0, 0)");
  EXPECT_TRUE(Contains(hull_error(box + "f 1 2 99\n"), ":2:9: hull.mesh: cannot read the mesh: "));
  // without the deck's first triangle: the deck's other one (3rd) has the open diagonal
  EXPECT_TRUE(Contains(hull_error(BoxObj(40, 16, 5, 2)),
                       ":2:9: hull.mesh: is open: the edge (-20, -8, 5) - (20, 8, 5) (triangle 3) bounds one "
                       "triangle only"));
  EXPECT_TRUE(Contains(hull_error(box + "v 0 0 -3\nf 1 4 9\n"), ":2:9: hull.mesh: is not edge-manifold: "));
}

TEST(ScenarioKeysHullMeshTest, AClosedBoxLoadsAndTheMassMustFloatOnIt) {
  ScratchDir dir;
  dir.Write("hull.obj", BoxObj(40, 16, 5));
  const ScenarioLoad ok = LoadScenario(dir.Write("run.yaml", kHull));
  EXPECT_TRUE(ok.ok()) << Joined(ok);
  // 40 x 16 x 5 m displaces 1025 x 3200 = 3.28e6 kg at most
  EXPECT_EQ(OnlyErrorIn(dir, "hull:\n  mesh: hull.obj\n  mass_kg: 3.28e6\n"),
            ":3:12: hull.mass_kg: must be below the mesh's full displacement rho V = 3.28e+06 kg (V = 3200 m^3), got "
            "3.28e6");
  EXPECT_TRUE(LoadScenario(dir.Write("run.yaml", "hull:\n  mesh: hull.obj\n  mass_kg: 3.27e6\n")).ok());
}

TEST(ScenarioKeysHullMeshTest, AHullThatCapsizesIsAnErrorAtItsCentreOfGravity) {
  ScratchDir dir;
  dir.Write("hull.obj", BoxObj(40, 16, 5));
  // 1.1e6 kg floats the box at T = 1.68 m: the metacentre is KB + B^2 / (12 T) = 13.5 m
  // above the keel, so a centre of gravity 50 m up rolls it over; 5 m up it is stable
  const std::string e = OnlyErrorIn(dir, "hull:\n  mesh: hull.obj\n  mass_kg: 1.1e6\n  cog_m: [0, 0, 50]\n");
  EXPECT_TRUE(Contains(e, ":4:10: hull.cog_m: the hull is not stable at its equilibrium: stiffness heave ")) << e;
  EXPECT_TRUE(LoadScenario(dir.Write("run.yaml", "hull:\n  mesh: hull.obj\n  mass_kg: 1.1e6\n  cog_m: [0, 0, 5]\n")).ok());
}

TEST(ScenarioKeysHullMeshTest, RefinementPastTheTriangleBoundIsAnErrorAtThePanelSize) {
  ScratchDir dir;
  dir.Write("hull.obj", BoxObj(40, 16, 5));
  // a 5 cm panel on a 40 m box: far past 1e6 triangles (the box hull's 1472000 at 5 cm)
  const std::string e = OnlyErrorIn(dir, std::string(kHull) + "  panel_size_m: 0.05\n");
  EXPECT_TRUE(Contains(e, ":4:17: hull.panel_size_m: splitting edges longer than 0.05 m makes more than 1000000 "
                          "triangles"))
      << e;
  EXPECT_TRUE(Contains(e, "of the mesh's 12; give a larger hull.panel_size_m")) << e;
  EXPECT_TRUE(LoadScenario(dir.Write("run.yaml", std::string(kHull) + "  panel_size_m: 0.5\n")).ok());
}

TEST(ScenarioKeysHullMeshTest, AnOpenPayloadMeshIsRefusedWhateverItsOrigin) {
  ScratchDir dir;
  // a 1 m cube missing its top (both deck triangles): the "volume" of an open surface
  // depends on the origin it is summed about, so it is no volume at all
  std::string open = BoxObj(1, 1, 1, 2);
  open.erase(open.find("f 5 8 7\n"), 8);
  dir.Write("load.obj", open);
  // the first open edge: the side {0, 5, 4}'s top edge 5 -> 4, in the 4th triangle left
  EXPECT_TRUE(Contains(OnlyErrorIn(dir, kPayload), ":3:9: payload.mesh: is open: the edge (0.5, -0.5, 1) - "
                                                   "(-0.5, -0.5, 1) (triangle 4) bounds one triangle only (4 open edges"));
  dir.Write("load.obj", BoxObj(1, 1, 1));
  const ScenarioLoad ok = LoadScenario(dir.Write("run.yaml", kPayload));
  ASSERT_TRUE(ok.ok()) << Joined(ok);
  EXPECT_NEAR(ok.scenario->payload.mesh.volume_m3, 1.0, 1e-12);
}

}  // namespace
}  // namespace heavesim
