// Real-time factor of the closed loop (engine + drive + controller) on Case 2 against
// the engine-only run of the same scenario (the winch following the pay-out profile),
// measured one after the other in one process, printed as ratios. The passive pre-run
// that a driven `heavesim run` also makes (for h of Formula 41 and the oracle) is
// built once beforehand and not counted: it is the engine-only run itself.
#include <chrono>
#include <cstdio>
#include <string>

#include "common/parse_number.h"
#include "scenario/scenario_loader.h"
#include "sim/simulation.h"
#include "sim/winch_loop.h"

using namespace heavesim;

namespace {

Scenario Case2(const std::string& controller, double duration) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper/case2.yaml",
                                   {"control.controller=" + controller, "duration_s=" + std::to_string(duration)});
  if (!load.ok()) {
    std::fprintf(stderr, "%s\n", load.errors.front().Format().c_str());
    std::exit(2);
  }
  return *load.scenario;
}

double TimeRun(const Scenario& s, const CompileOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(s, options);  // compiles the model (the driven one shares the pre-run)
  const long steps = sim.model().rates.total_steps;
  for (long k = 0; k < steps; ++k) sim.Step();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  double duration = 60.0;
  if (argc > 1 && !heavesim::ParseDouble(argv[1], &duration)) {
    std::fprintf(stderr, "usage: %s [DURATION_S]\n", argv[0]);
    return 2;
  }
  const Scenario base = Case2("mptp", duration);
  CompileOptions passive_only;
  passive_only.force_passive = true;
  const double engine_only = TimeRun(base, passive_only);
  // the pre-run is made once, outside the timings: they compare the loops alone
  CompileOptions closed;
  closed.passive = RecordPassiveRun(base);

  std::printf("Case 2, %.0f s at %.0f Hz physics, control period %.0f ms\n", duration, base.physics.rate_hz,
              1e3 * base.control.period_s);
  std::printf("engine only (kinematic winch): %.3f s wall, %.0fx real time\n", engine_only, duration / engine_only);
  for (const char* controller : {"mptp", "pso-mptp", "pi", "adrc", "mpc"}) {
    const Scenario s = Case2(controller, duration);
    const double wall = TimeRun(s, closed);
    std::printf("closed loop %-8s: %.3f s wall, %.0fx real time, %.2f x engine only (adds %+.0f %%)\n", controller, wall,
                duration / wall, wall / engine_only, 100.0 * (wall / engine_only - 1.0));
  }
  std::printf("targets: exact MPTP adds at most 50 %%, PSO-MPTP at most 3 x the engine-only cost\n");
  return 0;
}
