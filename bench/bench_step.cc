// Google Benchmark: the cost of one physics step.
#include <benchmark/benchmark.h>

#include "bench_common.h"

namespace heavesim::bench {

// a day of simulated time, the loader's longest: more steps than any benchmark takes
static void BM_FullStep(benchmark::State& state) {
  Simulation sim(LoadCase1(86400.0));
  for (int i = 0; i < 12000; ++i) sim.Step();  // past the wave ramp
  for (auto _ : state) sim.Step();
  state.SetLabel("sea + hydro + engine, Case 1");
}
BENCHMARK(BM_FullStep);

static void BM_BareWorldStep(benchmark::State& state) {
  BareWorld world(LoadCase1(86400.0));
  for (auto _ : state) world.Step();
  state.SetLabel("Bullet only, same bodies");
}
BENCHMARK(BM_BareWorldStep);

// the closed loop's engine: the load on the drive's drum (its reflected mass, 1344 kg as
// tests/engine/drum_test.cc) instead of the kinematic winch
static void BM_BareWorldStepDrum(benchmark::State& state) {
  BareWorld world(LoadCase1(86400.0), 1344.0);
  for (auto _ : state) world.Step();
  state.SetLabel("Bullet only, same bodies, drum winch");
}
BENCHMARK(BM_BareWorldStepDrum);

static void BM_HullForces(benchmark::State& state) {
  const Scenario s = LoadCase1(86400.0);
  const WaveField waves = WaveField::FromParams(s.sea, s.seed);
  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  const auto forces = MakeHullForces(s.hull, hull, waves);
  const Pose pose = EquilibriumPose(hull);
  double t = 20.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forces->Compute(pose, t));
    t += 0.02;
  }
  state.SetLabel("pressure integration, one call");
}
BENCHMARK(BM_HullForces);

// the pressure integration in the sea of scenarios/irregular/jonswap_hs2.yaml (512
// components) on the default box hull, heeled and pitched a little; arg 0: the pressures
// from the body-axis tables (the default on this mesh), 1: the field per vertex
static void BM_HullForcesJonswap(benchmark::State& state) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/irregular/jonswap_hs2.yaml", {});
  if (!load.ok()) std::exit(2);
  const Scenario& s = *load.scenario;
  const WaveField waves = WaveField::FromParams(s.sea, s.seed);
  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  const PressureHullForces forces(hull, waves, state.range(0) == 0);
  Pose pose = EquilibriumPose(hull);
  pose.orientation = Quat(Eigen::AngleAxisd(0.03, Vec3(1, 0.5, 0).normalized()));
  double t = 20.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forces.Compute(pose, t));
    t += 0.02;
  }
  state.SetLabel(state.range(0) == 0 ? "jonswap_hs2, body-axis tables" : "jonswap_hs2, field per vertex");
  state.counters["points"] = forces.last_pressure_points();
}
BENCHMARK(BM_HullForcesJonswap)->Arg(0)->Arg(1);

// the hot loop of the pressure integration alone: the sea of scenarios/irregular/
// jonswap_hs2.yaml (64 bins x 8 directions = 512 components) at 1000 points over and under
// a 40 x 16 m waterplane; arg 0: deep water (the default), 1: sea.depth_m = 25 (every
// component on the finite-depth profiles), 2: sea.depth_m = 3000 (k h >= 37 for all: the
// deep-water path behind the depth check)
static SeaParams JonswapHs2Sea() {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.hs_m = 2.0;
  p.tp_s = 8.0;
  p.spreading_s = 10.0;
  p.directions = 8;
  return p;
}

static void BM_WavePressureAt(benchmark::State& state) {
  SeaParams p = JonswapHs2Sea();
  if (state.range(0) == 1) p.depth_m = 25.0;
  if (state.range(0) == 2) p.depth_m = 3000.0;
  const WaveField waves = WaveField::FromParams(p, 1);
  std::vector<Vec3> points;
  for (int i = 0; i < 1000; ++i)
    points.emplace_back(-20.0 + 0.04 * i, -8.0 + 0.016 * ((i * 37) % 1000), -2.5 + 0.003 * ((i * 11) % 1000));
  std::vector<double> out;
  double t = 20.0;
  for (auto _ : state) {
    waves.PressureAt(points, t, out);
    benchmark::DoNotOptimize(out.data());
    t += 0.02;
  }
  state.SetLabel(state.range(0) == 0 ? "deep water" : state.range(0) == 1 ? "depth 25 m" : "depth 3000 m");
}
BENCHMARK(BM_WavePressureAt)->Arg(0)->Arg(1)->Arg(2);

// the elevation at one point in the same sea: what every output row evaluates at the hull
static void BM_WaveElevation(benchmark::State& state) {
  const WaveField waves = WaveField::FromParams(JonswapHs2Sea(), 1);
  double t = 20.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(waves.Elevation(1.5, -2.0, t));
    t += 0.02;
  }
  state.SetLabel("512 components, one point");
}
BENCHMARK(BM_WaveElevation);

}  // namespace heavesim::bench

BENCHMARK_MAIN();
