// The whole loop (sea -> hydro -> engine) against closed forms of the floating hull.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/pendulum_check.h"

namespace heavesim {
namespace {

Scenario StillWater() {
  Scenario s;
  s.name = "still";
  s.sea.amplitude_m = 0.0;  // regular sea of zero amplitude: still water
  s.sea.ramp_s = 0.0;
  s.crane.boom_tip_m = Vec3(0.0, 0.0, 34.0);  // on the centreline: no heel from the load
  return s;
}

double KeelDepth(const Simulation& sim) {
  // keel point below the CoG, world z; the hull stays level here
  return -(sim.engine_state().hull_cog.position_m.z() - sim.hull().cog_in_hull_m.z());
}

TEST(SimulationTest, BoxFloatsAtRestAtItsEquilibriumDraft) {
  const Scenario s = StillWater();
  Simulation sim(s);
  const Vec3 start = sim.engine_state().hull_cog.position_m;
  while (sim.time_s() < 30.0) sim.Step();
  const auto& e = sim.engine_state();
  // at rest: no drift beyond 0.1 mm, no rotation beyond 1e-5 rad
  EXPECT_LT((e.hull_cog.position_m - start).norm(), 1e-4);
  EXPECT_LT(Eigen::AngleAxisd(e.hull_cog.orientation).angle(), 1e-5);
  // oracle: Archimedes for a box, draft = m / (rho L B), with the hanging load (and
  // the 1 kg rope link) in m; 0.5 % as the issue asks
  const double mass = sim.hull().mass_kg + s.payload.mass_kg + 1.0;
  const double expected = mass / (s.sea.water_density_kgpm3 * s.hull.length_m * s.hull.beam_m);
  EXPECT_NEAR(KeelDepth(sim) / expected, 1.0, 5e-3);
}

TEST(SimulationTest, HeaveNaturalPeriodOfTheFreeHull) {
  Scenario s = StillWater();
  s.hull.initial_heave_m = 0.2;
  s.hull.database = HullDatabaseSource::kNone;  // the ratio model's constant added mass: an exact period
  s.hull.heave_damping_ratio = 0.0;
  Simulation sim(s);
  const double rest_z = sim.rest_pose().position_m.z();
  std::vector<double> crossings;
  double previous = sim.engine_state().hull_cog.position_m.z() - rest_z;
  while (sim.time_s() < 40.0) {
    sim.Step();
    const double z = sim.engine_state().hull_cog.position_m.z() - rest_z;
    if (previous < 0.0 && z >= 0.0) crossings.push_back(sim.time_s() - sim.dt_s() * z / (z - previous));
    previous = z;
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  // oracle: T = 2 pi sqrt((m + A33 + m_load) / (rho g L B)); the load rides along in
  // heave on its taut rope. 1 %: the hydro forces run at 50 Hz, extrapolated
  const HullModel& h = sim.hull();
  const double stiffness = s.sea.water_density_kgpm3 * s.sea.gravity_mps2 * s.hull.length_m * s.hull.beam_m;
  const double expected = 2 * kPi * std::sqrt((h.mass_kg + h.added_mass_kg.z() + s.payload.mass_kg) / stiffness);
  EXPECT_NEAR(period / expected, 1.0, 1e-2);
}

TEST(SimulationTest, RopeTensionOnTheFloatingHullAtRestIsWeight) {
  Scenario s = StillWater();
  s.crane.boom_tip_m = Vec3(0.0, 12.0, 34.0);  // the default, off the centreline
  Simulation sim(s);
  while (sim.time_s() < 10.0) sim.Step();
  EXPECT_NEAR(sim.engine_state().rope_tension_N / (s.payload.mass_kg * s.sea.gravity_mps2), 1.0, 5e-3);
}

TEST(SimulationTest, PendulumOfCase1AgreesWithTheAnalyticModel) {
  // the oracle: RMS angle difference below 2 % of the swing amplitude over 60 s
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper/case1.yaml");
  ASSERT_TRUE(load.ok()) << (load.errors.empty() ? "" : load.errors.front().Format());
  const auto dir = std::filesystem::temp_directory_path() / "heavesim_pendulum_case1";
  const PendulumCheckResult r = RunPendulumCheck(*load.scenario, dir.string());
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_GT(r.alpha_amplitude_rad, 1e-3);  // the load really swings
  EXPECT_LT(r.alpha_rms_diff_rad / r.alpha_amplitude_rad, 0.02);
  EXPECT_LT(r.beta_rms_diff_rad / r.beta_amplitude_rad, 0.02);
  EXPECT_TRUE(std::filesystem::exists(dir / "pendulum.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace heavesim
