// `heavesim compare --seeds` as a user runs it: a row per seed in each cell's per-seed
// detail and their mean, the same bytes on one or two workers, a bad range refused; and
// compare without --seeds keeps its CE table with the effort table after it.
// Oracle: the per-seed rows' own CEs (their mean and t interval computed here).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace {

using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
namespace fs = std::filesystem;

fs::path WriteShort(const fs::path& dir) {
  const fs::path p = dir / "short.yaml";
  std::ofstream(p) << "extends: " << Scenario("scenarios/irregular/jonswap_hs2.yaml") << "\nduration_s: 2\n";
  return p;
}

TEST(CompareSeedsCli, ThreeSeedsGiveThreeRowsPerCellAndTheirMean) {
  const fs::path dir = heavesim::testing::TempDir("compare_seeds");
  const fs::path s = WriteShort(dir);
  const auto r = Heavesim("compare " + s.string() + " --controllers pi,mptp --seeds 3 --jobs 2 --out " +
                          (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json cells = nlohmann::json::parse(ReadFile(dir / "out" / "table.json"));
  ASSERT_EQ(cells.size(), 2u);
  for (const auto& cell : cells) {
    ASSERT_EQ(cell["per_seed"].size(), 3u) << cell.dump();
    EXPECT_EQ(cell["n_ok"], 3);
    EXPECT_EQ(cell["n_failed"], 0);
    double sum = 0, sq = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(cell["per_seed"][k]["seed"], k + 1);
      EXPECT_TRUE(fs::exists(dir / "out" / "short" / cell["controller"].get<std::string>() /
                             ("seed-" + std::to_string(k + 1)) / "summary.json"));
      sum += cell["per_seed"][k]["ce_percent"].get<double>();
    }
    const double mean = sum / 3;
    for (int k = 0; k < 3; ++k) sq += std::pow(cell["per_seed"][k]["ce_percent"].get<double>() - mean, 2);
    EXPECT_NEAR(cell["ce_mean_percent"].get<double>(), mean, 1e-9);
    // t_{0.975,2} = 4.303 (the printed table)
    EXPECT_NEAR(cell["ce_ci95_half_width_percent"].get<double>(), 4.3027 * std::sqrt(sq / 2) / std::sqrt(3.0), 1e-3);
    // the seeds draw different seas: the CEs differ
    EXPECT_GT(sq, 0.0);
    for (const char* k : {"rms_current_A", "peak_current_A", "peak_power_kW", "rms_dW_dt_mps2", "energy_per_min_kJ"})
      EXPECT_GT(cell["effort"][k].get<double>(), 0.0) << k;
  }
  const std::string md = ReadFile(dir / "out" / "table.md");
  EXPECT_NE(md.find("over seeds 1..3"), std::string::npos) << md;
  // the same bytes on one worker
  const auto one = Heavesim("compare " + s.string() + " --controllers pi,mptp --seeds 3 --jobs 1 --out " +
                            (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_EQ(ReadFile(dir / "one" / "table.json"), ReadFile(dir / "out" / "table.json"));
  EXPECT_EQ(ReadFile(dir / "one" / "table.md"), md);
  EXPECT_NE(md.find("| short | pi | **"), std::string::npos) << md;
  EXPECT_NE(md.find(" | 3 / 0 | "), std::string::npos) << md;
}

TEST(CompareSeedsCli, ABadRangeIsExitTwo) {
  const fs::path dir = heavesim::testing::TempDir("compare_seeds_bad");
  const fs::path s = WriteShort(dir);
  for (const char* bad : {"0", "4..1", "x"}) {
    const auto r = Heavesim("compare " + s.string() + " --controllers pi --seeds " + bad + " --out " +
                            (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--seeds: "), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "table.json"));
  }
}

TEST(CompareSeedsCli, WithoutSeedsTheEffortFollowsTheCeTable) {
  const fs::path dir = heavesim::testing::TempDir("compare_effort");
  const fs::path s = WriteShort(dir);
  const auto r = Heavesim("compare " + s.string() + " --controllers pi --jobs 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json table = nlohmann::json::parse(ReadFile(dir / "out" / "table.json"));
  ASSERT_EQ(table.size(), 1u);
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(dir / "out" / "short" / "pi" / "summary.json"));
  const auto& drive = summary["compensation"]["drive"];
  EXPECT_EQ(table[0]["rms_current_A"], drive["rms_current_A"]);
  EXPECT_EQ(table[0]["energy_per_min_kJ"], drive["energy_per_min_kJ"]);
  EXPECT_EQ(table[0]["rms_dW_dt_mps2"], summary["compensation"]["limits"]["rms_dW_dt_mps2"]);
  // rms current at most the peak; energy per minute is the bus's drawn energy over the run
  EXPECT_LE(drive["rms_current_A"].get<double>(), drive["peak_current_A"].get<double>() + 1e-12);
  const double drawn_J = drive["electrical_energy_J"].get<double>() + drive["regenerated_energy_J"].get<double>();
  EXPECT_NEAR(drive["energy_per_min_kJ"].get<double>(), 1e-3 * drawn_J * 60.0 / 2.0, 1e-6);
  const std::string md = ReadFile(dir / "out" / "table.md");
  const auto ce_row = md.find("| short | **");
  const auto effort = md.find("## Effort");
  ASSERT_NE(ce_row, std::string::npos) << md;
  ASSERT_NE(effort, std::string::npos) << md;
  EXPECT_LT(ce_row, effort);
  EXPECT_NE(md.find("| short | pi | ", effort), std::string::npos) << md;
}

}  // namespace
