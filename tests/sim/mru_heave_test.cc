// The MRU in the winch loop (src/sim/winch_loop.cc, sensors.heave.model: mru): the boom
// tip's z from the CoG's heave, the attitude and the lever arm, on the faithful Case 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario_loader.h"
#include "sensors/mru.h"
#include "sim/data.h"
#include "sim/model.h"
#include "sim/run.h"
#include "sim/step.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

// a run's summary and two columns of its timeseries.csv over [from_s, to_s)
struct Columns {
  nlohmann::json summary;
  std::vector<double> a, b;
};

Columns RunCase1(std::vector<std::string> sets, const std::string& name, const std::string& col_a,
                 const std::string& col_b, double from_s, double to_s) {
  sets.push_back("control.controller=mpc");
  sets.push_back("predict.mode=combined");
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper-faithful/case1.yaml", sets);
  if (!load.ok()) throw std::runtime_error(load.errors.empty() ? "load failed" : load.errors.front().Format());
  const fs::path dir = fs::temp_directory_path() / ("heavesim_mru_" + name);
  fs::remove_all(dir);
  RunOptions o;
  o.out_dir = dir.string();
  EXPECT_EQ(RunScenario(*load.scenario, o).exit_code, 0);
  Columns out;
  std::ifstream summary(dir / "summary.json");
  out.summary = nlohmann::json::parse(summary);
  std::ifstream csv(dir / "timeseries.csv");
  std::string line, cell;
  std::getline(csv, line);
  int ia = -1, ib = -1, it = -1;
  {
    std::istringstream head(line);
    for (int i = 0; std::getline(head, cell, ','); ++i) {
      if (cell == col_a) ia = i;
      if (cell == col_b) ib = i;
      if (cell == "time_s") it = i;
    }
  }
  EXPECT_GE(ia, 0);
  EXPECT_GE(ib, 0);
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::atof(cell.c_str()));
    if (v[it] >= from_s && v[it] < to_s) out.a.push_back(v[ia]), out.b.push_back(v[ib]);
  }
  fs::remove_all(dir);
  return out;
}

double StdDev(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= double(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size()));
}

TEST(MruHeaveTest, TheMeasuredReferenceErrsByTheFiltersTransferFunctionAtTheWave) {
  // a noise- and bias-free MRU with its corner at 1/(400 s): what is left of its error
  // over 30-60 s is the high-pass's own, |HP_3(j w) - 1| x std(boom-tip z) at the wave's
  // 7.571 s (analytic: 3.78 %, some 3 cm). Within 15 %: the start transient's slow part
  // and the swing's share of the reference remain. A tip taken without the lever arm
  // (the boom tip 12 m abeam of the CoG, roll ~0.015 rad rms) would err by ~18 cm.
  const std::vector<std::string> clean = {
      "sensors.heave.model=mru", "sensors.heave.mru.filter_corner_period_s=400", "sensors.heave.mru.latency_s=0",
      "sensors.heave.mru.accelerometer_noise_sigma_mps2=0", "sensors.heave.mru.accelerometer_bias_mps2=0",
      "sensors.heave.mru.gyro_noise_sigma_rad_s=0", "sensors.heave.mru.gyro_bias_rad_s=0"};
  const Columns ref = RunCase1(clean, "clean", "measured_reference_m", "reference_m", 30.0, 60.0);
  const Columns tip = RunCase1(clean, "clean_tip", "boom_tip_z_m", "boom_tip_z_m", 30.0, 60.0);
  std::vector<double> error(ref.a.size());
  for (std::size_t i = 0; i < error.size(); ++i) error[i] = ref.a[i] - ref.b[i];
  const double gain_error = std::abs(MruTransfer(3, 400.0, 2 * std::numbers::pi / 7.571) - 1.0);
  const double expected = gain_error * StdDev(tip.a);
  std::printf("[ info ] std of the measured reference's error %.4f m, |H - 1| std(z_A) = %.4f m\n", StdDev(error),
              expected);
  EXPECT_NEAR(StdDev(error), expected, 0.15 * expected);
  EXPECT_EQ(ref.summary["sensors"]["preview_shift_s"].get<double>(), 0.0);
}

TEST(MruHeaveTest, TheDefaultUnitRunsAndThePreviewShiftIsItsLatency) {
  // the default unit (noise, bias, 5 ms): the preview is shifted by the MRU's latency
  // plus the transport delay (predict.latency_s unset)
  const Columns c = RunCase1({"sensors.heave.model=mru", "sensors.delay_s=0.01"}, "default", "measured_reference_m",
                             "reference_m", 0.0, 60.0);
  EXPECT_NEAR(c.summary["sensors"]["preview_shift_s"].get<double>(), 0.015, 1e-15);
  EXPECT_TRUE(std::isfinite(c.summary["compensation"]["ce_percent"].get<double>()));
}

TEST(MruHeaveTest, ARestoredRunGoesOnWithTheSameBytes) {
  // the MRU's filters, sample sums, noise streams and mounting are in the checkpoint:
  // restored halfway (between two of its samples), the run ends in the same state
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper-faithful/case1.yaml",
                                   {"duration_s=4", "control.controller=mpc", "predict.mode=combined",
                                    "sensors.heave.model=mru", "sensors.delay_s=0.02"});
  ASSERT_TRUE(load.ok());
  const auto model = CompileModel(*load.scenario, {});
  Data straight(*model);
  ASSERT_FALSE(heavesim::Run(*model, straight, nullptr, 1503).faulted);
  const std::vector<std::uint8_t> halfway = SaveData(*model, straight);
  ASSERT_FALSE(heavesim::Run(*model, straight, nullptr, 3000).faulted);
  Data restored(*model);
  RestoreData(*model, restored, halfway);
  ASSERT_FALSE(heavesim::Run(*model, restored, nullptr, 3000).faulted);
  EXPECT_EQ(SaveData(*model, restored), SaveData(*model, straight));
}

}  // namespace
}  // namespace heavesim
