// Where the drive's time goes: one electrical sub-step (the reference PmsmSubStep
// against PmsmSubStepPrecomputed) and Drive::Step over one 10 ms control period of
// the drive (100 sub-steps at 10 kHz, one per PWM period, the default; or 200 with two),
// hovering 1 t and following a 0.13 Hz heave-like speed reference.
// docs/benchmarks.md ("The drive's electrical step") records a run; compare the rows of
// one run only (these machines are noisy).
#include <benchmark/benchmark.h>

#include <cmath>

#include "drive/drive.h"

using namespace heavesim;

namespace {

// the default drive's shaft (drive_params.h: J = 0.04 + 20 / 40^2) and a load that
// spins the motor up to ~150 rad/s under a held 300 V, so the speed terms are not zero
const ShaftLoad kShaft{0.0525, 0.004, -20.0};
constexpr double kH = 50e-6;
constexpr double kUd = -3.0, kUq = 300.0;

PmsmState SpunUp() {
  PmsmState s;
  const PmsmParams m;
  for (int k = 0; k < 20000; ++k) PmsmSubStep(m, m.electrical, kShaft, kUd, kUq, kH, &s);
  return s;
}

void BM_SubStepClosedForm(benchmark::State& state) {
  const PmsmParams m;
  PmsmState s = SpunUp();
  for (auto _ : state) {
    benchmark::DoNotOptimize(PmsmSubStep(m, m.electrical, kShaft, kUd, kUq, kH, &s));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SubStepClosedForm);

void BM_SubStepPrecomputed(benchmark::State& state) {
  const PmsmParams m;
  const PmsmStepConstants c = PrecomputeSubStep(m, m.electrical, kShaft, kH);
  PmsmState s = SpunUp();
  for (auto _ : state) {
    benchmark::DoNotOptimize(PmsmSubStepPrecomputed(c, kShaft.load_torque_Nm, kUd, kUq, &s));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SubStepPrecomputed);

// arg 0: ElectricalStep (0 precomputed, 1 closed form); arg 1: sub-steps per PWM period
void BM_DriveStepControlPeriod(benchmark::State& state) {
  DriveParams p;
  p.electrical_step = state.range(0) == 0 ? ElectricalStep::kPrecomputed : ElectricalStep::kClosedForm;
  p.current_loop.substeps_per_period = static_cast<int>(state.range(1));
  Drive drive(p);
  const double tension_N = 1000.0 * 9.81;
  drive.HoldLoad(tension_N);
  const double period_s = 0.01;
  // the motor speed of 0.6 m/s of rope (96 rad/s) at the wave's 7.6 s period
  const double w_amplitude = 0.6 * p.winch.gear_ratio / p.winch.drum_radius_m;
  long k = 0;
  for (auto _ : state) {
    const double ref = w_amplitude * std::sin(2.0 * M_PI * 0.132 * period_s * static_cast<double>(k++));
    benchmark::DoNotOptimize(drive.Step(ref, tension_N, period_s).i_q_A);
  }
  state.counters["substeps"] = static_cast<double>(drive.state().tick) / static_cast<double>(k);
}
BENCHMARK(BM_DriveStepControlPeriod)
    ->ArgNames({"closed_form", "substeps"})
    ->Args({1, 2})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({0, 1});

}  // namespace

BENCHMARK_MAIN();
