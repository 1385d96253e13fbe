// Checkpoint and resume as a user runs them: a run stopped and resumed is the run that
// was not stopped, byte for byte; a checkpoint that is not this run's is refused with
// exit 2 and a message, never a crash or a silently different run.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>
#include <vector>

#include "plugin/plugin_host.h"
#include "sim/checkpoint_file.h"

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace {

using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
using heavesim::testing::TempDir;
namespace fs = std::filesystem;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

nlohmann::json SummaryWithoutTiming(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  j.erase("timing");
  return j;
}

// a straight run and a checkpointed-and-resumed one of a driven scenario
struct Pair {
  fs::path dir, straight, first, resumed, checkpoint;
};

Pair RunBothWays(const std::string& name, const std::string& scenario, const std::string& sets, double half_s) {
  Pair p;
  p.dir = TempDir("checkpoint_" + name);
  p.straight = p.dir / "straight";
  p.first = p.dir / "first";
  p.resumed = p.dir / "resumed";
  p.checkpoint = p.dir / "half.ckpt";
  const std::string half = std::to_string(half_s), full = std::to_string(2 * half_s);
  auto r = Heavesim("run " + scenario + sets + " --set duration_s=" + full + " --out " + p.straight.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = Heavesim("run " + scenario + sets + " --set duration_s=" + half + " --checkpoint-at " + half + " --checkpoint " +
               p.checkpoint.string() + " --out " + p.first.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = Heavesim("run " + scenario + sets + " --set duration_s=" + full + " --resume " + p.checkpoint.string() +
               " --out " + p.resumed.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return p;
}

void ExpectSecondHalfIdentical(const Pair& p) {
  const auto straight = Lines(ReadFile(p.straight / "timeseries.csv"));
  const auto resumed = Lines(ReadFile(p.resumed / "timeseries.csv"));
  ASSERT_GT(resumed.size(), 10u);
  ASSERT_EQ(straight.front(), resumed.front());  // the same columns
  // the resumed file holds the rows after the checkpoint: the straight run's last ones
  const std::size_t offset = straight.size() - resumed.size();
  for (std::size_t i = 1; i < resumed.size(); ++i) ASSERT_EQ(resumed[i], straight[offset + i]) << "row " << i;
  // and the summary of the whole run is the straight run's (wall-clock figures aside)
  EXPECT_EQ(SummaryWithoutTiming(p.resumed), SummaryWithoutTiming(p.straight));
}

TEST(CheckpointTest, ResumedCase1IsByteIdenticalToTheStraightRun) {
  // the test: 60 s straight against 30 s checkpointed and resumed to 60 s (MPTP,
  // oracle preview, elastic rope, drive)
  const Pair p = RunBothWays("case1", Scenario("scenarios/paper/case1.yaml"), "", 30.0);
  ExpectSecondHalfIdentical(p);
}

TEST(CheckpointTest, TheSameRunSavesTheSameBytes) {
  // no wall-clock figure and no padding byte in the state: the same run, the same file
  const fs::path dir = TempDir("checkpoint_bytes");
  for (const std::string controller : {"pi", "adrc", "mptp", "pso-mptp", "mpc"}) {
    for (const char* name : {"a", "b"}) {
      const fs::path out = dir / (controller + name);
      const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=3 --set " +
                              "control.controller=" + controller + " --checkpoint-at 3 --checkpoint " +
                              out.string() + ".ckpt --out " + out.string());
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const std::string a = ReadFile(dir / (controller + "a.ckpt")), b = ReadFile(dir / (controller + "b.ckpt"));
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << controller << ": two runs of one scenario saved different checkpoint bytes";
  }
}

TEST(CheckpointTest, EveryControllerAndTheCausalPredictorResumeExactly) {
  // PSO-MPTP carries a random stream, ADRC an observer, PI an integrator, the AR
  // predictor its RLS fit, the combined one both parts and its scores, Case 4 noisy
  // sensors: all must come back bit for bit
  for (const char* c : {"pi", "adrc", "pso-mptp"}) {
    const Pair p = RunBothWays(std::string("case4_") + c, Scenario("scenarios/paper/case4.yaml"),
                               std::string(" --set control.controller=") + c + " --set predict.mode=ar", 4.0);
    ExpectSecondHalfIdentical(p);
  }
  // the combined predictor: both parts, its ring of previews, its scores and its fade
  const Pair p = RunBothWays("case4_mpc_combined", Scenario("scenarios/paper-faithful/case4.yaml"),
                             " --set control.controller=mpc --set predict.mode=combined", 4.0);
  ExpectSecondHalfIdentical(p);
}

TEST(CheckpointTest, UserPluginWithSaveStateResumes) {
  const std::string plugin = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/libideal_winch.so";
  const Pair p = RunBothWays("ideal", Scenario("scenarios/paper/case2.yaml"),
                             " --set control.controller=none --set control.plugin=" + plugin, 3.0);
  ExpectSecondHalfIdentical(p);
}

// Case 1 for 2 s with a checkpoint at 1 s: DIR/c.ckpt
fs::path WriteCase1Checkpoint(const fs::path& dir) {
  const fs::path ckpt = dir / "c.ckpt";
  const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=2 --checkpoint-at 1 " +
                          "--checkpoint " + ckpt.string() + " --out " + (dir / "a").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return ckpt;
}

TEST(CheckpointTest, ChangedScenarioIsRefused) {
  const fs::path dir = TempDir("checkpoint_changed");
  const fs::path ckpt = WriteCase1Checkpoint(dir);
  const std::string s = Scenario("scenarios/paper/case1.yaml");
  const auto r = Heavesim("run " + s + " --set duration_s=4 --set sea.heading_deg=50 --resume " + ckpt.string() +
                          " --out " + (dir / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenario differs from the checkpoint's"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b"));  // nothing half written
  // without a scenario file the checkpoint's own scenario runs (to its own duration)
  const auto own = Heavesim("run --resume " + ckpt.string() + " --out " + (dir / "c").string());
  EXPECT_EQ(own.exit_code, 0) << own.output;
}

TEST(CheckpointTest, DamagedOrForeignFilesAreRefusedWithExitTwo) {
  const fs::path dir = TempDir("checkpoint_damaged");
  const fs::path ckpt = WriteCase1Checkpoint(dir);
  const std::string s = Scenario("scenarios/paper/case1.yaml");
  const std::string good = ReadFile(ckpt);
  auto write = [&](const std::string& name, const std::string& bytes) {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  std::string other_version = good;
  // the u32 format version after the 20-byte magic: the next one
  const auto next_version = heavesim::kCheckpointFormatVersion + 1;
  other_version[20] = static_cast<char>(next_version);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("truncated.ckpt", good.substr(0, good.size() / 2)), "truncated or corrupted"},
      {write("flipped.ckpt", flipped), "truncated or corrupted"},
      {write("version.ckpt", other_version), "format version " + std::to_string(next_version)},
      {write("empty.ckpt", ""), "not a HeaveSim checkpoint"},
      {write("text.ckpt", "duration_s: 5\n"), "not a HeaveSim checkpoint"},
      {(dir / "missing.ckpt").string(), "cannot open"},
      // the right checksum over a body that does not parse
      {write("malformed.ckpt", [&] {
         heavesim::Checkpoint c;
         c.scenario_hash = "x";
         c.plugin_path = "/tmp/p.so";  // a library without its hash
         return heavesim::CheckpointFileBytes(c);
       }()), "checkpoint is malformed"},
  };
  for (const auto& [path, message] : cases) {
    const auto r = Heavesim("run " + s + " --set duration_s=4 --resume " + path + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << path << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << path;
  }
}

TEST(CheckpointTest, WhatIsNotARegularFileOfBoundedSizeIsRefusedUnread) {
  // the issue's: --resume /dev/zero read without bound, --resume DIR exited 1
  const fs::path dir = TempDir("checkpoint_kinds");
  const fs::path fifo = dir / "fifo", big = dir / "big.ckpt";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);  // opening it would wait for a writer
  std::ofstream(big, std::ios::binary) << "HEAVESIM-CHECKPOINT\n";
  fs::resize_file(big, std::uintmax_t{300} << 20);  // sparse: 300 MiB of zeros
  const std::string s = Scenario("scenarios/paper/case1.yaml");
  for (const auto& [path, message] : std::vector<std::pair<std::string, std::string>>{
           {"/dev/zero", "is not a regular file"},
           {fifo.string(), "is not a regular file"},
           {dir.string(), "is a folder"},
           {big.string(), "is 314572800 bytes, more than a checkpoint's limit of 268435456 bytes"}}) {
    const auto r = Heavesim("run " + s + " --resume " + path + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.output;
    EXPECT_NE(r.output.find(path + ": " + message), std::string::npos) << path << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << path;
  }
}

TEST(CheckpointTest, ACheckpointIsCheckedBeforeThePluginItNamesIsLoaded) {
  // tests/plugin/bad_table_plugin.c creates HEAVESIM_PLUGIN_MARKER when it is loaded
  const fs::path dir = TempDir("checkpoint_plugin_hash");
  const std::string built = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS);
  const fs::path plugin = dir / "plugin.so", marker = dir / "loaded";
  const std::string env = "HEAVESIM_PLUGIN_MARKER=" + marker.string();
  auto checkpoint_with = [&](const std::string& library, const std::string& name) {
    fs::copy_file(library, plugin, fs::copy_options::overwrite_existing);
    const fs::path ckpt = dir / (name + ".ckpt");
    const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") +
                            " --set duration_s=2 --set control.controller=none --set control.plugin=" + plugin.string() +
                            " --checkpoint-at 1 --checkpoint " + ckpt.string() + " --out " + (dir / name).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ckpt;
  };
  auto resume = [&](const fs::path& ckpt, const std::string& name) {
    fs::remove(marker);
    return Heavesim("run --resume " + ckpt.string() + " --out " + (dir / name).string(), env);
  };
  // the oracle: a good checkpoint of the marker plugin resumes, and loads it
  const fs::path own = checkpoint_with(built + "/tests/libbad_table_plugin.so", "own");
  auto r = resume(own, "own_resumed");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(marker));
  // one flipped byte: refused on its checksum, the plugin never loaded
  std::string bytes = ReadFile(own);
  bytes[bytes.size() / 3] ^= 0x20;
  const fs::path flipped = dir / "flipped.ckpt";
  std::ofstream(flipped, std::ios::binary) << bytes;
  r = resume(flipped, "flipped_resumed");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checksum mismatch"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_FALSE(fs::exists(dir / "flipped_resumed"));
  // written with another library at the same path: refused naming both hashes, unloaded
  const std::string ideal = built + "/libideal_winch.so";
  const fs::path other = checkpoint_with(ideal, "other");
  fs::copy_file(built + "/tests/libbad_table_plugin.so", plugin, fs::copy_options::overwrite_existing);
  r = resume(other, "other_resumed");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(heavesim::PluginLibraryHash(ideal)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(heavesim::PluginLibraryHash(plugin.string())), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_FALSE(fs::exists(dir / "other_resumed"));
}

TEST(CheckpointTest, PluginWithoutSaveStateCannotBeCheckpointed) {
  const fs::path dir = TempDir("checkpoint_v1");
  const std::string plugin = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/tests/libreckless_v1_plugin.so";
  // the plugin's speed jumps need an elastic rope: on a rigid one a jump of winch speed
  // is an impulse, and the tension check stops the run
  const std::string run = "run " + Scenario("scenarios/paper/case1.yaml") +
                          " --set duration_s=2 --set rope.axial_stiffness_N=1.2e7 --set control.controller=none "
                          "--set control.plugin=" + plugin;
  // it runs ...
  EXPECT_EQ(Heavesim(run + " --out " + (dir / "plain").string()).exit_code, 0);
  // ... but asking for a checkpoint is a clear exit 2, before anything is written
  const auto r = Heavesim(run + " --checkpoint-at 1 --checkpoint " + (dir / "c.ckpt").string() + " --out " +
                          (dir / "ck").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot be checkpointed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "ck"));
  EXPECT_FALSE(fs::exists(dir / "c.ckpt"));
}

TEST(HostMeasuresLimitsTest, PluginThatPublishesNothingStillHasItsViolationsCounted) {
  // the plugin jumps to 3 m/s of pay-out for 0.5 s and reports no telemetry at all;
  // oracle: 50 control periods at 3 m/s > 1 m/s, and two jumps of 3 m/s > 0.5 m/s
  const fs::path dir = TempDir("host_limits");
  const std::string plugin = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/tests/libreckless_v1_plugin.so";
  const auto r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") +
                          " --set duration_s=3 --set rope.axial_stiffness_N=1.2e7 --set control.controller=none "
                          "--set control.plugin=" + plugin +
                          " --out " + (dir / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(dir / "run" / "summary.json"));
  const auto& limits = j["compensation"]["limits"];
  EXPECT_EQ(limits["W_violations"].get<long>(), 50);
  EXPECT_EQ(limits["dW_violations"].get<long>(), 2);
  EXPECT_NEAR(limits["W_peak_mps"].get<double>(), 3.0, 1e-9);
  EXPECT_FALSE(j["compensation"]["drive"].contains("W_reported_violations"));  // it reported nothing
}

}  // namespace
