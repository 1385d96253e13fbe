// hull.database and hull.forces linear: the sources, what the ratio keys become with a
// database, and the errors at the key. Oracle: positions counted by hand.
#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::MustLoad;
using testing_util::OnlyError;

TEST(ScenarioKeysHullDatabaseTest, DefaultIsTheStripTheoryAndNoneGivesTheRatios) {
  const Scenario s = MustLoad("seed: 1\n");
  EXPECT_EQ(s.hull.database, HullDatabaseSource::kStripTheory);
  EXPECT_EQ(s.hull.forces, HullForceModel::kPressure);
  EXPECT_EQ(s.hull.heave_damping_ratio, 0.0);
  EXPECT_EQ(s.hull.radiation_memory_s, 20.0);
  const Scenario none = MustLoad("hull:\n  database: none\n");
  EXPECT_EQ(none.hull.database, HullDatabaseSource::kNone);
  EXPECT_EQ(none.hull.heave_damping_ratio, 0.10);
  EXPECT_EQ(none.hull.roll_damping_ratio, 0.05);
  const Scenario ratios = MustLoad("hull:\n  database: none\n  added_mass:\n    heave: 3\n");
  EXPECT_EQ(ratios.hull.added_mass_ratio[2], 3.0);
}

TEST(ScenarioKeysHullDatabaseTest, ADatabaseTakesTheRatiosDampingOnlyWhereGiven) {
  const Scenario s = MustLoad("hull:\n  database: strip_theory\n  forces: linear\n  radiation_memory_s: 30\n");
  EXPECT_EQ(s.hull.database, HullDatabaseSource::kStripTheory);
  EXPECT_EQ(s.hull.forces, HullForceModel::kLinear);
  EXPECT_EQ(s.hull.radiation_memory_s, 30.0);
  // the radiation memory is the damping: the ratios' defaults give way
  EXPECT_EQ(s.hull.heave_damping_ratio, 0.0);
  EXPECT_EQ(s.hull.roll_damping_ratio, 0.0);
  EXPECT_EQ(s.hull.pitch_damping_ratio, 0.0);
  // a ratio given explicitly is viscous damping on top
  const Scenario v = MustLoad("hull:\n  database: strip_theory\n  damping:\n    roll: 0.03\n");
  EXPECT_EQ(v.hull.roll_damping_ratio, 0.03);
  EXPECT_EQ(v.hull.heave_damping_ratio, 0.0);
}

// the bilge eddies that potential flow leaves out are on with a database; the ratio
// model's roll ratio stands for all of its roll damping, so none turns them off unless given
TEST(ScenarioKeysHullDatabaseTest, RollEddyDampingIsOnWithADatabaseAndOffWithTheRatios) {
  EXPECT_EQ(MustLoad("seed: 1\n").hull.roll_eddy_damping, RollEddyDamping::kIkedaBarge);
  EXPECT_EQ(MustLoad("hull:\n  database: none\n").hull.roll_eddy_damping, RollEddyDamping::kNone);
  EXPECT_EQ(MustLoad("hull:\n  database: none\n  damping:\n    roll_eddy: ikeda_barge\n").hull.roll_eddy_damping,
            RollEddyDamping::kIkedaBarge);
  EXPECT_EQ(MustLoad("hull:\n  damping:\n    roll_eddy: none\n").hull.roll_eddy_damping, RollEddyDamping::kNone);
  EXPECT_EQ(OnlyError("hull:\n  damping:\n    roll_eddy: bilge\n"),
            "case.yaml:3:16: hull.damping.roll_eddy: must be one of ikeda_barge, none; got \"bilge\"");
}

TEST(ScenarioKeysHullDatabaseTest, ErrorsNameTheKeyAndThePlace) {
  EXPECT_EQ(OnlyError("hull:\n  database: none\n  forces: linear\n"),
            "case.yaml:3:11: hull.forces: linear needs a hydrodynamic database: give hull.database");
  EXPECT_EQ(OnlyError("hull:\n  forces: waves\n"),
            "case.yaml:2:11: hull.forces: must be one of pressure, linear, paper; got \"waves\"");
  EXPECT_EQ(OnlyError("hull:\n  database: strip_theory\n  added_mass:\n    heave: 1\n"),
            "case.yaml:4:5: hull.added_mass: not with a hydrodynamic database (hull.database, strip_theory "
            "unless given): the added mass is the database's A(inf); give hull.database: none for the "
            "constant ratios");
  // the default is a database too
  EXPECT_EQ(OnlyError("hull:\n  added_mass:\n    heave: 1\n").rfind("case.yaml:3:5: hull.added_mass: not with", 0), 0u);
  EXPECT_EQ(OnlyError("hull:\n  radiation_memory_s: 0\n"),
            "case.yaml:2:23: hull.radiation_memory_s: must be in (0, 600], got 0");
  const std::string missing = OnlyError("hull:\n  database: /no/such/file.hdb\n");
  EXPECT_EQ(missing, "case.yaml:2:13: hull.database: file not found: /no/such/file.hdb");
}

TEST(ScenarioKeysHullDatabaseTest, AFileTheImportCannotReadIsAnErrorAtTheKey) {
  // a file that is no BEM result (this test's own source)
  const std::string path = std::string(HEAVESIM_SOURCE_DIR) + "/tests/scenario/scenario_keys_hull_database_test.cc";
  const std::string error = OnlyError("hull:\n  database: " + path + "\n");
  EXPECT_EQ(error.rfind("case.yaml:2:13: hull.database: none, strip_theory, or a readable BEM file; cannot read " + path,
                        0),
            0u)
      << error;
}

TEST(ScenarioKeysHullDatabaseTest, TheMappingsKeysAreCheckedAtTheirPositions) {
  EXPECT_EQ(OnlyError("hull:\n  database:\n    time_convention: exp_minus_iwt\n"),
            "case.yaml:3:5: hull.database: a mapping needs file: the BEM results file");
  const std::string missing = OnlyError("hull:\n  database:\n    file: /no/such/file.h5\n");
  EXPECT_EQ(missing, "case.yaml:3:11: hull.database.file: file not found: /no/such/file.h5");
  const std::string path = std::string(HEAVESIM_SOURCE_DIR) + "/tests/scenario/scenario_keys_hull_database_test.cc";
  const std::string convention =
      OnlyError("hull:\n  database:\n    file: " + path + "\n    time_convention: minus\n");
  EXPECT_EQ(convention.rfind("case.yaml:4:22: hull.database.time_convention: ", 0), 0u) << convention;
  EXPECT_NE(convention.find("exp_minus_iwt"), std::string::npos) << convention;
  EXPECT_EQ(OnlyError("hull:\n  database:\n    file: " + path + "\n    units: si\n"),
            "case.yaml:4:12: hull.database.units: si needs hull.database.water_density_kg_m3 (the density the "
            "file's values were made with)");
  EXPECT_EQ(OnlyError("hull:\n  database:\n    file: " + path + "\n    length_scale_m: 0\n"),
            "case.yaml:4:21: hull.database.length_scale_m: must be > 0, got 0");
  // a key of no meaning there (and this file, which is no BEM result)
  const std::vector<std::string> unknown =
      testing_util::ErrorsOf("hull:\n  database:\n    file: " + path + "\n    origin: [0, 0, 2]\n");
  ASSERT_EQ(unknown.size(), 2u);
  EXPECT_EQ(unknown[1].rfind("case.yaml:4:5: hull.database.origin: unknown key; valid keys here: file, "
                             "reference_point_m, time_convention, units, length_scale_m, water_density_kg_m3",
                             0),
            0u)
      << unknown[1];
}

}  // namespace
}  // namespace heavesim
