// The built-in drive on the engine's drum joint, through the whole loop (scenario ->
// Model -> Data -> Step): hover current with a rigid rope, and a speed step that keeps
// the rope taut while the drum accelerates slower than g.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <filesystem>

#include "scenario/scenario_loader.h"
#include "sim/run.h"
#include "sim/simulation.h"

namespace heavesim {
namespace {

Scenario Load(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  ScenarioLoad load = LoadScenarioFromString(yaml, "drum.yaml", sets);
  if (!load.ok()) throw std::runtime_error(load.errors.empty() ? "load failed" : load.errors.front().Format());
  return *load.scenario;
}

// a held hull (the boom tip does not move) and a rigid rope
const char* kHeldCrane = R"(
duration_s: 4
physics: {fixed_hull: true}
rope: {length_m: 25}
control: {controller: pi}
)";

double Telemetry(const Simulation& sim, const std::string& name) {
  const auto& names = sim.winch_loop()->telemetry_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::runtime_error("no telemetry " + name);
  return sim.winch_loop()->Telemetry()[static_cast<std::size_t>(it - names.begin())];
}

TEST(DrumCouplingTest, BuiltinDriveGetsADrumJoint) {
  Simulation sim(Load(kHeldCrane));
  EXPECT_TRUE(sim.data().engine->has_drum());
}

TEST(DrumCouplingTest, HoverCurrentWithARigidRope) {
  // holding still: K_t i_q balances T_L, so |i_q| = m g r / (G 1.5 p psi_f)
  const Scenario s = Load(kHeldCrane);
  Simulation sim(s);
  for (int k = 0; k < 2000; ++k) sim.Step();
  const DriveParams& d = s.drive;
  const double hover = s.payload.mass_kg * s.sea.gravity_mps2 * d.winch.drum_radius_m /
                       (d.winch.gear_ratio * 1.5 * d.motor.pole_pairs * d.motor.psi_f_Wb);
  // 1 %: the loop holds the load still, so only the speed loop's residual separates them
  EXPECT_NEAR(-Telemetry(sim, "i_q_A"), hover, 0.01 * hover);
  EXPECT_NEAR(sim.engine_state().rope_tension_N, s.payload.mass_kg * s.sea.gravity_mps2,
              0.01 * s.payload.mass_kg * s.sea.gravity_mps2);
}

TEST(DrumCouplingTest, SpeedStepKeepsARigidRopeTaut) {
  // the pay-out profile jumps to 0.8 m/s at t = 0 (no ramp): the position loop asks for
  // a speed step. A 30 A current limit keeps the drum's pay-out acceleration near 9 m/s^2,
  // below g, so the rigid rope must stay taut all the way (tension m (g - a) > 0).
  for (const char* controller : {"pi", "adrc", "mptp", "pso-mptp"}) {
    const Scenario s = Load(kHeldCrane, {"rope.speed_mps=0.8", "rope.speed_ramp_s=0",
                                         "drive.inverter.current_limit_A=30",
                                         std::string("control.controller=") + controller});
    Simulation sim(s);
    double min_tension = 1e30, max_accel = 0.0, previous_rate = 0.0, max_rate = 0.0;
    for (int k = 0; k < 3000; ++k) {
      sim.Step();
      const EngineState& e = sim.engine_state();
      min_tension = std::min(min_tension, e.rope_tension_N);
      max_accel = std::max(max_accel, (e.winch_rate_mps - previous_rate) / sim.dt_s());
      max_rate = std::max(max_rate, e.winch_rate_mps);
      previous_rate = e.winch_rate_mps;
    }
    EXPECT_GT(max_rate, 0.5) << controller;              // the step was taken
    EXPECT_LT(max_accel, s.sea.gravity_mps2) << controller;  // the premise
    EXPECT_GT(min_tension, 0.0) << controller;
  }
}

TEST(DrumCouplingTest, UserPluginWithADrumHoldsTheLoad) {
  // a version 3 C plugin (tests/plugin/drum_hold_plugin.c) asks for its own drum and
  // holds the load with a force: the host builds the drum, and on a held crane the rope
  // stays where it started (the PD's static error is 0: it cancels the measured tension)
  const std::string plugin = std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/tests/libdrum_hold_plugin.so";
  Simulation sim(Load(kHeldCrane, {"control.controller=none", "control.plugin=" + plugin}));
  ASSERT_TRUE(sim.data().engine->has_drum());
  for (int k = 0; k < 3000; ++k) sim.Step();
  EXPECT_NEAR(sim.engine_state().winch_length_m, 25.0, 1e-3);
  EXPECT_NEAR(sim.engine_state().rope_tension_N, 1000.0 * 9.81, 0.01 * 1000.0 * 9.81);
}

// A whole run, as `heavesim run` makes it; the summary.
nlohmann::ordered_json RunSummary(const Scenario& s, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("heavesim_drum_" + name);
  std::filesystem::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  const RunResult r = RunScenario(s, options);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.fault.reason;
  return r.summary;
}

TEST(DrumCouplingTest, RigidAndElasticRopesRunWithEveryController) {
  // Case 1's sea on the floating barge (on the rigid rope without slack: the drive's
  // ramp keeps the drum below g; the wire's 3.5 Hz ringing, which the ramp's corners
  // excite, may still unload it for a moment with ADRC's bang-bang commands), and on a
  // held crane with a pay-out step the drive takes at 12 m/s^2 (no
  // ramp), which leaves the rope slack until the load catches up. Stable: the run
  // completes with status ok, the fault checks (tension, stretch, energy) never trip.
  const std::string case1 = std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper/case1.yaml";
  for (const char* ea : {"0", "1.2e7"}) {
    for (const char* controller : {"pi", "adrc", "mptp", "pso-mptp"}) {
      const std::string name = std::string(controller) + "_" + ea;
      const std::vector<std::string> common = {std::string("rope.axial_stiffness_N=") + ea,
                                               std::string("control.controller=") + controller};
      std::vector<std::string> sea = common;
      sea.push_back("duration_s=20");
      ScenarioLoad a = LoadScenario(case1, sea);
      ASSERT_TRUE(a.ok());
      const auto taut = RunSummary(*a.scenario, "sea_" + name);
      EXPECT_EQ(taut["status"], "ok") << name;
      if (std::string(ea) == "0") {
        EXPECT_EQ(taut["rope"]["slack_events"].get<long>(), 0) << name;
      }

      std::vector<std::string> step = common;
      for (const char* k : {"duration_s=10", "physics.fixed_hull=true", "rope.speed_mps=0.8", "rope.speed_ramp_s=0",
                            "drive.speed_loop.max_acceleration_mps2=0"})
        step.emplace_back(k);
      // the passive pre-run follows that step kinematically: on the inextensible rope the
      // load's catching up is an impulse over one step, J / dt = 74 m g, which the pre-run's
      // tension guard stops at 50 m g (and a driven run without its reference fails); the
      // driven run's own stability is the question here
      if (std::string(ea) == "0") step.emplace_back("physics.max_tension_factor=1000");
      ScenarioLoad b = LoadScenario(case1, step);
      ASSERT_TRUE(b.ok());
      const auto slack = RunSummary(*b.scenario, "slack_" + name);
      EXPECT_EQ(slack["status"], "ok") << name;
      EXPECT_GT(slack["rope"]["slack_events"].get<long>(), 0) << name;  // the premise
    }
  }
}

}  // namespace
}  // namespace heavesim
