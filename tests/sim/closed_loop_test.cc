// The winch in the loop: drive + position controller (through the plugin ABI) on the
// paper's Case 1, scored by Formula (41) against the passive run of the same sea.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario_loader.h"
#include "sim/compare.h"
#include "sim/run.h"
#include "sim/winch_loop.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

Scenario Case1(std::vector<std::string> sets, const char* folder = "paper") {
  ScenarioLoad load =
      LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/" + folder + "/case1.yaml", sets);
  if (!load.ok()) throw std::runtime_error(load.errors.empty() ? "load failed" : load.errors.front().Format());
  return *load.scenario;
}

RunOptions WritingInto(const fs::path& dir) {
  RunOptions o;
  o.out_dir = dir.string();
  return o;
}

nlohmann::json RunAndRead(const Scenario& s, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_closed_loop_" + name);
  fs::remove_all(dir);
  EXPECT_EQ(RunScenario(s, WritingInto(dir)).exit_code, 0);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return j;
}

TEST(ClosedLoopTest, MptpWithOracleCompensatesAFeasibleCase1) {
  // Case 1 with 0.6 m waves: the compensation needs ~0.7 m/s of rope, inside the
  // paper's |W| <= 1 m/s and the drive's voltage; there the predictive loop must
  // remove nearly all of the load's heave. Oracle: the passive run of the same sea.
  const auto j = RunAndRead(Case1({"control.controller=mptp", "sea.amplitude_m=0.6", "duration_s=40"}), "feasible");
  const auto& c = j["compensation"];
  EXPECT_EQ(c["predictor"], "oracle");
  EXPECT_GT(c["ce_percent"].get<double>(), 95.0);
  EXPECT_EQ(c["limits"]["W_violations"].get<long>(), 0);
  EXPECT_EQ(c["limits"]["dW_violations"].get<long>(), 0);
}

TEST(ClosedLoopTest, FaithfulCase1CompensatesWithEveryController) {
  // the faithful reading (scenarios/README.md): limits on W~, a drive sized by the rule;
  // with the oracle reading the compensated run's future (HeaveSim's bound) the reference
  // never asks for more than the drive gives, and every controller must remove nearly all
  // of the load's heave; the host measures |W~| <= 1 m/s for the MPTPs and the speed cap
  // for all. A floor, not the measured values (README.md's bound table: 99.2-99.98 %):
  // 99 % is std(d) <= 7.5 mm of std(h) = 0.75 m.
  for (const char* controller : {"pi", "adrc", "mptp", "pso-mptp", "mpc"}) {
    const auto j = RunAndRead(Case1({std::string("control.controller=") + controller, "predict.oracle_record=closed_loop"},
                                    "paper-faithful"),
                              std::string("faithful_") + controller);
    const auto& c = j["compensation"];
    EXPECT_EQ(c["predictor"], "oracle");
    EXPECT_EQ(c["limits"]["on"], "deviation");
    EXPECT_EQ(c["oracle"]["record"], "closed_loop");
    EXPECT_GE(c["ce_percent"].get<double>(), 99.0) << controller;
    EXPECT_EQ(c["limits"]["W_cap_violations"].get<long>(), 0) << controller;
    EXPECT_EQ(c["limits"]["W_violations"].get<long>(), 0) << controller;
    EXPECT_EQ(c["limits"]["dW_violations"].get<long>(), 0) << controller;
  }
}

TEST(ClosedLoopTest, Case1AsShippedKeepsTheConstraints) {
  // the shipped Case 1 needs ~1.3 m/s of rope: |W| <= 1 m/s binds, CE drops, and
  // neither MPTP nor PSO-MPTP may break the limits to do better
  for (const char* controller : {"mptp", "pso-mptp"}) {
    const auto j = RunAndRead(Case1({std::string("control.controller=") + controller, "duration_s=30"}), controller);
    const auto& c = j["compensation"];
    // what the controller commands keeps Formula (37) exactly ...
    EXPECT_EQ(c["drive"]["W_reported_violations"].get<long>(), 0) << controller;
    EXPECT_EQ(c["drive"]["dW_reported_violations"].get<long>(), 0) << controller;
    // ... and the rope, as the host measures it, stays within the drive's regulation
    // of a saturated command (sim/metrics.h, kWinchLimitTolerance)
    EXPECT_EQ(c["limits"]["W_violations"].get<long>(), 0) << controller;
    EXPECT_EQ(c["limits"]["dW_violations"].get<long>(), 0) << controller;
    EXPECT_GT(c["ce_percent"].get<double>(), 50.0) << controller;  // it still compensates
  }
}

TEST(ClosedLoopTest, PsoMptpMatchesExactMptpForNc1) {
  // with Nc = 1 PSO reaches the exact QP optimum (tests/control); the closed loops then
  // agree to well under a tenth of a percent of CE
  const auto exact = RunAndRead(Case1({"control.controller=mptp", "duration_s=20"}), "exact");
  const auto pso = RunAndRead(Case1({"control.controller=pso-mptp", "duration_s=20"}), "pso");
  EXPECT_NEAR(exact["compensation"]["ce_percent"].get<double>(), pso["compensation"]["ce_percent"].get<double>(), 0.1);
}

TEST(ClosedLoopTest, UserPluginThroughTheScenarioPath) {
  // the example C plugin (src/plugin/example/ideal_winch.c): an ideal winch with a 50 ms
  // lag on the reference. Oracle: it follows the oracle preview, so CE is high.
  const std::string plugin = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/libideal_winch.so";
  const auto j = RunAndRead(Case1({"control.controller=none", "control.plugin=" + plugin, "duration_s=30"}), "plugin");
  EXPECT_EQ(j["compensation"]["winch"], "ideal-winch");
  EXPECT_GT(j["compensation"]["ce_percent"].get<double>(), 90.0);
}

// The drive's peaks over every physics step of a run, from the built-in winch's telemetry.
class DrivePeaks : public RunObserver {
 public:
  void OnStep(const Model&, const Data& data) override {
    WinchLoop* loop = data.winch.get();
    if (!loop) return;
    if (i_d_ < 0) {
      const auto& names = loop->telemetry_names();
      const auto at = [&](const char* n) { return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin()); };
      i_d_ = at("i_d_A"), i_q_ = at("i_q_A"), u_d_ = at("u_d_V"), u_q_ = at("u_q_V");
    }
    const std::vector<double>& t = loop->Telemetry();
    i_d_max = std::max(i_d_max, std::abs(t[i_d_]));
    i_q_max = std::max(i_q_max, std::abs(t[i_q_]));
    u_max = std::max(u_max, std::hypot(t[u_d_], t[u_q_]));
  }
  double i_d_max = 0.0, i_q_max = 0.0, u_max = 0.0;

 private:
  int i_d_ = -1, i_q_ = -1, u_d_ = -1, u_q_ = -1;
};

struct DriveRun {
  double ce_percent = 0.0;
  DrivePeaks peaks;
};

DriveRun RunWithPeaks(const Scenario& s, const std::shared_ptr<const PassiveRun>& passive, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_closed_loop_" + name);
  fs::remove_all(dir);
  DriveRun r;
  RunOptions options;
  options.out_dir = dir.string();
  options.observer = &r.peaks;
  options.passive = passive;
  options.write_timeseries = false;
  const RunResult result = RunScenario(s, options);
  EXPECT_EQ(result.exit_code, 0) << name;
  r.ce_percent = result.summary["compensation"]["ce_percent"].get<double>();
  fs::remove_all(dir);
  return r;
}

// a / b - 1 for RecordProperty, in the %.2e that shows 1e-9 (std::to_string would not)
std::string Relative(double a, double b) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", a / b - 1.0);
  return text;
}

// the issue's 0.1 % on CE and on the peaks of |i_q|, |i_d| and |u|. The current loop
// holds i_d at 0, so its peak is a few mA of transient against tens of A of i_q: 0.1 %
// of the current's scale (the larger peak), not of that residue, is what bounds it
void ExpectWithinTheIssuesTolerance(const DriveRun& got, const DriveRun& ref) {
  EXPECT_NEAR(got.ce_percent, ref.ce_percent, 1e-3 * ref.ce_percent);
  EXPECT_NEAR(got.peaks.i_q_max, ref.peaks.i_q_max, 1e-3 * ref.peaks.i_q_max);
  const double current_scale = std::max(ref.peaks.i_q_max, ref.peaks.i_d_max);
  EXPECT_NEAR(got.peaks.i_d_max, ref.peaks.i_d_max, 1e-3 * current_scale);
  EXPECT_NEAR(got.peaks.u_max, ref.peaks.u_max, 1e-3 * ref.peaks.u_max);
}

TEST(ClosedLoopTest, PrecomputedElectricalStepGivesTheReferenceRun) {
  // issue 13's acceptance test of the cheaper electrical step: the shipped Case 1 with
  // MPTP (|W| <= 1 m/s binds, so the drive works near its limits), 20 s, once with the
  // reference step (drive.electrical_step=closed_form) and once with the precomputed
  // one. Oracle: the reference run. Tolerance: the issue's 0.1 % on CE and on the peaks
  // of |i_q|, |i_d| and |u| over every physics step. The two steps agree to round-off
  // per sub-step (tests/drive/pmsm_test.cc), so the runs differ far less than that.
  const Scenario reference = Case1({"duration_s=20", "drive.electrical_step=closed_form"});
  const Scenario fast = Case1({"duration_s=20", "drive.electrical_step=precomputed"});
  ASSERT_EQ(reference.control.controller.kind, ControllerKind::kMptp);
  const auto passive = RecordPassiveRun(reference);
  const DriveRun ref = RunWithPeaks(reference, passive, "step_reference");
  const DriveRun got = RunWithPeaks(fast, passive, "step_precomputed");
  ASSERT_GT(ref.peaks.i_q_max, 20.0);  // the load hangs on i_q: the run drove the motor
  ASSERT_GT(ref.peaks.i_d_max, 0.0);
  ExpectWithinTheIssuesTolerance(got, ref);
  RecordProperty("ce_relative", Relative(got.ce_percent, ref.ce_percent));
  RecordProperty("i_d_peak_relative", Relative(got.peaks.i_d_max, ref.peaks.i_d_max));
}

TEST(ClosedLoopTest, OneElectricalStepPerPwmPeriodGivesTheReferenceRun) {
  // The default electrical step of issue 13: h = the PWM period (one sub-step per
  // period), the exact ZOH step of the held voltage with w_e frozen over 100 us. Oracle:
  // a finer reference run, the closed-form step with 8 sub-steps per period (w_e frozen
  // over 12.5 us), the shipped Case 1 with MPTP for 20 s. Tolerance: the issue's 0.1 %
  // on CE and the peaks of |i_q|, |i_d|, |u| (docs/benchmarks.md gives what the runs
  // measure: ~1e-4 on the peak |u|, less on the rest).
  const Scenario reference = Case1({"duration_s=20", "drive.electrical_step=closed_form",
                                    "drive.current_loop.substeps_per_period=8"});
  const Scenario fast = Case1({"duration_s=20"});
  ASSERT_EQ(fast.drive.current_loop.substeps_per_period, 1);
  const auto passive = RecordPassiveRun(reference);
  const DriveRun ref = RunWithPeaks(reference, passive, "pwm_reference");
  const DriveRun got = RunWithPeaks(fast, passive, "pwm_one_step");
  ASSERT_GT(ref.peaks.i_q_max, 20.0);
  ASSERT_GT(ref.peaks.i_d_max, 0.0);
  ExpectWithinTheIssuesTolerance(got, ref);
  RecordProperty("ce_relative", Relative(got.ce_percent, ref.ce_percent));
  RecordProperty("i_q_peak_relative", Relative(got.peaks.i_q_max, ref.peaks.i_q_max));
  RecordProperty("i_d_peak_relative", Relative(got.peaks.i_d_max, ref.peaks.i_d_max));
  RecordProperty("u_peak_relative", Relative(got.peaks.u_max, ref.peaks.u_max));
}

TEST(ClosedLoopTest, CompareGivesTheSameBytesOnOneOrTwoWorkers) {
  std::vector<CompareJob> jobs;
  for (const char* c : {"pi", "mptp"}) jobs.push_back({Case1({std::string("control.controller=") + c, "duration_s=8"}), c});
  const fs::path one = fs::temp_directory_path() / "heavesim_compare_1";
  const fs::path two = fs::temp_directory_path() / "heavesim_compare_2";
  fs::remove_all(one);
  fs::remove_all(two);
  ASSERT_EQ(RunCompare(jobs, {one.string(), 1, {}}), 0);
  ASSERT_EQ(RunCompare(jobs, {two.string(), 2, {}}), 0);
  auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(one / "table.json"), read(two / "table.json"));
  EXPECT_EQ(read(one / "table.md"), read(two / "table.md"));
  EXPECT_EQ(read(one / "case1" / "mptp" / "timeseries.csv"), read(two / "case1" / "mptp" / "timeseries.csv"));
  EXPECT_NE(read(one / "table.md").find("| case1 |"), std::string::npos);
  // the shared passive pre-run is the one each run would make alone: a run on its own
  // gives the compare's bytes (oracle: RunScenario without a shared pre-run)
  for (const auto& job : jobs) {
    const fs::path alone = fs::temp_directory_path() / ("heavesim_compare_alone_" + job.controller);
    fs::remove_all(alone);
    ASSERT_EQ(RunScenario(job.scenario, WritingInto(alone)).exit_code, 0);
    EXPECT_EQ(read(alone / "timeseries.csv"), read(one / "case1" / job.controller / "timeseries.csv")) << job.controller;
    fs::remove_all(alone);
  }
  fs::remove_all(one);
  fs::remove_all(two);
}

}  // namespace
}  // namespace heavesim
