// The `sensors` keys (src/scenario/scenario_keys_sensors.cc) and the fault limits of rope
// and physics: defaults, values reaching SensorsParams / RopeParams / PhysicsParams, null
// and extends, --set, and every error with its position.
// Oracle: the defaults of src/sensors/sensors_params.h, values
// written inline, positions counted by hand in the inline YAML.
#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::ErrorsOf;
using testing_util::Joined;
using testing_util::MustLoad;
using testing_util::OnlyError;
using testing_util::ScratchDir;

TEST(ScenarioKeysSensorsTest, DefaultsAreNoFaultsAndTheDocumentedLimits) {
  const Scenario s = MustLoad("seed: 1\n");
  EXPECT_TRUE(s.sensors.dropouts.empty());
  EXPECT_TRUE(s.sensors.delay_changes.empty());
  EXPECT_EQ(s.rope.max_stretch_fraction, 0.05);
  EXPECT_EQ(s.physics.max_tension_factor, 50.0);
}

TEST(ScenarioKeysSensorsTest, DropoutsAndDelayChangesReachSensorsParams) {
  const Scenario s = MustLoad(R"(
sensors:
  delay_s: 0.01
  dropouts:
    - {from_s: 20, to_s: 22}
    - {from_s: 5, to_s: 5.5}
  delay_changes:
    - {at_s: 0, delay_s: 0.02}
    - {at_s: 30, delay_s: 0.05}
)");
  ASSERT_EQ(s.sensors.dropouts.size(), 2u);
  EXPECT_EQ(s.sensors.dropouts[0].from_s, 20.0);
  EXPECT_EQ(s.sensors.dropouts[0].to_s, 22.0);
  // windows need not come in order (the channel checks each against t)
  EXPECT_EQ(s.sensors.dropouts[1].from_s, 5.0);
  EXPECT_EQ(s.sensors.dropouts[1].to_s, 5.5);
  ASSERT_EQ(s.sensors.delay_changes.size(), 2u);
  EXPECT_EQ(s.sensors.delay_changes[0].at_s, 0.0);
  EXPECT_EQ(s.sensors.delay_changes[0].delay_s, 0.02);
  EXPECT_EQ(s.sensors.delay_changes[1].at_s, 30.0);
  EXPECT_EQ(s.sensors.delay_changes[1].delay_s, 0.05);
  EXPECT_EQ(s.sensors.delay_s, 0.01);
}

TEST(ScenarioKeysSensorsTest, FaultLimitsReachRopeAndPhysics) {
  const Scenario s = MustLoad("rope:\n  max_stretch_fraction: 0.02\nphysics:\n  max_tension_factor: 10\n");
  EXPECT_EQ(s.rope.max_stretch_fraction, 0.02);
  EXPECT_EQ(s.physics.max_tension_factor, 10.0);
}

TEST(ScenarioKeysSensorsTest, EmptyListsAndNullGiveNoFaults) {
  EXPECT_TRUE(MustLoad("sensors:\n  dropouts: []\n").sensors.dropouts.empty());
  EXPECT_TRUE(MustLoad("sensors:\n  delay_changes:\n").sensors.delay_changes.empty());
}

TEST(ScenarioKeysSensorsTest, ListsReplaceInheritedOnesAndNullClearsThem) {
  ScratchDir dir;
  dir.Write("base.yaml",
            "sensors:\n  dropouts: [{from_s: 1, to_s: 2}]\n  delay_changes: [{at_s: 3, delay_s: 0.1}]\n");
  const std::string replaced =
      dir.Write("replaced.yaml", "extends: base.yaml\nsensors:\n  dropouts: [{from_s: 7, to_s: 8}]\n");
  const std::string cleared =
      dir.Write("cleared.yaml", "extends: base.yaml\nsensors:\n  dropouts: ~\n  delay_changes: ~\n");
  const ScenarioLoad a = LoadScenario(replaced);
  ASSERT_TRUE(a.ok()) << Joined(a);
  ASSERT_EQ(a.scenario->sensors.dropouts.size(), 1u);
  EXPECT_EQ(a.scenario->sensors.dropouts[0].from_s, 7.0);
  EXPECT_EQ(a.scenario->sensors.delay_changes.size(), 1u);  // inherited
  const ScenarioLoad b = LoadScenario(cleared);
  ASSERT_TRUE(b.ok()) << Joined(b);
  EXPECT_TRUE(b.scenario->sensors.dropouts.empty());
  EXPECT_TRUE(b.scenario->sensors.delay_changes.empty());
}

TEST(ScenarioKeysSensorsTest, SetGivesAWholeList) {
  const Scenario s = MustLoad("seed: 1\n", "test.yaml",
                              {"sensors.dropouts=[{from_s: 10, to_s: 12}]",
                               "sensors.delay_changes=[{at_s: 30, delay_s: 0.05}]"});
  ASSERT_EQ(s.sensors.dropouts.size(), 1u);
  EXPECT_EQ(s.sensors.dropouts[0].to_s, 12.0);
  ASSERT_EQ(s.sensors.delay_changes.size(), 1u);
  EXPECT_EQ(s.sensors.delay_changes[0].delay_s, 0.05);
  EXPECT_EQ(OnlyError("seed: 1\n", {"sensors.dropouts=[{from_s: 10, to_s: 9}]"}),
            "--set:1:38: sensors.dropouts[0].to_s: must be > sensors.dropouts[0].from_s (10), got 9");
}

TEST(ScenarioKeysSensorsTest, DropoutErrors) {
  EXPECT_EQ(OnlyError("sensors:\n  dropouts:\n    - {from_s: 20, to_s: 10}\n"),
            "case.yaml:3:26: sensors.dropouts[0].to_s: must be > sensors.dropouts[0].from_s (20), got 10");
  // an empty window is a typo too
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: [{from_s: 5, to_s: 5}]\n"),
            "case.yaml:2:32: sensors.dropouts[0].to_s: must be > sensors.dropouts[0].from_s (5), got 5");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: [{from_s: -1, to_s: 5}]\n"),
            "case.yaml:2:23: sensors.dropouts[0].from_s: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: [{from_s: 1, to_s: .inf}]\n"),
            "case.yaml:2:32: sensors.dropouts[0].to_s: must be finite and >= 0, got .inf");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts:\n    - {from_s: 20}\n"),
            "case.yaml:3:7: sensors.dropouts[0].to_s: required key is missing");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: {from_s: 20, to_s: 22}\n"),
            "case.yaml:2:13: sensors.dropouts: expected a list of {from_s, to_s}, got a map");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: [[20, 22]]\n"),
            "case.yaml:2:14: sensors.dropouts[0]: expected a map {from_s, to_s}, got a list");
  EXPECT_EQ(OnlyError("sensors:\n  dropouts: [{from_s: 1, to_s: 2, until_s: 3}]\n"),
            "case.yaml:2:35: sensors.dropouts[0].until_s: unknown key; valid keys here: from_s, to_s");
}

TEST(ScenarioKeysSensorsTest, AMisspeltItemKeyIsMissingAndUnknownWithASuggestion) {
  EXPECT_EQ(ErrorsOf("sensors:\n  dropouts: [{from: 1, to_s: 2}]\n"),
            (std::vector<std::string>{
                "case.yaml:2:14: sensors.dropouts[0].from_s: required key is missing",
                "case.yaml:2:15: sensors.dropouts[0].from: unknown key; did you mean "
                "\"sensors.dropouts[0].from_s\"?"}));
}

TEST(ScenarioKeysSensorsTest, DelayChangeErrors) {
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes:\n    - {at_s: 30, delay_s: 0.05}\n"
                      "    - {at_s: 10, delay_s: 0.1}\n"),
            "case.yaml:4:14: sensors.delay_changes[1].at_s: must be > 30 (delay changes are in time "
            "order), got 10");
  // two changes at one time: which one holds would depend on the order
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes: [{at_s: 30, delay_s: 0.05}, {at_s: 30, delay_s: 0}]\n"),
            "case.yaml:2:53: sensors.delay_changes[1].at_s: must be > 30 (delay changes are in time "
            "order), got 30");
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes: [{at_s: 30, delay_s: -0.05}]\n"),
            "case.yaml:2:39: sensors.delay_changes[0].delay_s: must be >= 0, got -0.05");
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes: [{at_s: -1, delay_s: 0.05}]\n"),
            "case.yaml:2:26: sensors.delay_changes[0].at_s: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes: [{at_s: 1}]\n"),
            "case.yaml:2:19: sensors.delay_changes[0].delay_s: required key is missing");
  EXPECT_EQ(OnlyError("sensors:\n  delay_changes: 0.05\n"),
            "case.yaml:2:18: sensors.delay_changes: expected a list of {at_s, delay_s}, got 0.05");
}

TEST(ScenarioKeysSensorsTest, FaultLimitErrors) {
  EXPECT_EQ(OnlyError("rope:\n  max_stretch_fraction: 0\n"),
            "case.yaml:2:25: rope.max_stretch_fraction: must be > 0, got 0");
  EXPECT_EQ(OnlyError("rope:\n  max_stretch_fraction: .nan\n"),
            "case.yaml:2:25: rope.max_stretch_fraction: must be finite and > 0, got .nan");
  // the hanging load pulls with 1 x its weight
  EXPECT_EQ(OnlyError("physics:\n  max_tension_factor: 1\n"),
            "case.yaml:2:23: physics.max_tension_factor: must be > 1, got 1");
  EXPECT_EQ(OnlyError("physics:\n  max_tension_factor: 1e999\n"),
            "case.yaml:2:23: physics.max_tension_factor: must be finite and > 1, got 1e999");
  EXPECT_EQ(OnlyError("physics:\n  max_tension: 10\n"),
            "case.yaml:2:3: physics.max_tension: unknown key; did you mean "
            "\"physics.max_tension_factor\"?");
}

TEST(ScenarioKeysSensorsTest, ThePreviewShiftDefaultsToTheSensorsDelayAndIsBounded) {
  EXPECT_FALSE(MustLoad("sensors:\n  delay_s: 0.02\n").predict.latency_s.has_value());
  EXPECT_EQ(MustLoad("predict:\n  latency_s: 0.03\n").predict.latency_s, 0.03);
  EXPECT_EQ(OnlyError("predict:\n  latency_s: -0.01\n").substr(0, 30), "case.yaml:2:14: predict.latenc");
  EXPECT_EQ(OnlyError("predict:\n  latency_s: 11\n").substr(0, 35), "case.yaml:2:14: predict.latency_s: ");
  // the default shift has the key's bound: a long delay names both keys
  const std::string e = OnlyError("sensors:\n  delay_s: 20\n");
  EXPECT_EQ(e.substr(0, 32), "case.yaml:2:12: sensors.delay_s:") << e;
  EXPECT_NE(e.find("predict.latency_s"), std::string::npos) << e;
  EXPECT_EQ(MustLoad("sensors:\n  delay_s: 20\npredict:\n  latency_s: 0.5\n").predict.latency_s, 0.5);
}

TEST(ScenarioKeysSensorsTest, TheMruAndTheSwingSensorReachSensorsParams) {
  const Scenario ideal = MustLoad("seed: 1\n");
  EXPECT_EQ(ideal.sensors.heave_model, HeaveModel::kIdeal);
  EXPECT_EQ(HeaveLatency(ideal.sensors), 0.0);
  const Scenario s = MustLoad(R"(
sensors:
  delay_s: 0.01
  heave:
    model: mru
    mru: {latency_s: 0.02, filter_order: 4, filter_corner_period_s: 30, accelerometer_bias_mps2: -0.002}
  swing: {noise_sigma_rad: 0.001, delay_s: 0.05}
)");
  EXPECT_EQ(s.sensors.heave_model, HeaveModel::kMru);
  EXPECT_EQ(s.sensors.mru.filter_order, 4);
  EXPECT_EQ(s.sensors.mru.filter_corner_period_s, 30.0);
  EXPECT_EQ(s.sensors.mru.accelerometer_bias_mps2, -0.002);
  EXPECT_EQ(s.sensors.swing_noise_sigma_rad, 0.001);
  EXPECT_EQ(s.sensors.swing_delay_s, 0.05);
  EXPECT_NEAR(HeaveLatency(s.sensors), 0.03, 1e-15);
  // an order that would leave an integrator of the bias, a typo of the model, the swing
  // noise given twice
  EXPECT_EQ(OnlyError("sensors:\n  heave:\n    mru:\n      filter_order: 1\n").substr(0, 50),
            "case.yaml:4:21: sensors.heave.mru.filter_order: mu");
  EXPECT_NE(OnlyError("sensors:\n  heave:\n    model: mrU\n").find("sensors.heave.model"), std::string::npos);
  EXPECT_NE(OnlyError("sensors:\n  angle_noise_sigma_deg: 1\n  swing:\n    noise_sigma_rad: 0.01\n")
                .find("sensors.swing.noise_sigma_rad: give the swing angles' noise once"),
            std::string::npos);
}

}  // namespace
}  // namespace heavesim
