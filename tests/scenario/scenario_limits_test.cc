// The loader's limits and the holes the bad-scenario corpus and the fuzzer found
// (docs/fuzzing.md): one-line diagnostics whatever the input holds, quoted strings that
// never close, tabs, the depth of extends, files that never end, and the upper bounds
// that keep a finite but huge value from hanging a run. Each limit is tested on both
// sides of its boundary.
// Oracle: the rules of scenarios/README.md, positions counted by hand in the inline YAML.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Contains;
using testing_util::ErrorsOf;
using testing_util::Joined;
using testing_util::Messages;
using testing_util::MustLoad;
using testing_util::OnlyError;
using testing_util::ScratchDir;

TEST(ScenarioLimitsTest, DiagnosticsStayOnOneLine) {
  // fuzzer: a --set whose key held carriage returns printed over its own line
  EXPECT_EQ(OnlyError("seed: 1\n", {"rope\r.length_m=3"}),
            "--set:1:1: rope\\r.length_m: expected KEY=VALUE with KEY like rope.length_m, got "
            "\"rope\\r.length_m=3\"");
  // a quoted key or value with a newline or a control character in it
  EXPECT_EQ(OnlyError("\"rope\\nlength_m\": 20\n").substr(0, 42),
            "case.yaml:1:1: rope\\nlength_m: unknown key");
  EXPECT_EQ(OnlyError("duration_s: \"6\\n0\\u0007\"\n"),
            "case.yaml:1:13: duration_s: expected a number, got the string \"6\\n0\\x07\"");
  // the key of a --set is an ASCII name
  EXPECT_TRUE(Contains(OnlyError("seed: 1\n", {"rope.l\xc3\xa4nge=3"}),
                       "--set:1:1: rope.l\xc3\xa4nge: expected KEY=VALUE with KEY like"));
}

TEST(ScenarioLimitsTest, HugeNamesAndValuesAreCutShort) {
  const std::string digits = "1" + std::string(400, '0');
  EXPECT_EQ(OnlyError("payload:\n  mass_kg: " + digits + "\n"),
            "case.yaml:2:12: payload.mass_kg: must be finite and > 0, got " + digits.substr(0, 40) +
                "... (401 characters)");
  const std::string key(300, 'k');
  const std::string message = OnlyError(key + ": 1\n");
  EXPECT_TRUE(Contains(message, "case.yaml:1:1: " + key.substr(0, 197) + "...: unknown key"));
  EXPECT_LT(message.size(), 400u);
}

TEST(ScenarioLimitsTest, AQuotedStringThatNeverClosesIsAnError) {
  // yaml-cpp takes the rest of the file into the string; the rest here is a whole rope
  EXPECT_EQ(OnlyError("name: \"case 1\nrope:\n  length_m: 30\n"),
            "case.yaml:1:7: YAML syntax error: the string opened by \" here is never closed (it "
            "runs to the end)");
  EXPECT_EQ(OnlyError("seed: 1\nname: 'case 1\n"),
            "case.yaml:2:7: YAML syntax error: the string opened by ' here is never closed (it "
            "runs to the end)");
  // without a line break after it yaml-cpp sees the end itself
  EXPECT_EQ(OnlyError("seed: 1\n", {"name=\"abc"}),
            "--set:1:10: name: YAML syntax error: illegal EOF in scalar");
  // closed ones, with escapes, doubled quotes, line breaks, a byte order mark, UTF-8
  EXPECT_EQ(MustLoad("name: \"a \\\" b\"\n").name, "a \" b");
  EXPECT_EQ(MustLoad("name: 'it''s'\n").name, "it's");
  EXPECT_EQ(MustLoad("name: \"two\n  lines\"\n").name, "two lines");
  EXPECT_EQ(MustLoad("\xEF\xBB\xBFname: \"bom\"\n").name, "bom");
  EXPECT_EQ(MustLoad("sea: {model: regular}\nname: \"\xc3\xa9t\xc3\xa9\"\n").name, "\xc3\xa9t\xc3\xa9");
  EXPECT_EQ(MustLoad("name: |\n  \"a block scalar\n").name, "\"a block scalar\n");
}

TEST(ScenarioLimitsTest, ATabInTheIndentationIsNamed) {
  EXPECT_EQ(OnlyError("rope:\n\tlength_m: 25\n"),
            "case.yaml:2:10: YAML syntax error: illegal map value (line 2 is indented with a "
            "tab; YAML indents with spaces)");
  // a tab after the indentation is only white space
  EXPECT_EQ(MustLoad("rope:\n  length_m:\t30\n").rope.length_m, 30.0);
}

// a chain of `depth` files below top.yaml: top -> l1 -> ... -> l<depth>
std::string WriteChain(const ScratchDir& dir, int depth) {
  for (int i = 1; i <= depth; ++i) {
    std::string name = "l", next = "extends: l";
    name += std::to_string(i) + ".yaml";
    next += std::to_string(i + 1) + ".yaml\n";
    dir.Write(name, i < depth ? next : "seed: 7\n");
  }
  return dir.Write("top.yaml", "extends: l1.yaml\n");
}

TEST(ScenarioLimitsTest, ExtendsChainsUpTo32Levels) {
  {
    ScratchDir dir;
    const ScenarioLoad load = LoadScenario(WriteChain(dir, 32));
    ASSERT_TRUE(load.ok()) << Joined(load);
    EXPECT_EQ(load.scenario->seed, 7u);
  }
  ScratchDir dir;
  const std::string top = WriteChain(dir, 33);
  EXPECT_EQ(Messages(LoadScenario(top)),
            std::vector<std::string>{(dir.path() / "l32.yaml").string() +
                                     ":1:10: extends: too deep: at most 32 levels of extends below " +
                                     top + ", got more"});
}

TEST(ScenarioLimitsTest, FilesAreReadUpTo1MiBWhateverSizeTheyReport) {
  ScratchDir dir;
  // 1 MiB of comment is a scenario of one key; one byte more is not
  const std::string pad = "#" + std::string((1 << 20) - 10, 'x') + "\n";
  const std::string fits = dir.Write("fits.yaml", pad + "seed: 1\n");
  ASSERT_EQ(std::filesystem::file_size(fits), 1u << 20);
  EXPECT_TRUE(LoadScenario(fits).ok());
  const std::string big = dir.Write("big.yaml", pad + "seed: 12\n");
  EXPECT_EQ(Messages(LoadScenario(big)),
            std::vector<std::string>{big + ":1:1: file too large for a scenario (1048577 bytes): " + big});
  // files of /proc report size 0; this one is as long as the address space
  if (std::filesystem::exists("/proc/self/pagemap")) {
    EXPECT_EQ(OnlyError("extends: /proc/self/pagemap\n"),
              "case.yaml:1:10: extends: file too large for a scenario (more than 1048576 bytes): "
              "/proc/self/pagemap");
  }
}

TEST(ScenarioLimitsTest, DurationAndPhysicsRateHaveUpperBounds) {
  EXPECT_EQ(MustLoad("duration_s: 86400\n").duration_s, 86400.0);
  EXPECT_EQ(OnlyError("duration_s: 86401\n"), "case.yaml:1:13: duration_s: must be in (0, 86400], got 86401");
  EXPECT_EQ(MustLoad("physics: {rate_Hz: 100000, output_rate_Hz: 50}\n").physics.rate_hz, 1e5);
  EXPECT_EQ(OnlyError("physics:\n  rate_Hz: 100001\n"),
            "case.yaml:2:12: physics.rate_Hz: must be in (0, 100000], got 100001");
}

TEST(ScenarioLimitsTest, BoxHullSizeAndPanelCountHaveUpperBounds) {
  EXPECT_EQ(MustLoad("hull:\n  box: {length_m: 1000, beam_m: 16, depth_m: 5}\n").hull.length_m, 1000.0);
  EXPECT_EQ(OnlyError("hull:\n  box: {length_m: 1000.5}\n"),
            "case.yaml:2:19: hull.box.length_m: must be in (0, 1000], got 1000.5");
  // 40 x 16 x 5 m at 0.1 m: 400, 160 and 50 panels a side, 4 (64000 + 8000 + 20000) = 368000
  EXPECT_EQ(MustLoad("hull:\n  panel_size_m: 0.1\n").hull.panel_size_m, 0.1);
  // at 0.05 m: 800, 320, 100: 4 (256000 + 32000 + 80000) = 1472000
  EXPECT_EQ(OnlyError("hull:\n  panel_size_m: 0.05\n"),
            "case.yaml:2:17: hull.panel_size_m: makes 1472000 triangles of the box hull (at most "
            "1000000); give a larger hull.panel_size_m, got 0.05 m on a 40 x 16 x 5 m box");
  // a big box at the default 2 m panels: reported at the box
  EXPECT_TRUE(Contains(OnlyError("hull:\n  box: {length_m: 1000, beam_m: 1000, depth_m: 1000}\n"),
                       "case.yaml:2:8: hull.box: makes 3000000 triangles of the box hull"));
  // a mesh hull is refined from its file, to the same bound (tests/scenario/scenario_keys_hull_mesh_test.cc)
  EXPECT_TRUE(ErrorsOf("hull:\n  mesh: no.obj\n  mass_kg: 1e6\n  panel_size_m: 0.001\n").size() == 1);
}

TEST(ScenarioLimitsTest, DriveElectricalStepsHaveAnUpperBound) {
  // 1e6 Hz x 10 sub-steps = 1e7 a second: the limit; a speed loop of 1e6 / 500 Hz
  const Scenario s = MustLoad(
      "drive:\n  current_loop: {rate_Hz: 1000000, substeps_per_period: 10}\n"
      "  speed_loop: {rate_Hz: 2000}\n");
  EXPECT_EQ(s.drive.current_loop.rate_Hz, 1e6);
  EXPECT_EQ(OnlyError("drive:\n  current_loop:\n    rate_Hz: 1000001\n"),
            "case.yaml:3:14: drive.current_loop.rate_Hz: must be in (0, 1000000], got 1000001");
  EXPECT_EQ(OnlyError("drive:\n  current_loop: {rate_Hz: 1000000, substeps_per_period: 11}\n"
                      "  speed_loop: {rate_Hz: 2000}\n"),
            "case.yaml:2:57: drive.current_loop.substeps_per_period: makes 11000000 electrical "
            "steps per simulated second (rate_Hz x substeps_per_period, at most 10000000), got 11");
}

TEST(ScenarioLimitsTest, PsoBudgetHasAnUpperBound) {
  // 10000 x (99 + 1) = 1e6 evaluations: the limit
  EXPECT_EQ(MustLoad("control:\n  pso: {swarm_size: 10000, iterations: 99}\n").control.controller.pso.iterations, 99);
  EXPECT_EQ(OnlyError("control:\n  pso: {swarm_size: 10000, iterations: 100}\n"),
            "case.yaml:2:40: control.pso.iterations: makes 1010000 cost evaluations per control "
            "period (swarm_size x (iterations + 1), at most 1000000), got 100");
  EXPECT_EQ(OnlyError("control:\n  pso: {swarm_size: 10000}\n  pso_x: 1\n").substr(0, 30),
            "case.yaml:3:3: control.pso_x: ");
  EXPECT_EQ(OnlyError("control:\n  pso: {iterations: 100000}\n"),
            "case.yaml:2:21: control.pso.iterations: makes 3000030 cost evaluations per control "
            "period (swarm_size x (iterations + 1), at most 1000000), got 100000");
}

}  // namespace
}  // namespace heavesim
