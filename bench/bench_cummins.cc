// Real-time factor of `heavesim run` with Cummins' equation (the radiation memory and the
// database's excitation), one process, one run after the other:
//   Case 1 engine-only (control.controller=none), 120 s: the ratio model
//     (hull.database: none), then the default strip theory (the memory and the
//     diffraction part added to the pressure integration)
//   scenarios/irregular/jonswap_hs2.yaml (300 s, 512 wave components) with MPTP and its
//     oracle (so with the passive pre-run): hull.forces pressure with the ratio model, then
//     hull.forces linear with the strip theory (no pressure integration: the hydro update
//     is the sum over the components); and the linear one engine-only, as shipped
//     (the scenario names no controller)
// The run is RunScenario, as `heavesim run` does it (pre-run, CSV and summary written;
// the strip theory's database from the disk cache after the first run).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_common.h"
#include "sim/run.h"

using namespace heavesim;

namespace {

bool db_fit_printed = false;

Scenario Load(const std::string& file, const std::vector<std::string>& overrides) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/" + file, overrides);
  if (!load.ok()) {
    for (const auto& d : load.errors) std::fprintf(stderr, "%s\n", d.Format().c_str());
    std::exit(2);
  }
  return *load.scenario;
}

double Timed(const Scenario& s) {
  const auto dir = std::filesystem::temp_directory_path() / "heavesim_bench_cummins";
  RunOptions options;
  options.out_dir = dir.string();
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult r = RunScenario(s, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.exit_code != 0) std::fprintf(stderr, "run failed: %s\n", r.summary.dump().c_str());
  if (db_fit_printed == false && r.summary["hull"].contains("database")) {
    std::printf("  database fit: %s\n", r.summary["hull"]["database"]["radiation_fit_error"].dump().c_str());
    db_fit_printed = true;
  }
  std::filesystem::remove_all(dir);
  return wall;
}

void Report(const char* what, double simulated_s, double wall_s) {
  std::printf("%-52s %7.3f s wall, %5.0fx real time\n", what, wall_s, simulated_s / wall_s);
}

}  // namespace

int main() {
  const std::vector<std::string> engine_only = {"duration_s=120", "control.controller=none"};
  auto with = [](std::vector<std::string> v, const std::string& more) {
    v.push_back(more);
    return v;
  };
  const Scenario case1 = Load("scenarios/paper/case1.yaml", with(engine_only, "hull.database=none"));
  const Scenario case1_db = Load("scenarios/paper/case1.yaml", engine_only);
  Timed(case1_db);  // fills the strip theory's disk cache, as any earlier run would have
  const double t_ratio = Timed(case1), t_db = Timed(case1_db);
  Report("case1 engine-only, pressure, ratio model", 120, t_ratio);
  Report("case1 engine-only, pressure + strip theory (memory, diffraction)", 120, t_db);
  std::printf("  speed with the strip theory / with the ratio model: %.2f\n", t_ratio / t_db);

  const Scenario jonswap = Load("scenarios/irregular/jonswap_hs2.yaml", {"hull.database=none", "control.controller=mptp"});
  const Scenario jonswap_linear =
      Load("scenarios/irregular/jonswap_hs2.yaml", {"hull.forces=linear", "control.controller=mptp"});
  const Scenario jonswap_linear_bare = Load("scenarios/irregular/jonswap_hs2.yaml", {"hull.forces=linear"});
  const double t_p = Timed(jonswap), t_l = Timed(jonswap_linear), t_b = Timed(jonswap_linear_bare);
  Report("jonswap_hs2 (mptp), pressure, ratio model", jonswap.duration_s, t_p);
  Report("jonswap_hs2 (mptp), linear + strip theory", jonswap_linear.duration_s, t_l);
  std::printf("  speed of linear / of pressure: %.1f\n", t_p / t_l);
  Report("jonswap_hs2 engine-only, linear + strip theory", jonswap_linear_bare.duration_s, t_b);
  return 0;
}
