// The heavesim command as a user runs it: exit codes, messages, files, determinism.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace {

using heavesim::testing::CommandResult;
using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return heavesim::testing::TempDir("cli_" + name); }

TEST(CliTest, ValidateAcceptsEveryShippedCase) {
  for (int i = 1; i <= 8; ++i) {
    const auto r = Heavesim("validate " + Scenario("scenarios/paper/case" + std::to_string(i) + ".yaml"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
}

TEST(CliTest, ValidateReportsFileLineColumnKey) {
  const fs::path dir = TempDir("bad");
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "duration_s: 10\nrope:\n  length_m: -5\n  lenght_m: 3\n";
  const auto r = Heavesim("validate " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  // the value node of length_m is at line 3, column 13
  EXPECT_NE(r.output.find(bad.string() + ":3:13: rope.length_m: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":4:3: rope.lenght_m: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("length_m"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CliTest, ValidateWarnsWhenTheDriveCannotFollowTheSea) {
  // Case 1 needs 2 m/s of rope against Formula 37's 1 m/s (scenarios/README.md, Sizing
  // the drive): a warning on stderr, still exit 0; a gentle sea gives none
  const auto r = Heavesim("validate " + Scenario("scenarios/paper/case1.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: the drive cannot follow the sea"), std::string::npos) << r.output;
  const auto calm = Heavesim("validate " + Scenario("scenarios/paper/case1.yaml") + " --set sea.amplitude_m=0.3");
  EXPECT_EQ(calm.exit_code, 0) << calm.output;
  EXPECT_EQ(calm.output.find("warning"), std::string::npos) << calm.output;
}

TEST(CliTest, ValidateRejectsADriveThatCannotHoldThePayload) {
  // 10 t on the default drive needs 262 A of its 50 A; passive, the same file is fine
  const fs::path dir = TempDir("heavy");
  const fs::path heavy = dir / "heavy.yaml";
  std::ofstream(heavy) << "control:\n  controller: pi\npayload:\n  mass_kg: 10000\n";
  const auto r = Heavesim("validate " + heavy.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(heavy.string() + ":4:12: payload.mass_kg: the drive cannot hold the payload"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Heavesim("validate " + heavy.string() + " --set control.controller=none").exit_code, 0);
  // a larger drive holds it: the error names the limit the scenario gives
  const auto big = Heavesim("validate " + heavy.string() + " --set drive.inverter.current_limit_A=300");
  EXPECT_EQ(big.exit_code, 0) << big.output;
  fs::remove_all(dir);
}

TEST(CliTest, SizePrintsTheNeedsAndTheMargins) {
  const auto r = Heavesim("size " + Scenario("scenarios/paper/case1.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"rope speed", "rope acceleration", "motor current", "motor torque", "voltage |u_dq|",
                           "electrical power", "sized by the rule (every margin >= 1.2): yes"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  EXPECT_EQ(Heavesim("size /nonexistent.yaml").exit_code, 2);
}

TEST(CliTest, BadScenarioWritesNoOutput) {
  const fs::path dir = TempDir("noout");
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "duration_s: -1\n";
  const auto r = Heavesim("run " + bad.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(CliTest, RunWritesTimeseriesAndSummary) {
  const fs::path dir = TempDir("run");
  const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=4 --out " +
                          (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = ReadFile(dir / "out" / "timeseries.csv");
  EXPECT_EQ(csv.rfind("time_s,hull_x_m", 0), 0u);
  // 4 s at 50 Hz plus the row at t = 0, plus the header
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4 * 50 + 2);
  const auto summary = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["steps"], 4000);
  EXPECT_GT(summary["timing"]["real_time_factor"].get<double>(), 0.0);
  EXPECT_EQ(summary["scenario"]["content_hash"].get<std::string>().size(), 16u);
  fs::remove_all(dir);
}

TEST(CliTest, RunRendersWhileItSimulates) {
  // `run --render` draws through the render module as the run goes: the run's files and the
  // video are both written
  const fs::path dir = TempDir("live_render");
  const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=1 --out " +
                          (dir / "run").string() + " --render " + (dir / "live.mp4").string() +
                          " --size 320x180 --preset ultrafast");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
  ASSERT_TRUE(fs::exists(dir / "live.mp4"));
  EXPECT_GT(fs::file_size(dir / "live.mp4"), 1000u);
  fs::remove_all(dir);
}

TEST(CliTest, TheSlowLibrariesAreLoadedOnlyWhereTheyAreUsed) {
  // OSMesa and FFmpeg (about 115 libraries) are mapped only by the commands that draw, HDF5
  // and assimp only when a scenario names a BEMIO or mesh file; the dynamic loader's own
  // trace (LD_DEBUG=files) names every library a process opens
  const fs::path dir = TempDir("lazy_modules");
  const auto validate = Heavesim("validate " + Scenario("scenarios/paper/case1.yaml"), "LD_DEBUG=files");
  ASSERT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("libBullet"), std::string::npos) << "the trace should name every library";
  for (const char* lib : {"libOSMesa", "libavcodec", "libhdf5", "libassimp", "heavesim-import.so"})
    EXPECT_EQ(validate.output.find(lib), std::string::npos) << lib;
  const auto mesh = Heavesim("validate " + Scenario("scenarios/mesh/raked_barge.yaml"), "LD_DEBUG=files");
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  EXPECT_NE(mesh.output.find("heavesim-import.so"), std::string::npos);
  EXPECT_NE(mesh.output.find("libassimp"), std::string::npos);
  EXPECT_EQ(mesh.output.find("libOSMesa"), std::string::npos);
  ASSERT_EQ(Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=0.2 --out " +
                     (dir / "run").string())
                .exit_code,
            0);
  const auto render = Heavesim("render " + (dir / "run").string() + " --size 320x180 --frames " +
                                   (dir / "frames").string(),
                               "LD_DEBUG=files");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  EXPECT_NE(render.output.find("heavesim-render.so"), std::string::npos);
  EXPECT_NE(render.output.find("libOSMesa"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CliTest, RenderTakesTheEncodersPresetAndQuality) {
  // the same frames at two libx264 settings: both files are written, and CRF 40 (coarser)
  // makes the smaller one; an unknown preset is refused before anything is written
  const fs::path dir = TempDir("render");
  ASSERT_EQ(Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=2 --out " +
                     (dir / "run").string())
                .exit_code,
            0);
  const std::string base = "render " + (dir / "run").string() + " --size 320x180 --preset ultrafast --out ";
  const auto fine = Heavesim(base + (dir / "fine.mp4").string() + " --crf 10");
  const auto coarse = Heavesim(base + (dir / "coarse.mp4").string() + " --crf 40");
  ASSERT_EQ(fine.exit_code, 0) << fine.output;
  ASSERT_EQ(coarse.exit_code, 0) << coarse.output;
  EXPECT_GT(fs::file_size(dir / "fine.mp4"), fs::file_size(dir / "coarse.mp4"));
  const auto bad = Heavesim("render " + (dir / "run").string() + " --preset warp --out " + (dir / "bad.mp4").string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--preset"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "bad.mp4"));
  fs::remove_all(dir);
}

TEST(CliTest, TwoRunsGiveIdenticalBytes) {
  const fs::path dir = TempDir("det");
  const std::string base = "run " + Scenario("scenarios/paper/case2.yaml") + " --set duration_s=5 --out ";
  ASSERT_EQ(Heavesim(base + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(Heavesim(base + (dir / "b").string()).exit_code, 0);
  EXPECT_EQ(ReadFile(dir / "a" / "timeseries.csv"), ReadFile(dir / "b" / "timeseries.csv"));
  // summary.json differs only in its wall-clock block
  auto a = nlohmann::json::parse(ReadFile(dir / "a" / "summary.json"));
  auto b = nlohmann::json::parse(ReadFile(dir / "b" / "summary.json"));
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a.dump(), b.dump());
  fs::remove_all(dir);
}

TEST(CliTest, SetOverridesAreValidated) {
  const auto r = Heavesim("validate " + Scenario("scenarios/paper/case1.yaml") + " --set rope.length_m=abc");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--set:1:15: rope.length_m: "), std::string::npos) << r.output;
}

TEST(CliTest, ForcesWritesCaptiveTest) {
  const fs::path dir = TempDir("forces");
  // 0.5 m waves: Case 1's 2.46 m trough is deeper than the 2 m draft, so a hull held
  // still would lift its bottom out of the water there and leave the linear regime; the
  // ratio model, so that the force is Froude-Krylov alone (no diffraction from a database)
  const auto r = Heavesim("forces " + Scenario("scenarios/paper/case1.yaml") + " --set sea.amplitude_m=0.5 --set hull.database=none --out " +
                          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  // the captive heave force against the exact linear closed form of a box bottom, 1 %
  EXPECT_NEAR(summary["heave_amplitude_ratio"].get<double>(), 1.0, 0.01);
  EXPECT_TRUE(fs::exists(dir / "forces.csv"));
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(CliTest, PlotOfARealRunDrawsEveryFigureItsSummaryAllows) {
  // the plot reads the limits from the summary a real run writes (not a hand-made one)
  const fs::path dir = TempDir("plot_real");
  ASSERT_EQ(Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=3 --out " +
                     (dir / "run").string())
                .exit_code,
            0);
  const auto r = Heavesim("plot " + (dir / "run").string() + " --out " + (dir / "plots").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "plots" / "drive_limits.png")) << r.output;
  EXPECT_EQ(r.output.find("skipped drive_limits"), std::string::npos) << r.output;
}

}  // namespace

// One fault policy: every command that simulates reports a numerical fault as `run` does
// (exit 3, the files written so far complete, summary.json failed with the reason and the
// time), and a rope past its minimum breaking load parts (exit 4, status rope_parted).
namespace {

// a 1e9 N rope at a 100 Hz step: omega dt = 2, the explicit rope spring diverges
const std::string kBlowUp = " --set rope.axial_stiffness_N=1e9 --set physics.rate_Hz=100 --set duration_s=20";

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(ReadFile(dir / "summary.json")); }

void ExpectFailedSummary(const fs::path& dir, const std::string& what) {
  const nlohmann::json s = Summary(dir);
  EXPECT_EQ(s["status"], "failed") << what;
  const std::string reason = s.value("reason", "");
  EXPECT_NE(reason.find(" at t = "), std::string::npos) << what << ": " << reason;
  ASSERT_TRUE(s.contains("stopped_at_s")) << what;
  EXPECT_GT(s["stopped_at_s"].get<double>(), 0.0) << what;
  EXPECT_LT(s["stopped_at_s"].get<double>(), 20.0) << what;
  // nothing half-written is left behind
  for (const auto& f : fs::directory_iterator(dir)) EXPECT_NE(f.path().extension(), ".partial") << f.path();
}

TEST(CliFaultPolicy, RunForcesAndPendulumStopWithExit3AndSayWhy) {
  for (const std::string command : {"run", "forces", "pendulum"}) {
    const fs::path dir = TempDir("fault_" + command);
    const auto r = Heavesim(command + " " + Scenario("scenarios/paper/case1.yaml") + kBlowUp +
                            " --set control.controller=none --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 3) << command << ": " << r.output;
    ExpectFailedSummary(dir / "out", command);
    if (command == "forces") {
      // no amplitude of a part of the fit window
      const nlohmann::json s = Summary(dir / "out");
      EXPECT_TRUE(s["amplitudes"].is_null() || s["amplitudes"].empty()) << s.dump();
      EXPECT_FALSE(s.contains("heave_amplitude_ratio"));
      EXPECT_TRUE(fs::exists(dir / "out" / "forces.csv"));
      EXPECT_NE(r.output.find("FAILED"), std::string::npos) << r.output;
    }
    fs::remove_all(dir);
  }
}

TEST(CliFaultPolicy, SizeAndValidateStopWhenThePassiveRunFaults) {
  for (const std::string command : {"size", "validate"}) {
    const auto r = Heavesim(command + " " + Scenario("scenarios/paper/case1.yaml") + kBlowUp);
    EXPECT_EQ(r.exit_code, 3) << command << ": " << r.output;
    EXPECT_NE(r.output.find("the passive run that sizing reads stopped: "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("ok ("), std::string::npos) << r.output;
  }
}

TEST(CliFaultPolicy, CompareMarksAFailedCellWithItsFaultAndTime) {
  const fs::path dir = TempDir("fault_compare");
  std::ofstream(dir / "blowup.yaml") << "extends: " << Scenario("scenarios/paper/case1.yaml")
                                     << "\nrope: {axial_stiffness_N: 1e9}\nphysics: {rate_Hz: 100}\nduration_s: 20\n";
  std::ofstream(dir / "short.yaml") << "extends: " << Scenario("scenarios/paper/case1.yaml") << "\nduration_s: 3\n";
  const auto r = Heavesim("compare " + (dir / "blowup.yaml").string() + " " + (dir / "short.yaml").string() +
                          " --controllers pi --jobs 2 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const nlohmann::json table = nlohmann::json::parse(ReadFile(dir / "out" / "table.json"));
  ASSERT_EQ(table.size(), 2u);
  // the blow-up: no CE of the seconds before it, its reason and time instead
  EXPECT_EQ(table[0]["status"], "failed");
  EXPECT_FALSE(table[0].contains("ce_percent")) << table[0].dump();
  EXPECT_TRUE(table[0].contains("stopped_at_s"));
  EXPECT_NE(table[0]["reason"].get<std::string>().find(" at t = "), std::string::npos) << table[0].dump();
  EXPECT_EQ(table[1]["status"], "ok");
  EXPECT_TRUE(table[1].contains("ce_percent"));
  const std::string md = ReadFile(dir / "out" / "table.md");
  const auto blowup_row = md.find("| blowup |");
  ASSERT_NE(blowup_row, std::string::npos) << md;
  const std::string row = md.substr(blowup_row, md.find('\n', blowup_row) - blowup_row);
  EXPECT_NE(row.find("FAILED at "), std::string::npos) << row;
  EXPECT_EQ(row.find("**"), std::string::npos) << row;  // no CE of a failed run
  EXPECT_NE(md.find("| short | **"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(CliFaultPolicy, ARopePastItsBreakingLoadPartsWithStatusTimeAndTension) {
  const fs::path dir = TempDir("rope_parted");
  // 1 t hangs on 9.81 kN of the 16 mm wire; Case 1's first waves add more than 2 % of it
  const std::string wire = " --set rope.axial_stiffness_N=1.2e7 --set control.controller=none --set duration_s=20";
  const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + wire + " --set rope.mbl_N=1.0e4 --out " +
                          (dir / "run").string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("ROPE PARTED"), std::string::npos) << r.output;
  const nlohmann::json s = Summary(dir / "run");
  EXPECT_EQ(s["status"], "rope_parted");
  ASSERT_TRUE(s.contains("rope_parted")) << s.dump();
  EXPECT_GT(s["rope_parted"]["tension_N"].get<double>(), 1.0e4);
  EXPECT_EQ(s["rope_parted"]["mbl_N"].get<double>(), 1.0e4);
  const double t = s["rope_parted"]["time_s"].get<double>();
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 20.0);
  EXPECT_NEAR(s["simulated_s"].get<double>(), t, 1e-9);  // the run stops there
  // the same rope without a breaking load runs to its end
  EXPECT_EQ(Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + wire + " --out " + (dir / "whole").string())
                .exit_code,
            0);
  // a breaking load on the inextensible rope is refused at its key: its snap has no force
  const auto rigid = Heavesim("validate " + Scenario("scenarios/paper/case1.yaml") + " --set rope.mbl_N=1.0e4");
  EXPECT_EQ(rigid.exit_code, 2) << rigid.output;
  EXPECT_NE(rigid.output.find("rope.mbl_N: a breaking load needs an elastic rope"), std::string::npos) << rigid.output;
  // compare: the cell says where the rope parted, and the command exits 4
  std::ofstream(dir / "weak.yaml") << "extends: " << Scenario("scenarios/paper/case1.yaml")
                                   << "\nrope: {axial_stiffness_N: 1.2e7, mbl_N: 1.0e4}\nduration_s: 20\n";
  const auto c = Heavesim("compare " + (dir / "weak.yaml").string() + " --controllers pi --out " +
                          (dir / "cmp").string());
  EXPECT_EQ(c.exit_code, 4) << c.output;
  const std::string md = ReadFile(dir / "cmp" / "table.md");
  EXPECT_NE(md.find("| weak | rope parted at "), std::string::npos) << md;
  const nlohmann::json table = nlohmann::json::parse(ReadFile(dir / "cmp" / "table.json"));
  EXPECT_EQ(table[0]["status"], "rope_parted");
  EXPECT_FALSE(table[0].contains("ce_percent"));
  fs::remove_all(dir);
}

}  // namespace
