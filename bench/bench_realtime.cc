// Real-time factor of `heavesim run` on Case 1 for 120 s of sea against the bare Bullet
// world of the same bodies, measured in one process one after the other, printed as
// ratios (these machines are noisy: compare within one run only).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench_common.h"
#include "common/parse_number.h"
#include "sim/run.h"

using namespace heavesim;

int main(int argc, char** argv) {
  double duration = 120.0;
  if (argc > 1 && !heavesim::ParseDouble(argv[1], &duration)) {
    std::fprintf(stderr, "usage: %s [DURATION_S]\n", argv[0]);
    return 2;
  }
  const Scenario s = bench::LoadCase1(duration);
  const long steps = std::lround(duration * s.physics.rate_hz);
  using clock = std::chrono::steady_clock;

  // the full run, exactly as `heavesim run` does it (CSV and summary written)
  const auto dir = std::filesystem::temp_directory_path() / "heavesim_bench_realtime";
  const auto t0 = clock::now();
  RunOptions options;
  options.out_dir = dir.string();
  RunScenario(s, options);
  const double full_s = std::chrono::duration<double>(clock::now() - t0).count();
  std::filesystem::remove_all(dir);

  bench::BareWorld bare(s);
  const auto t1 = clock::now();
  for (long k = 0; k < steps; ++k) bare.Step();
  const double bare_s = std::chrono::duration<double>(clock::now() - t1).count();

  std::printf("simulated: %.0f s of Case 1 at %.0f Hz (%ld steps)\n", duration, s.physics.rate_hz, steps);
  std::printf("full run:   %.3f s wall, %.0fx real time, %.2f us/step\n", full_s, duration / full_s, 1e6 * full_s / steps);
  std::printf("bare world: %.3f s wall, %.0fx real time, %.2f us/step\n", bare_s, duration / bare_s, 1e6 * bare_s / steps);
  std::printf("ratio full / bare: %.2f (target <= 2)\n", full_s / bare_s);
  std::printf("real-time factor of the full run: %.0f (target >= 200)\n", duration / full_s);
  return 0;
}
