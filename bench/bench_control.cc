// Google Benchmark: compute time of one control step of each position controller on
// the heave-like reference of bench/support/closed_loop.h (exact MPTP against PSO-MPTP,
// and the mpc).
#include <benchmark/benchmark.h>

#include "bench/support/closed_loop.h"
#include "control/position_controller.h"

namespace heavesim {

static void BM_ControlStep(benchmark::State& state, ControllerKind kind, int nc) {
  ControllerParams p = DefaultControllerParams(kind, 0.01, 125.7);
  p.limits = LimitsFromRope(1.0, 0.5, 0.25, 40.0);
  p.mptp.control_horizon = nc;
  auto controller = MakeController(p);
  ClosedLoopCase c;
  c.amplitude_rad = 160.0;  // 1 m of heave on the drive's drum (160 rad of motor per metre)
  constexpr int kSteps = 100;
  for (auto _ : state) benchmark::DoNotOptimize(RunClosedLoop(*controller, c, kSteps));
  state.SetItemsProcessed(state.iterations() * kSteps);
  state.counters["us_per_step"] =
      benchmark::Counter(double(state.iterations() * kSteps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_ControlStep, mptp_nc1, ControllerKind::kMptp, 1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControlStep, pso_mptp_nc1, ControllerKind::kPsoMptp, 1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControlStep, mptp_nc3, ControllerKind::kMptp, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControlStep, pso_mptp_nc3, ControllerKind::kPsoMptp, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControlStep, pi, ControllerKind::kPi, 1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControlStep, adrc, ControllerKind::kAdrc, 1)->Unit(benchmark::kMicrosecond);
// the mpc at its defaults: Np = Nc = 30, a 30-variable QP every period
BENCHMARK_CAPTURE(BM_ControlStep, mpc_nc30, ControllerKind::kMpc, 1)->Unit(benchmark::kMicrosecond);

}  // namespace heavesim

BENCHMARK_MAIN();
