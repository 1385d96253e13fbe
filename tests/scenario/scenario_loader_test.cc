// Loading that succeeds: defaults, every key reaching its field, extends, --set and
// the content hash. Oracle: the defaults declared in the blocks' parameter headers and
// values written inline here.
#include "scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Joined;
using testing_util::MustLoad;
using testing_util::ScratchDir;

// every parameter of two scenarios (name, path, hash and positions excluded), block by
// block through the parameter structs' defaulted operator==
void ExpectSameParameters(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_TRUE(a.sea == b.sea);
  EXPECT_TRUE(a.hull == b.hull);
  EXPECT_TRUE(a.crane == b.crane);
  EXPECT_TRUE(a.payload == b.payload);
  EXPECT_TRUE(a.rope == b.rope);
  EXPECT_TRUE(a.physics == b.physics);
  EXPECT_TRUE(a.drive == b.drive);
  EXPECT_TRUE(a.control == b.control);
  EXPECT_TRUE(a.predict == b.predict);
  EXPECT_TRUE(a.sensors == b.sensors);
}

// the defaults of the parameter headers, written out key by key as scenarios/README.md lists them
constexpr const char* kDefaultsWrittenOut = R"(
duration_s: 60
seed: 1
sea:
  model: regular
  wind_speed_mps: 8
  frequency: angular
  hs_m: 2.5
  tp_s: 8
  gamma: 3.3
  components: 64
  spreading_s: 0
  directions: 1
  heading_deg: 45
  ramp_s: 10
  water_density_kgpm3: 1025
  gravity_mps2: 9.81
  changes: []
hull:
  box: {length_m: 40, beam_m: 16, depth_m: 5}
  panel_size_m: 2
  forces: pressure
  paper_reading: corrected
  hydro_rate_Hz: 50
  database: strip_theory
  radiation_memory_s: 20
  damping: {heave: 0, roll: 0, pitch: 0}
  mooring: {period_s: 60, damping_ratio: 0.3}
  initial: {heave_m: 0, roll_deg: 0, pitch_deg: 0}
crane:
  boom_tip_m: [0, 12, 34]
payload:
  mass_kg: 1000
  size_m: [1, 1, 1]
rope:
  length_m: 25
  speed_mps: 0
  min_length_m: 2
  max_length_m: 100
  axial_stiffness_N: 0
  axial_damping_ratio: 0.05
  speed_ramp_s: 2
  initial_alpha_deg: 0
  initial_beta_deg: 0
physics:
  rate_Hz: 1000
  output_rate_Hz: 50
  fixed_hull: false
)";

TEST(ScenarioLoaderTest, AlmostEmptyFileGivesTheDefaults) {
  const Scenario s = MustLoad("seed: 1\n", "runs/my_run.yaml");
  EXPECT_EQ(s.name, "my_run");
  EXPECT_EQ(s.source_path, "runs/my_run.yaml");
  ExpectSameParameters(s, Scenario{});
  // mass and draft stay unset: the hydro block applies the 2 m default draft
  EXPECT_FALSE(s.hull.mass_kg.has_value());
  EXPECT_FALSE(s.hull.draft_m.has_value());
  EXPECT_TRUE(s.hull.mesh_path.empty());
}

TEST(ScenarioLoaderTest, DefaultsWrittenOutRoundTrip) {
  const ScenarioLoad load = LoadScenarioFromString(kDefaultsWrittenOut, "defaults.yaml");
  ASSERT_TRUE(load.ok()) << Joined(load);
  ExpectSameParameters(*load.scenario, Scenario{});
  // the resolved document loads again to the same thing, with the same hash
  const ScenarioLoad again = LoadScenarioFromString(load.resolved_yaml, "defaults.yaml");
  ASSERT_TRUE(again.ok()) << Joined(again);
  ExpectSameParameters(*again.scenario, Scenario{});
  EXPECT_EQ(again.resolved_yaml, load.resolved_yaml);
  EXPECT_EQ(again.scenario->content_hash, load.scenario->content_hash);
}

TEST(ScenarioLoaderTest, EveryKeyReachesItsField) {
  const Scenario s = MustLoad(R"(
name: everything
duration_s: 12.5
seed: 18446744073709551615
sea:
  model: regular
  wind_speed_mps: 10
  amplitude_m: 1.5
  period_s: 6.5
  frequency: paper_reciprocal
  hs_m: 3
  tp_s: 9
  gamma: 2
  components: 32
  spreading_s: 4
  directions: 5
  heading_deg: -30
  ramp_s: 0
  water_density_kgpm3: 1000
  gravity_mps2: 9.8
  changes:
    - {at_s: 10, heading_deg: 60}
    - {at_s: 20.5, amplitude_m: 2, period_s: 7}
hull:
  box: {length_m: 50, beam_m: 20, depth_m: 6, draft_m: 3}
  panel_size_m: 1
  cog_m: [1, -2, 4]
  radii_of_gyration_m: [7, 12, 13]
  forces: paper
  paper_reading: literal
  hydro_rate_Hz: 100
  database: none
  added_mass: {surge: 0.1, sway: 0.4, heave: 1.2, roll: 0.25, pitch: 0.9, yaw: 0.35}
  damping: {heave: 0.2, roll: 0.06, pitch: 0.15}
  mooring: {period_s: 90, damping_ratio: 0.5}
crane:
  boom_tip_m: [2, 10, 30]
payload:
  mass_kg: 5000
  size_m: [1, 2, 3]
rope:
  length_m: 20
  speed_mps: -0.1
  min_length_m: 5
  max_length_m: 50
  axial_stiffness_N: 1.0e8
  axial_damping_ratio: 0.1
  speed_ramp_s: 1
  initial_alpha_deg: 5
  initial_beta_deg: -3
physics:
  rate_Hz: 2000
  output_rate_Hz: 100
  fixed_hull: true
)");
  EXPECT_EQ(s.name, "everything");
  EXPECT_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_EQ(s.sea.model, SeaModel::kRegular);
  EXPECT_EQ(s.sea.wind_speed_mps, 10);
  EXPECT_EQ(s.sea.amplitude_m, 1.5);
  EXPECT_EQ(s.sea.period_s, 6.5);
  EXPECT_EQ(s.sea.frequency_reading, FrequencyReading::kPaperReciprocal);
  EXPECT_EQ(s.sea.hs_m, 3);
  EXPECT_EQ(s.sea.tp_s, 9);
  EXPECT_EQ(s.sea.gamma, 2);
  EXPECT_EQ(s.sea.components, 32);
  EXPECT_EQ(s.sea.spreading_s, 4);
  EXPECT_EQ(s.sea.directions, 5);
  EXPECT_EQ(s.sea.heading_deg, -30);
  EXPECT_EQ(s.sea.ramp_s, 0);
  EXPECT_EQ(s.sea.water_density_kgpm3, 1000);
  EXPECT_EQ(s.sea.gravity_mps2, 9.8);
  ASSERT_EQ(s.sea.changes.size(), 2u);
  EXPECT_EQ(s.sea.changes[0].at_s, 10);
  EXPECT_EQ(s.sea.changes[0].heading_deg, 60);
  EXPECT_FALSE(s.sea.changes[0].amplitude_m.has_value());
  EXPECT_EQ(s.sea.changes[1].at_s, 20.5);
  EXPECT_FALSE(s.sea.changes[1].heading_deg.has_value());
  EXPECT_EQ(s.sea.changes[1].amplitude_m, 2);
  EXPECT_EQ(s.sea.changes[1].period_s, 7);
  EXPECT_EQ(s.hull.length_m, 50);
  EXPECT_EQ(s.hull.beam_m, 20);
  EXPECT_EQ(s.hull.depth_m, 6);
  EXPECT_EQ(s.hull.draft_m, 3);
  EXPECT_EQ(s.hull.panel_size_m, 1);
  EXPECT_EQ(s.hull.cog_m, Vec3(1, -2, 4));
  EXPECT_EQ(s.hull.radii_of_gyration_m, Vec3(7, 12, 13));
  EXPECT_EQ(s.hull.forces, HullForceModel::kPaper);
  EXPECT_EQ(s.hull.paper_reading, PaperForceReading::kLiteral);
  EXPECT_EQ(s.hull.hydro_rate_hz, 100);
  EXPECT_EQ(s.hull.added_mass_ratio, Vec3(0.1, 0.4, 1.2));
  EXPECT_EQ(s.hull.added_inertia_ratio, Vec3(0.25, 0.9, 0.35));
  EXPECT_EQ(s.hull.heave_damping_ratio, 0.2);
  EXPECT_EQ(s.hull.roll_damping_ratio, 0.06);
  EXPECT_EQ(s.hull.pitch_damping_ratio, 0.15);
  EXPECT_EQ(s.hull.mooring_period_s, 90);
  EXPECT_EQ(s.hull.mooring_damping_ratio, 0.5);
  EXPECT_EQ(s.crane.boom_tip_m, Vec3(2, 10, 30));
  EXPECT_EQ(s.payload.mass_kg, 5000);
  EXPECT_EQ(s.payload.size_m, Vec3(1, 2, 3));
  EXPECT_EQ(s.rope.length_m, 20);
  EXPECT_EQ(s.rope.speed_mps, -0.1);
  EXPECT_EQ(s.rope.min_length_m, 5);
  EXPECT_EQ(s.rope.max_length_m, 50);
  EXPECT_EQ(s.rope.axial_stiffness_N, 1e8);
  EXPECT_EQ(s.rope.axial_damping_ratio, 0.1);
  EXPECT_EQ(s.rope.speed_ramp_s, 1);
  EXPECT_EQ(s.rope.initial_alpha_deg, 5);
  EXPECT_EQ(s.rope.initial_beta_deg, -3);
  EXPECT_EQ(s.physics.rate_hz, 2000);
  EXPECT_EQ(s.physics.output_rate_hz, 100);
  EXPECT_TRUE(s.physics.fixed_hull);
}

TEST(ScenarioLoaderTest, MassInsteadOfDraft) {
  const Scenario s = MustLoad("hull:\n  mass_kg: 1.0e6\n");
  EXPECT_EQ(s.hull.mass_kg, 1e6);
  EXPECT_FALSE(s.hull.draft_m.has_value());
}

TEST(ScenarioLoaderTest, ExtendsInheritsAndOverridesKeyByKey) {
  ScratchDir dir;
  dir.Write("base/common.yaml",
            "name: common\nduration_s: 30\nsea:\n  heading_deg: 30\n  amplitude_m: 2\n"
            "rope:\n  length_m: 20\n  speed_mps: 0.1\n");
  dir.Write("base/middle.yaml", "extends: common.yaml\nrope:\n  speed_mps: 0.3\n");
  const std::string child = dir.Write(
      "cases/child.yaml",
      "extends: ../base/middle.yaml\nsea:\n  heading_deg: 60\n  amplitude_m: ~\n");
  const ScenarioLoad load = LoadScenario(child);
  ASSERT_TRUE(load.ok()) << Joined(load);
  const Scenario& s = *load.scenario;
  EXPECT_EQ(s.duration_s, 30);             // from the grandparent
  EXPECT_EQ(s.rope.length_m, 20);          // grandparent, beside a key the parent changed
  EXPECT_EQ(s.rope.speed_mps, 0.3);        // parent over grandparent
  EXPECT_EQ(s.sea.heading_deg, 60);        // child over everything
  EXPECT_FALSE(s.sea.amplitude_m);         // null clears an inherited value
  EXPECT_EQ(s.name, "child");              // names are not inherited
  EXPECT_EQ(s.source_path, child);
  EXPECT_EQ(load.resolved_yaml.find("extends"), std::string::npos);
  EXPECT_EQ(load.resolved_yaml.find("common"), std::string::npos);
}

TEST(ScenarioLoaderTest, MeshPathIsRelativeToTheFileThatWritesIt) {
  ScratchDir dir;
  dir.Write("hulls/barge.obj", testing_util::BoxObj(40, 16, 5));
  dir.Write("hulls/mesh_hull.yaml", "hull:\n  mesh: barge.obj\n  mass_kg: 2.0e6\n");
  const std::string top = dir.Write("runs/run.yaml", "extends: ../hulls/mesh_hull.yaml\n");
  const ScenarioLoad load = LoadScenario(top);
  ASSERT_TRUE(load.ok()) << Joined(load);
  const std::string expected =
      std::filesystem::absolute(dir.path() / "hulls/barge.obj").lexically_normal().string();
  EXPECT_EQ(load.scenario->hull.mesh_path, expected);
  EXPECT_NE(load.resolved_yaml.find(expected), std::string::npos) << load.resolved_yaml;
}

TEST(ScenarioLoaderTest, SetOverridesApplyAfterExtends) {
  ScratchDir dir;
  dir.Write("base.yaml", "rope:\n  length_m: 20\n  speed_mps: 0.1\n");
  const std::string top = dir.Write("top.yaml", "extends: base.yaml\nrope:\n  speed_mps: 0.2\n");
  const ScenarioLoad load = LoadScenario(
      top, {"rope.speed_mps=-0.2", "name=from_set", "crane.boom_tip_m=[1, 2, 3]",
            "sea.changes=[{at_s: 5, heading_deg: 90}]", "hull.box={length_m: 30}",
            "physics.fixed_hull=true"});
  ASSERT_TRUE(load.ok()) << Joined(load);
  const Scenario& s = *load.scenario;
  EXPECT_EQ(s.rope.speed_mps, -0.2);
  EXPECT_EQ(s.rope.length_m, 20);
  EXPECT_EQ(s.name, "from_set");
  EXPECT_EQ(s.crane.boom_tip_m, Vec3(1, 2, 3));
  ASSERT_EQ(s.sea.changes.size(), 1u);
  EXPECT_EQ(s.sea.changes[0].heading_deg, 90);
  EXPECT_EQ(s.hull.length_m, 30);
  EXPECT_EQ(s.hull.beam_m, 16);
  EXPECT_TRUE(s.physics.fixed_hull);
}

TEST(ScenarioLoaderTest, ContentHashIsStableAndFollowsTheContent) {
  const char* text = "duration_s: 20\nrope:\n  length_m: 25\n  speed_mps: 0.2\n";
  const Scenario a = MustLoad(text);
  const Scenario b = MustLoad(text);
  ASSERT_EQ(a.content_hash.size(), 16u);
  EXPECT_EQ(a.content_hash.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(a.content_hash, b.content_hash);
  // key order and layout do not matter; values do
  EXPECT_EQ(MustLoad("rope: {speed_mps: 0.2, length_m: 25}\nduration_s: 20\n").content_hash,
            a.content_hash);
  EXPECT_NE(MustLoad("duration_s: 20\nrope:\n  length_m: 25\n  speed_mps: 0.3\n").content_hash,
            a.content_hash);
  EXPECT_NE(MustLoad(text, "test.yaml", {"seed=2"}).content_hash, a.content_hash);
}

TEST(ScenarioLoaderTest, ContentHashIsFnv1aOfTheResolvedText) {
  const ScenarioLoad load = LoadScenarioFromString("seed: 3\n", "x.yaml");
  ASSERT_TRUE(load.ok());
  EXPECT_EQ(load.resolved_yaml, "seed: 3\n");
  EXPECT_EQ(load.scenario->resolved_yaml, load.resolved_yaml);
  // FNV-1a 64 by hand: offset basis, then xor and multiply per byte
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : load.resolved_yaml) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(load.scenario->content_hash, hex);
}

TEST(ScenarioLoaderTest, DiagnosticAtPointsLaterStagesAtTheValue) {
  ScratchDir dir;
  dir.Write("hull.obj", testing_util::BoxObj(40, 16, 5));
  dir.Write("base.yaml", "hull:\n  mesh: hull.obj\n  mass_kg: 1e6\n");
  const std::string top = dir.Write("sub/top.yaml", "extends: ../base.yaml\nduration_s: 5\n");
  const ScenarioLoad load = LoadScenario(top, {"rope.length_m=30"});
  ASSERT_TRUE(load.ok()) << Joined(load);
  const Scenario& s = *load.scenario;
  // in the file that wrote it, through extends and --set
  EXPECT_EQ(DiagnosticAt(s, "hull.mesh", "no triangles in the file").Format(),
            (dir.path() / "base.yaml").string() + ":2:9: hull.mesh: no triangles in the file");
  EXPECT_EQ(DiagnosticAt(s, "duration_s", "too long").Format(), top + ":2:13: duration_s: too long");
  EXPECT_EQ(DiagnosticAt(s, "rope.length_m", "x").Format(), "--set:1:15: rope.length_m: x");
  // a defaulted key: the scenario file itself
  EXPECT_EQ(DiagnosticAt(s, "control.plugin", "cannot load").Format(),
            top + ":1:1: control.plugin: cannot load");
}

}  // namespace
}  // namespace heavesim

namespace heavesim {
namespace {

// Each block's operator== sees every field: one value changed in a block, written in a
// file, makes that block (and only that block) compare unequal to the defaults. The
// rows include the fields the old field-by-field comparison missed.
TEST(ScenarioLoaderTest, OperatorEqualsSeesEveryBlockField) {
  const Scenario defaults = MustLoad("seed: 1\n");
  struct Row {
    const char* yaml;
    bool (*same)(const Scenario&, const Scenario&);
  };
  const auto sea = [](const Scenario& a, const Scenario& b) { return a.sea == b.sea; };
  const auto hull = [](const Scenario& a, const Scenario& b) { return a.hull == b.hull; };
  const auto crane = [](const Scenario& a, const Scenario& b) { return a.crane == b.crane; };
  const auto payload = [](const Scenario& a, const Scenario& b) { return a.payload == b.payload; };
  const auto rope = [](const Scenario& a, const Scenario& b) { return a.rope == b.rope; };
  const auto physics = [](const Scenario& a, const Scenario& b) { return a.physics == b.physics; };
  const auto drive = [](const Scenario& a, const Scenario& b) { return a.drive == b.drive; };
  const auto control = [](const Scenario& a, const Scenario& b) { return a.control == b.control; };
  const auto predict = [](const Scenario& a, const Scenario& b) { return a.predict == b.predict; };
  const auto sensors = [](const Scenario& a, const Scenario& b) { return a.sensors == b.sensors; };
  const Row rows[] = {
      {"sea: {formula1_a: amplitude}\n", sea},
      {"sea: {frequency: paper_reciprocal}\n", sea},
      {"sea: {changes: [{at_s: 30, heading_deg: 60}]}\n", sea},
      {"sea: {changes: [{at_s: 30, period_s: 7}]}\n", sea},
      {"hull: {initial: {heave_m: 0.5}}\n", hull},
      {"hull: {initial: {roll_deg: 2}}\n", hull},
      {"hull: {initial: {pitch_deg: 1}}\n", hull},
      {"hull: {cog_m: [0, 0, 4]}\n", hull},
      {"hull: {database: none}\n", hull},
      {"hull: {radiation_memory_s: 30}\n", hull},
      {"crane: {boom_tip_m: [0, 12, 33]}\n", crane},
      {"payload: {size_m: [2, 2, 3]}\n", payload},
      {"rope: {max_stretch_fraction: 0.1}\n", rope},
      {"rope: {initial_beta_deg: 3}\n", rope},
      {"physics: {max_tension_factor: 20}\n", physics},
      {"physics: {fixed_hull: true}\n", physics},
      {"drive: {motor: {L_q_H: 0.08e-3}}\n", drive},
      {"drive: {speed_loop: {design_payload_kg: 500}}\n", drive},
      {"drive: {changes: [{at_s: 30, L_q_H: 0.08e-3}]}\n", drive},
      {"control: {pso: {penalty_factor: 20}}\n", control},
      {"control: {qp: {dual_tolerance: 1.0e-9}}\n", control},
      {"control: {increment_max_mps: 0.4}\n", control},
      {"predict: {ar_decimation: 4}\n", predict},
      {"predict: {oracle_offset_s: 2}\n", predict},
      {"predict: {oracle_record: closed_loop}\n", predict},
      {"predict: {oracle_iterations: 3}\n", predict},
      {"predict: {mode: harmonic}\n", predict},
      {"predict: {harmonic_coherence_s: 60}\n", predict},
      {"predict: {mode: combined}\n", predict},
      {"predict: {combined_memory_s: 5}\n", predict},
      {"sensors: {delay_changes: [{at_s: 10, delay_s: 0.1}]}\n", sensors},
      {"sensors: {dropouts: [{from_s: 1, to_s: 2}]}\n", sensors},
  };
  for (const Row& row : rows) {
    const Scenario changed = MustLoad(row.yaml);
    EXPECT_FALSE(row.same(changed, defaults)) << row.yaml;
    EXPECT_TRUE(row.same(changed, changed)) << row.yaml;
  }
  // the ratio keys against the ratio model's defaults (they need hull.database: none)
  EXPECT_FALSE(MustLoad("hull: {database: none}\n").hull ==
               MustLoad("hull: {database: none, added_mass: {yaw: 0.4}}\n").hull);
}

}  // namespace
}  // namespace heavesim
