// Google Benchmark: the cost of one physics step.
#include <benchmark/benchmark.h>

#include "bench_common.h"

namespace heavesim::bench {

static void BM_FullStep(benchmark::State& state) {
  Simulation sim(LoadCase1(1e6));
  for (int i = 0; i < 12000; ++i) sim.Step();  // past the wave ramp
  for (auto _ : state) sim.Step();
  state.SetLabel("sea + hydro + engine, Case 1");
}
BENCHMARK(BM_FullStep);

static void BM_BareWorldStep(benchmark::State& state) {
  BareWorld world(LoadCase1(1e6));
  for (auto _ : state) world.Step();
  state.SetLabel("Bullet only, same bodies");
}
BENCHMARK(BM_BareWorldStep);

static void BM_HullForces(benchmark::State& state) {
  const Scenario s = LoadCase1(1e6);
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

}  // namespace heavesim::bench

BENCHMARK_MAIN();
