// Every class of scenario error, with its exact `file:line:col: key: message` text.
// Oracle: positions counted by hand in the inline YAML (1-based line and column).
#include "scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Contains;
using testing_util::ErrorsOf;
using testing_util::Joined;
using testing_util::Messages;
using testing_util::OnlyError;
using testing_util::ScratchDir;

TEST(ScenarioErrorsTest, OutOfRangeValueNamesFileLineColumnKeyAndNumber) {
  // the example of docs/design.md (Validation at the edge): line 14, the value at column 13
  const std::string yaml = "duration_s: 60\n" + std::string(11, '\n') + "rope:\n  length_m: -5\n";
  EXPECT_EQ(OnlyError(yaml), "case.yaml:14:13: rope.length_m: must be > 0, got -5");
}

TEST(ScenarioErrorsTest, UnknownKeySuggestsTheClosestValidKey) {
  EXPECT_EQ(OnlyError("rope:\n  lenght_m: 20\n"),
            "case.yaml:2:3: rope.lenght_m: unknown key; did you mean \"rope.length_m\"?");
  EXPECT_EQ(OnlyError("duration: 20\n"),
            "case.yaml:1:1: duration: unknown key; did you mean \"duration_s\"?");
  EXPECT_EQ(OnlyError("sea:\n  model: regular\n  Heading_deg: 20\n"),
            "case.yaml:3:3: sea.Heading_deg: unknown key; did you mean \"sea.heading_deg\"?");
}

TEST(ScenarioErrorsTest, UnknownKeyInTheWrongSectionPointsToWhereItBelongs) {
  EXPECT_EQ(OnlyError("speed_mps: 0.2\n"),
            "case.yaml:1:1: speed_mps: unknown key here; did you mean \"rope.speed_mps\"?");
}

TEST(ScenarioErrorsTest, UnknownKeyFarFromAnyListsTheValidKeys) {
  EXPECT_EQ(OnlyError("physics:\n  wobble: 1\n"),
            "case.yaml:2:3: physics.wobble: unknown key; valid keys here: rate_Hz, "
            "output_rate_Hz, fixed_hull, max_tension_factor");
  EXPECT_EQ(OnlyError("physics:\n  controller: pi\n"),
            "case.yaml:2:3: physics.controller: unknown key here; did you mean "
            "\"control.controller\"?");
}

TEST(ScenarioErrorsTest, WrongTypes) {
  EXPECT_EQ(OnlyError("duration_s: long\n"),
            "case.yaml:1:13: duration_s: expected a number, got \"long\"");
  EXPECT_EQ(OnlyError("duration_s: \"60\"\n"),
            "case.yaml:1:13: duration_s: expected a number, got the string \"60\"");
  EXPECT_EQ(OnlyError("hull:\n  cog_m: {x: 1}\n"),
            "case.yaml:2:10: hull.cog_m: expected a list of 3 numbers [x, y, z], got a map");
  EXPECT_EQ(OnlyError("hull:\n  cog_m: [0, 0]\n"),
            "case.yaml:2:10: hull.cog_m: expected 3 numbers [x, y, z], got 2");
  EXPECT_EQ(OnlyError("rope: [1, 2]\n"), "case.yaml:1:7: rope: expected a map of keys, got a list");
  EXPECT_EQ(OnlyError("sea:\n  changes: {at_s: 3}\n"),
            "case.yaml:2:12: sea.changes: expected a list of {at_s, heading_deg, amplitude_m, "
            "period_s}, got a map");
  EXPECT_EQ(OnlyError("physics:\n  fixed_hull: yes\n"),
            "case.yaml:2:15: physics.fixed_hull: expected true or false, got \"yes\"");
  EXPECT_EQ(OnlyError("name: [a]\n"), "case.yaml:1:7: name: expected a string, got a list");
  EXPECT_EQ(OnlyError("rope:\n  length_m:\n"),
            "case.yaml:2:3: rope.length_m: expected a number, got null");
  EXPECT_EQ(OnlyError("hull:\n  forces: presure\n"),
            "case.yaml:2:11: hull.forces: must be one of pressure, linear, paper; got \"presure\" (did "
            "you mean pressure?)");
}

TEST(ScenarioErrorsTest, NonPositiveSizesMassesPeriodsDurationsAndRates) {
  EXPECT_EQ(OnlyError("payload:\n  mass_kg: 0\n"),
            "case.yaml:2:12: payload.mass_kg: must be > 0, got 0");
  EXPECT_EQ(OnlyError("hull:\n  mass_kg: -1.0e6\n"),
            "case.yaml:2:12: hull.mass_kg: must be > 0, got -1.0e6");
  EXPECT_EQ(OnlyError("sea:\n  period_s: -7\n"), "case.yaml:2:13: sea.period_s: must be > 0, got -7");
  EXPECT_EQ(OnlyError("duration_s: 0\n"), "case.yaml:1:13: duration_s: must be in (0, 86400], got 0");
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 0\n"),
            "case.yaml:2:12: physics.rate_Hz: must be in (0, 100000], got 0");
  EXPECT_EQ(OnlyError("rope:\n  axial_stiffness_N: -1\n"),
            "case.yaml:2:22: rope.axial_stiffness_N: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("sea:\n  wind_speed_mps: 40\n"),
            "case.yaml:2:19: sea.wind_speed_mps: must be in [0, 30], got 40");
  EXPECT_EQ(OnlyError("rope:\n  initial_beta_deg: -90\n"),
            "case.yaml:2:21: rope.initial_beta_deg: must be in (-90, 90), got -90");
}

TEST(ScenarioErrorsTest, NanAndInfinityAreOutOfRange) {
  EXPECT_EQ(OnlyError("duration_s: .nan\n"),
            "case.yaml:1:13: duration_s: must be finite and in (0, 86400], got .nan");
  EXPECT_EQ(OnlyError("sea:\n  heading_deg: .inf\n"),
            "case.yaml:2:16: sea.heading_deg: must be finite and in [-360, 360], got .inf");
  EXPECT_EQ(OnlyError("rope:\n  speed_mps: -.inf\n"),
            "case.yaml:2:14: rope.speed_mps: must be finite, got -.inf");
  EXPECT_TRUE(Contains(OnlyError("rope:\n  speed_mps: nan\n"), "must be finite, got nan"));
  EXPECT_TRUE(Contains(OnlyError("rope:\n  length_m: 1e999\n"), "must be finite and > 0"));
  EXPECT_TRUE(Contains(OnlyError("crane:\n  boom_tip_m: [0, .nan, 3]\n"), "case.yaml:2:19: crane.boom_tip_m[1]: must be finite, got .nan"));
}

TEST(ScenarioErrorsTest, IntegersWhereIntegersAreNeeded) {
  EXPECT_EQ(OnlyError("sea:\n  components: 64.5\n"),
            "case.yaml:2:15: sea.components: must be an integer, got 64.5");
  EXPECT_EQ(OnlyError("sea:\n  directions: 0\n"),
            "case.yaml:2:15: sea.directions: must be in [1, 360], got 0");
  EXPECT_EQ(OnlyError("seed: -1\n"), "case.yaml:1:7: seed: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("seed: 1.0\n"), "case.yaml:1:7: seed: must be an integer, got 1.0");
  EXPECT_EQ(OnlyError("seed: 18446744073709551616\n"),
            "case.yaml:1:7: seed: must be < 2^64, got 18446744073709551616");
}

TEST(ScenarioErrorsTest, RopeLengthMustLieBetweenItsLimits) {
  EXPECT_EQ(OnlyError("rope:\n  length_m: 120\n"),
            "case.yaml:2:13: rope.length_m: must be < rope.max_length_m (100), got 120");
  EXPECT_EQ(OnlyError("rope:\n  min_length_m: 30\n"),
            "case.yaml:2:17: rope.min_length_m: must be < rope.length_m (25), got 30");
  EXPECT_EQ(OnlyError("rope:\n  max_length_m: 25\n"),
            "case.yaml:2:17: rope.max_length_m: must be > rope.length_m (25), got 25");
}

TEST(ScenarioErrorsTest, ChecksAcrossKeys) {
  EXPECT_EQ(OnlyError("hull:\n  box: {draft_m: 2}\n  mass_kg: 1.0e6\n"),
            "case.yaml:3:12: hull.mass_kg: give hull.mass_kg or hull.box.draft_m, not both");
  EXPECT_EQ(OnlyError("hull:\n  box: {depth_m: 5, draft_m: 6}\n"),
            "case.yaml:2:30: hull.box.draft_m: must be < hull.box.depth_m (5), got 6");
  EXPECT_TRUE(Contains(OnlyError("hull:\n  mass_kg: 1.0e7\n"), "hull.mass_kg: floats the box at a draft of 15.24 m"));
  EXPECT_EQ(OnlyError("physics:\n  output_rate_Hz: 2000\n"),
            "case.yaml:2:19: physics.output_rate_Hz: must be <= physics.rate_Hz (1000), got 2000");
  EXPECT_EQ(OnlyError("sea:\n  model: jonswap\n  spreading_s: 10\n  directions: 1\n"),
            "case.yaml:4:15: sea.directions: must be >= 2 when sea.spreading_s > 0, got 1");
}

TEST(ScenarioErrorsTest, SeaChangesNeedATimeInOrder) {
  EXPECT_EQ(OnlyError("sea:\n  changes:\n    - {heading_deg: 60}\n"),
            "case.yaml:3:7: sea.changes[0].at_s: required key is missing");
  EXPECT_EQ(
      OnlyError("sea:\n  changes:\n    - {at_s: 30, heading_deg: 60}\n    - {at_s: 20, heading_deg: 45}\n"),
      "case.yaml:4:14: sea.changes[1].at_s: must be > 30 (changes are in time order), got 20");
  // one cross-fade at a time (sea/wave_field.h): the previous change's must have ended
  EXPECT_EQ(
      OnlyError("sea:\n  changes:\n    - {at_s: 30, heading_deg: 60}\n    - {at_s: 35, heading_deg: 45}\n"),
      "case.yaml:4:14: sea.changes[1].at_s: must be at least sea.change_ramp_s = 10 s after the previous "
      "change's 30 s, got 35");
  EXPECT_TRUE(LoadScenarioFromString("sea:\n  change_ramp_s: 5\n  changes:\n    - {at_s: 30, heading_deg: 60}\n"
                                     "    - {at_s: 35, heading_deg: 45}\n",
                                     "case.yaml")
                  .ok());
  EXPECT_EQ(OnlyError("sea:\n  changes:\n    - {at_s: -1, heading_deg: 60}\n"),
            "case.yaml:3:14: sea.changes[0].at_s: must be >= 0, got -1");
  EXPECT_EQ(OnlyError("sea:\n  changes:\n    - {at_s: 3}\n"),
            "case.yaml:3:7: sea.changes[0]: give at least one of heading_deg, amplitude_m, period_s");
  // a misspelt key is the one problem, not also a change that changes nothing
  EXPECT_EQ(OnlyError("sea:\n  changes:\n    - {at_s: 3, heding_deg: 60}\n"),
            "case.yaml:3:17: sea.changes[0].heding_deg: unknown key; did you mean "
            "\"sea.changes[0].heading_deg\"?");
  EXPECT_EQ(OnlyError("drive:\n  changes:\n    - {at_s: 3, R_s: 5}\n"),
            "case.yaml:3:17: drive.changes[0].R_s: unknown key; did you mean "
            "\"drive.changes[0].R_s_ohm\"?");
}

TEST(ScenarioErrorsTest, DuplicateKeysAreReportedAtTheSecond) {
  EXPECT_EQ(OnlyError("rope:\n  length_m: 20\n  speed_mps: 0\n  length_m: 30\n"),
            "case.yaml:4:3: rope.length_m: duplicate key (first given at 2:3)");
  EXPECT_EQ(OnlyError("sea: {heading_deg: 1, heading_deg: 2}\n"),
            "case.yaml:1:23: sea.heading_deg: duplicate key (first given at 1:7)");
}

TEST(ScenarioErrorsTest, EveryProblemIsReportedNotJustTheFirst) {
  const std::vector<std::string> errors = ErrorsOf(
      "duration_s: -1\nseed: x\nrope:\n  length_m: 0\n  sped_mps: 1\nphysics:\n  rate_Hz: .inf\n");
  ASSERT_EQ(errors.size(), 5u) << ::testing::PrintToString(errors);
  EXPECT_TRUE(Contains(errors[0], "case.yaml:1:13: duration_s:"));
  EXPECT_TRUE(Contains(errors[1], "case.yaml:2:7: seed:"));
  EXPECT_TRUE(Contains(errors[2], "case.yaml:4:13: rope.length_m:"));
  EXPECT_TRUE(Contains(errors[3], "case.yaml:5:3: rope.sped_mps:"));
  EXPECT_TRUE(Contains(errors[4], "case.yaml:7:12: physics.rate_Hz:"));
}

TEST(ScenarioErrorsTest, SyntaxErrorsCountFromOne) {
  // yaml-cpp marks the second ':' at 0-based line 1, column 7
  EXPECT_EQ(OnlyError("duration_s: 5\nseed: 1: 2\n"),
            "case.yaml:2:8: YAML syntax error: illegal map value");
  EXPECT_TRUE(Contains(OnlyError("rope: {length_m: 5\n"), "YAML syntax error"));
}

TEST(ScenarioErrorsTest, EmptyFileAndNonMapFile) {
  EXPECT_EQ(OnlyError(""), "case.yaml:1:1: scenario is empty");
  EXPECT_EQ(OnlyError("# nothing but a comment\n\n"), "case.yaml:1:1: scenario is empty");
  EXPECT_EQ(OnlyError("- 1\n- 2\n"), "case.yaml:1:1: a scenario is a map of keys, got a list");
  EXPECT_EQ(OnlyError("seed: 1\n---\nseed: 2\n"),
            "case.yaml:3:1: a scenario is one YAML document; found a second");
}

TEST(ScenarioErrorsTest, BinaryAndNonUtf8TextGiveACleanError) {
  EXPECT_EQ(OnlyError(std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10)),
            "case.yaml:1:1: not a text file: control byte 0x7f");
  EXPECT_EQ(OnlyError("name: caf\xe9\n"), "case.yaml:1:10: not UTF-8 text: byte 0xe9");
  EXPECT_EQ(OnlyError("name: ok\nseed: \xc0\xaf\n"), "case.yaml:2:7: not UTF-8 text: byte 0xc0");
  // every byte value, in a seeded random order, must come back as diagnostics
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes(1 + rng() % 300, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    ScenarioLoad load;
    EXPECT_NO_THROW(load = LoadScenarioFromString(bytes, "garbage.yaml"));
    EXPECT_FALSE(load.ok());
  }
}

TEST(ScenarioErrorsTest, MangledScenariosNeverThrow) {
  // one-character edits of a valid scenario reach the parser's odd corners
  const std::string valid =
      "extends: nowhere/x.yaml\nsea: {model: regular, changes: [{at_s: 3, heading_deg: 2}]}\n"
      "hull:\n  box: {length_m: 40}\n  cog_m: [0, 0, 5]\nrope: &r {length_m: 25}\nx: *r\n";
  const std::string alphabet = "-:[]{},&*!|>'\"#%@`?\n\t 0a.~";
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 500; ++trial) {
    std::string text = valid;
    for (int edit = 0; edit < 3; ++edit)
      text[rng() % text.size()] = alphabet[rng() % alphabet.size()];
    EXPECT_NO_THROW(LoadScenarioFromString(text, "mangled.yaml", {"rope.length_m=[", "=", "a.=1"}));
  }
}

TEST(ScenarioErrorsTest, ExtendsOfAMissingFile) {
  EXPECT_EQ(OnlyError("extends: no_such_base.yaml\n"),
            "case.yaml:1:10: extends: file not found: no_such_base.yaml");
  EXPECT_EQ(OnlyError("extends: [a.yaml, b.yaml]\n"),
            "case.yaml:1:10: extends: expected the path of a scenario file, got a list");
}

TEST(ScenarioErrorsTest, ExtendsCycleNamesTheExtendsThatClosesIt) {
  ScratchDir dir;
  const std::string a = dir.Write("a.yaml", "extends: sub/b.yaml\n");
  const std::string b = dir.Write("sub/b.yaml", "duration_s: 5\nextends:   ../a.yaml\n");
  const ScenarioLoad load = LoadScenario(a);
  ASSERT_EQ(load.errors.size(), 1u) << Joined(load);
  EXPECT_EQ(load.errors[0].Format(),
            b + ":2:12: extends: cycle: " + a + " -> " + b + " -> " + a);

  const std::string self = dir.Write("self.yaml", "seed: 1\nextends: self.yaml\n");
  EXPECT_EQ(Messages(LoadScenario(self)),
            std::vector<std::string>{self + ":2:10: extends: cycle: " + self + " -> " + self});
}

TEST(ScenarioErrorsTest, ErrorsInABaseFileNameTheBaseFile) {
  ScratchDir dir;
  const std::string base = dir.Write("base.yaml", "rope:\n  length_m: -1\n");
  const std::string top = dir.Write("top.yaml", "extends: base.yaml\nduration_s: 0\n");
  EXPECT_EQ(Messages(LoadScenario(top)),
            (std::vector<std::string>{top + ":2:13: duration_s: must be in (0, 86400], got 0",
                                      base + ":2:13: rope.length_m: must be > 0, got -1"}));
}

TEST(ScenarioErrorsTest, MeshProblems) {
  ScratchDir dir;
  const std::string top = dir.Write("run.yaml", "hull:\n  mesh: missing.obj\n  mass_kg: 1.0e6\n");
  const std::string missing =
      std::filesystem::absolute(dir.path() / "missing.obj").lexically_normal().string();
  EXPECT_EQ(Messages(LoadScenario(top)),
            std::vector<std::string>{top + ":2:9: hull.mesh: file not found: " + missing});

  dir.Write("barge.obj", testing_util::BoxObj(40, 16, 5));
  const std::string no_mass = dir.Write("no_mass.yaml", "hull:\n  mesh: barge.obj\n");
  EXPECT_EQ(Messages(LoadScenario(no_mass)),
            std::vector<std::string>{no_mass + ":2:9: hull.mesh: a mesh hull needs hull.mass_kg "
                                               "(no box draft to take it from)"});
  const std::string both = dir.Write(
      "both.yaml", "hull:\n  box: {length_m: 30}\n  mesh: barge.obj\n  mass_kg: 1.0e6\n");
  EXPECT_EQ(Messages(LoadScenario(both)),
            std::vector<std::string>{both + ":3:9: hull.mesh: give hull.box or hull.mesh, not both"});
}

TEST(ScenarioErrorsTest, SetOverridesAreValidatedLikeFileValues) {
  // the column is where the value starts in the override string
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope.length_m=-5"}),
            "--set:1:15: rope.length_m: must be > 0, got -5");
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope.lenght_m=5"}),
            "--set:1:15: rope.lenght_m: unknown key; did you mean \"rope.length_m\"?");
  EXPECT_EQ(OnlyError("seed: 1\n", {"crane.boom_tip_m=[0, x, 1]"}),
            "--set:1:22: crane.boom_tip_m[1]: expected a number, got \"x\"");
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope.length_m"}),
            "--set:1:1: expected KEY=VALUE, got \"rope.length_m\"");
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope..length_m=3"}),
            "--set:1:1: rope..length_m: expected KEY=VALUE with KEY like rope.length_m, got "
            "\"rope..length_m=3\"");
  EXPECT_EQ(OnlyError("seed: 1\n", {"extends=other.yaml"}),
            "--set:1:9: extends: cannot be given with --set");
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope.length_m=[1, 2"}).substr(0, 34),
            "--set:1:15: rope.length_m: YAML sy");
  // an override replaces the file's value, errors and all
  EXPECT_EQ(ErrorsOf("seed: -2\n", {"seed=3", "duration_s=0"}),
            std::vector<std::string>{"--set:1:12: duration_s: must be in (0, 86400], got 0"});
  // file errors come first, then the overrides'
  EXPECT_EQ(ErrorsOf("duration_s: -1\n", {"seed=x"}),
            (std::vector<std::string>{"case.yaml:1:13: duration_s: must be in (0, 86400], got -1",
                                      "--set:1:6: seed: expected an integer, got \"x\""}));
}

}  // namespace
}  // namespace heavesim
