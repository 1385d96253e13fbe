// Faults: numerical blow-ups stop the run with exit 3 and leave readable files; faults
// inside the simulated system (sensor dropout, a delay step, a slack rope, motor
// parameter drift) leave the run stable and are reported in summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario_loader.h"
#include "sim/fault_monitor.h"
#include "sim/run.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

Scenario Load(const std::string& rel, std::vector<std::string> sets) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/" + rel, sets);
  if (!load.ok()) throw std::runtime_error(load.errors.empty() ? "load failed" : load.errors.front().Format());
  return *load.scenario;
}

struct Outcome {
  int exit_code;
  nlohmann::json summary;
  std::string csv;
};

Outcome RunCase(const Scenario& s, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_faults_" + name);
  fs::remove_all(dir);
  Outcome o;
  RunOptions options;
  options.out_dir = dir.string();
  o.exit_code = RunScenario(s, options).exit_code;
  std::ifstream in(dir / "summary.json");
  o.summary = nlohmann::json::parse(in);
  std::ifstream csv(dir / "timeseries.csv");
  std::stringstream ss;
  ss << csv.rdbuf();
  o.csv = ss.str();
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.partial"));
  fs::remove_all(dir);
  return o;
}

TEST(FaultsTest, BlowUpStopsWithExit3AndKeepsReadableFiles) {
  // a 1e9 N rope at a 100 Hz step: omega dt >= 2 against the limit 1.90 at zeta 0.05, the
  // explicit rope spring diverges; Case 2's 16 mm wire has a breaking load (rope.mbl_N
  // 178.6 kN) that the diverging tension passes: still a blow-up, not a parted rope
  for (const char* scenario : {"scenarios/paper/case1.yaml", "scenarios/paper/case2.yaml"}) {
    SCOPED_TRACE(scenario);
    const Outcome o = RunCase(Load(scenario, {"control.controller=none", "rope.axial_stiffness_N=1e9",
                                             "physics.rate_Hz=100", "duration_s=20"}),
                          "blowup");
    EXPECT_EQ(o.exit_code, 3);
    EXPECT_EQ(o.summary["status"], "failed");
    EXPECT_FALSE(o.summary.contains("rope_parted"));
    const std::string reason = o.summary["reason"];
    EXPECT_NE(reason.find("axial mode"), std::string::npos) << reason;
    EXPECT_NE(reason.find("physics.rate_Hz >= "), std::string::npos) << reason;
    EXPECT_NE(reason.find(" at t = "), std::string::npos) << reason;
    EXPECT_NE(reason.find("(step "), std::string::npos) << reason;
    EXPECT_LT(o.summary["simulated_s"].get<double>(), 20.0);
    // every row written is complete: as many fields as the header, and a final newline
    ASSERT_FALSE(o.csv.empty());
    EXPECT_EQ(o.csv.back(), '\n');
    std::istringstream lines(o.csv);
    std::string header, line;
    std::getline(lines, header);
    const auto fields = std::count(header.begin(), header.end(), ',');
    int rows = 0;
    while (std::getline(lines, line)) {
      EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields);
      ++rows;
    }
    EXPECT_GT(rows, 1);
  }
}

// the 16 mm wire's limits with 1 t: 50 m g and its breaking load
FaultLimits WireLimits() {
  FaultLimits limits;
  limits.max_tension_N = 4.905e5;
  limits.max_load_speed_mps = 100.0;
  limits.elastic_rope = true;
  limits.mbl_N = 1.786e5;
  return limits;
}

TEST(FaultsTest, ATensionPastTheBreakingLoadPartsTheRopeBeforeItIsABlowUp) {
  FaultLimits limits = WireLimits();
  EngineState e;
  e.time_s = 12.5;
  e.steps = 12500;
  e.rope_length_m = e.winch_length_m = 25.0;
  e.rope_tension_N = 1.7e5;
  EXPECT_FALSE(CheckState(e, limits));
  // past the MBL and past 50 m g in the same step: the rope parted on its way there
  for (double tension : {1.8e5, 6.0e5}) {
    e.rope_tension_N = tension;
    const auto stop = CheckState(e, limits);
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->kind, StopKind::kRopeParted);
    EXPECT_EQ(stop->time_s, 12.5);
    EXPECT_EQ(stop->tension_N, tension);
    EXPECT_NE(stop->message.find("rope parted"), std::string::npos) << stop->message;
  }
  // no breaking load: the same tension is the blow-up check's
  limits.mbl_N = 0.0;
  const auto blow_up = CheckState(e, limits);
  ASSERT_TRUE(blow_up);
  EXPECT_EQ(blow_up->kind, StopKind::kNumericalFault);
  // a state that is not finite is a fault whatever the tension
  limits.mbl_N = 1.786e5;
  e.load.position_m.x() = std::nan("");
  const auto nan = CheckState(e, limits);
  ASSERT_TRUE(nan);
  EXPECT_EQ(nan->kind, StopKind::kNumericalFault);
  EXPECT_NE(nan->message.find("NaN"), std::string::npos) << nan->message;
}

TEST(FaultsTest, AnUnresolvedRopeModeIsABlowUpEvenPastTheBreakingLoad) {
  FaultLimits limits = WireLimits();
  limits.time_step_s = 0.01;
  EngineState e;
  e.rope_length_m = e.winch_length_m = 25.0;
  e.rope_tension_N = 6.0e5;
  e.rope_axial_mode_rad_s = 200.0;
  e.rope_axial_step_ratio = 1.05;
  const auto stop = CheckState(e, limits);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->kind, StopKind::kNumericalFault) << stop->message;
  // the rate that resolves it: omega / limit = ratio / dt = 105 Hz
  EXPECT_NE(stop->message.find("physics.rate_Hz >= 105"), std::string::npos) << stop->message;
  // resolved, the same tension parts the rope
  e.rope_axial_step_ratio = 0.5;
  EXPECT_EQ(CheckState(e, limits)->kind, StopKind::kRopeParted);
}

TEST(FaultsTest, ADrivenRunWhosePassivePreRunFaultedHasNoReferenceAndFails) {
  // a pay-out step of 0.8 m/s without a ramp on a held crane: the passive pre-run follows
  // it kinematically and the inextensible rope's catching up is an impulse past 50 m g;
  // the driven run (the drive ramps) holds, but CE and the oracle read that pre-run
  const Outcome o = RunCase(Load("scenarios/paper/case1.yaml",
                                 {"control.controller=pi", "duration_s=10", "physics.fixed_hull=true",
                                  "rope.speed_mps=0.8", "rope.speed_ramp_s=0",
                                  "drive.speed_loop.max_acceleration_mps2=0"}),
                            "prerun");
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_EQ(o.summary["status"], "failed");
  const std::string reason = o.summary["reason"];
  EXPECT_NE(reason.find("the passive pre-run (the reference of CE and the oracle) stopped: rope tension"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("inextensible rope"), std::string::npos) << reason;
}

TEST(FaultsTest, SensorDropoutHoldsTheLastValue) {
  // 2 s without MRU samples at 100 Hz: 200 missed samples, the loop holds and recovers
  const Outcome o = RunCase(Load("scenarios/paper/case1.yaml",
                             {"duration_s=40", "sensors.dropouts=[{from_s: 20, to_s: 22}]"}),
                        "dropout");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.summary["sensors"]["dropped_samples"].get<long>(), 200);
  // held, not lost: the loop still compensates and the load never moves more than the
  // passive record's boom tip
  EXPECT_GT(o.summary["compensation"]["ce_percent"].get<double>(), 30.0);
  EXPECT_LT(o.summary["compensation"]["max_abs_d_m"].get<double>(),
            o.summary["compensation"]["passive_max_abs_h_m"].get<double>());
}

TEST(FaultsTest, StepChangeOfSensorDelayStaysStable) {
  const Outcome o = RunCase(Load("scenarios/paper/case1.yaml",
                             {"duration_s=40", "sensors.delay_changes=[{at_s: 20, delay_s: 0.2}]"}),
                        "delay");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_DOUBLE_EQ(o.summary["sensors"]["delay_s_at_end"].get<double>(), 0.2);
  // a 0.2 s delay on a 7.6 s wave costs CE but must not destabilise the loop
  EXPECT_GT(o.summary["compensation"]["ce_percent"].get<double>(), 30.0);
  EXPECT_LT(o.summary["compensation"]["max_abs_d_m"].get<double>(),
            o.summary["compensation"]["passive_max_abs_h_m"].get<double>());
}

TEST(FaultsTest, SlackRopeAndSnapLoadAreReported) {
  // 2.5 m waves of 4 s, at the ratio model's heave resonance (4.0 s): the boom tip drops
  // faster than the load falls, the rope goes slack and snaps taut again. The 16 mm wire:
  // the snap load is the rope's elasticity at work (a rigid rope would stop it in one step)
  const Outcome o = RunCase(Load("scenarios/paper/case1.yaml", {"control.controller=none", "sea.period_s=4",
                                                           "hull.database=none",
                                                           "rope.axial_stiffness_N=1.2e7",
                                                           "sea.amplitude_m=2.5", "duration_s=40"}),
                        "slack");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_GT(o.summary["rope"]["slack_events"].get<long>(), 0);
  EXPECT_GT(o.summary["rope"]["snap_peak_tension_N"].get<double>(), 1000.0 * 9.81);  // above the weight
  EXPECT_EQ(o.summary["rope_tension_N"]["min"].get<double>(), 0.0);
}

TEST(FaultsTest, MotorParameterDriftStaysStable) {
  // Case 8's change twice over: R_s 4 -> 5 -> 6 ohm, L 0.07 -> 0.08 -> 0.09 mH
  const Outcome o = RunCase(Load("scenarios/paper/case1.yaml",
                             {"duration_s=40", "drive.changes=[{at_s: 15, R_s_ohm: 5, L_d_H: 0.08e-3, L_q_H: 0.08e-3}, "
                                               "{at_s: 25, R_s_ohm: 6, L_d_H: 0.09e-3, L_q_H: 0.09e-3}]"}),
                        "drift");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_EQ(o.summary["compensation"]["drive"]["motor_parameter_changes"].get<long>(), 2);
  EXPECT_GT(o.summary["compensation"]["ce_percent"].get<double>(), 50.0);
}

}  // namespace
}  // namespace heavesim
