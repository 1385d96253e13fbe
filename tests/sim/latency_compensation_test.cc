// The winch loop's delay compensation (src/sim/winch_loop.cc, predict.latency_s): the
// README's causal mpc (predict.mode: combined) on the faithful Case 1 with a 20 ms
// sensor delay, against the same run without delay.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

nlohmann::json RunFaithfulCase1(std::vector<std::string> sets, const std::string& name) {
  sets.push_back("control.controller=mpc");
  sets.push_back("predict.mode=combined");
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper-faithful/case1.yaml", sets);
  if (!load.ok()) throw std::runtime_error(load.errors.empty() ? "load failed" : load.errors.front().Format());
  const fs::path dir = fs::temp_directory_path() / ("heavesim_latency_" + name);
  fs::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  EXPECT_EQ(RunScenario(*load.scenario, o).exit_code, 0);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return j;
}

double Ce(const nlohmann::json& j) { return j["compensation"]["ce_percent"].get<double>(); }

TEST(LatencyCompensationTest, TwentyMillisecondsOfDelayCostTheCausalMpcUnderAFifthOfAPoint) {
  // issue 31's bound: within 0.2 points of the zero-delay CE. The preview is shifted by
  // the sensors' own delay (predict.latency_s unset); uncompensated (latency_s: 0), the
  // same delay costs more than a point, so the bound tests the shift, not the case.
  const auto zero = RunFaithfulCase1({}, "zero");
  const auto delayed = RunFaithfulCase1({"sensors.delay_s=0.02"}, "delayed");
  const auto uncompensated = RunFaithfulCase1({"sensors.delay_s=0.02", "predict.latency_s=0"}, "uncompensated");
  EXPECT_EQ(delayed["sensors"]["preview_shift_s"].get<double>(), 0.02);
  EXPECT_EQ(uncompensated["sensors"]["preview_shift_s"].get<double>(), 0.0);
  std::printf("[ info ] CE %%: no delay %.3f, 20 ms compensated %.3f, uncompensated %.3f\n", Ce(zero), Ce(delayed),
              Ce(uncompensated));
  EXPECT_GT(Ce(delayed), Ce(zero) - 0.2);
  EXPECT_EQ(delayed["compensation"]["limits"]["W_violations"].get<long>(), 0);
  EXPECT_LT(Ce(uncompensated), Ce(zero) - 1.0);
}

}  // namespace
}  // namespace heavesim
