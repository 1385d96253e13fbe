// compare --seeds' cells from synthetic runs: the mean and interval of the seeds that ran
// to their end, a failed seed counted and never averaged in, and a claimed win only where
// the intervals do not overlap. Oracle: the means and t intervals written out here.
#include "sim/compare_seeds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace heavesim {
namespace {

SeedRun Ok(const std::string& controller, std::uint64_t seed, double ce, double rms_current = 10.0,
           double peak_current = 20.0) {
  nlohmann::ordered_json row;
  row["scenario"] = "s";
  row["controller"] = controller;
  row["status"] = "ok";
  row["ce_percent"] = ce;
  row["W_violations"] = 0;
  row["dW_violations"] = 0;
  row["peak_current_A"] = peak_current;
  row["rms_current_A"] = rms_current;
  row["peak_power_kW"] = 5.0 + double(seed);
  row["rms_dW_dt_mps2"] = 1.5;
  row["energy_per_min_kJ"] = 30.0;
  return {"s", controller, seed, row};
}

SeedRun Failed(const std::string& controller, std::uint64_t seed) {
  nlohmann::ordered_json row;
  row["scenario"] = "s";
  row["controller"] = controller;
  row["status"] = "failed";
  row["reason"] = "rope tension 5e5 N exceeds 4.9e5 N at t = 1.2 s";
  row["stopped_at_s"] = 1.2;
  return {"s", controller, seed, row};
}

TEST(SeedCell, AFailedSeedIsCountedAndNotAveraged) {
  const auto cell = SeedCell("s", "pi", {Ok("pi", 1, 90.0, 10.0), Failed("pi", 2), Ok("pi", 3, 92.0, 14.0, 31.0)});
  EXPECT_EQ(cell["n_seeds"], 3);
  EXPECT_EQ(cell["n_ok"], 2);
  EXPECT_EQ(cell["n_failed"], 1);
  EXPECT_EQ(cell["failed_seeds"].get<std::vector<int>>(), std::vector<int>{2});
  EXPECT_EQ(cell["status"], "failed_seeds");
  EXPECT_DOUBLE_EQ(cell["ce_mean_percent"].get<double>(), 91.0);
  // s = sqrt(2), n = 2: t_{0.975,1} = 12.7062 x sqrt(2) / sqrt(2)
  EXPECT_NEAR(cell["ce_ci95_half_width_percent"].get<double>(), 12.7062, 1e-3);
  EXPECT_DOUBLE_EQ(cell["effort"]["rms_current_A"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(cell["effort"]["peak_current_A"].get<double>(), 31.0);  // the largest peak
  EXPECT_DOUBLE_EQ(cell["effort"]["peak_power_kW"].get<double>(), 8.0);
  ASSERT_EQ(cell["per_seed"].size(), 3u);
  EXPECT_EQ(cell["per_seed"][1]["seed"], 2);
  EXPECT_EQ(cell["per_seed"][1]["status"], "failed");
  EXPECT_FALSE(cell["per_seed"][1].contains("ce_percent"));
}

TEST(SeedCell, EverySeedFailedHasNoMean) {
  const auto cell = SeedCell("s", "adrc", {Failed("adrc", 1), Failed("adrc", 2)});
  EXPECT_EQ(cell["n_ok"], 0);
  EXPECT_FALSE(cell.contains("ce_mean_percent"));
  EXPECT_FALSE(cell.contains("effort"));
}

TEST(ClaimedWins, OnlyWhereTheBestIntervalLiesAboveTheNext) {
  // a: 95 +/- small, b: 90 +/- small, c: 91.5 with one failed seed (not eligible)
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  cells.push_back(SeedCell("s", "a", {Ok("a", 1, 95.0), Ok("a", 2, 95.2), Ok("a", 3, 94.8)}));
  cells.push_back(SeedCell("s", "b", {Ok("b", 1, 90.0), Ok("b", 2, 90.2), Ok("b", 3, 89.8)}));
  cells.push_back(SeedCell("s", "c", {Ok("c", 1, 99.0), Failed("c", 2), Ok("c", 3, 99.2)}));
  MarkClaimedWins(cells);
  EXPECT_TRUE(cells[0]["claimed_best"].get<bool>());
  EXPECT_FALSE(cells[1]["claimed_best"].get<bool>());
  EXPECT_FALSE(cells[2]["claimed_best"].get<bool>());

  // overlapping: a's mean is higher but b's interval reaches it
  nlohmann::ordered_json close = nlohmann::ordered_json::array();
  close.push_back(SeedCell("s", "a", {Ok("a", 1, 95.0), Ok("a", 2, 93.0), Ok("a", 3, 97.0)}));
  close.push_back(SeedCell("s", "b", {Ok("b", 1, 94.0), Ok("b", 2, 92.0), Ok("b", 3, 96.0)}));
  MarkClaimedWins(close);
  EXPECT_FALSE(close[0]["claimed_best"].get<bool>());
  EXPECT_FALSE(close[1]["claimed_best"].get<bool>());
}

TEST(ClaimedWins, AViolationMakesACellIneligible) {
  SeedRun v = Ok("a", 2, 99.0);
  v.row["W_violations"] = 3;
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  cells.push_back(SeedCell("s", "a", {Ok("a", 1, 99.0), v, Ok("a", 3, 99.1)}));
  cells.push_back(SeedCell("s", "b", {Ok("b", 1, 90.0), Ok("b", 2, 90.2), Ok("b", 3, 89.8)}));
  cells.push_back(SeedCell("s", "c", {Ok("c", 1, 80.0), Ok("c", 2, 80.2), Ok("c", 3, 79.8)}));
  MarkClaimedWins(cells);
  EXPECT_EQ(cells[0]["W_violations"], 3);
  EXPECT_FALSE(cells[0]["claimed_best"].get<bool>());
  EXPECT_TRUE(cells[1]["claimed_best"].get<bool>());  // against c, the next eligible
}

}  // namespace
}  // namespace heavesim
