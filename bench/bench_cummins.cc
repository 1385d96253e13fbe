// Real-time factor of `heavesim run` with Cummins' equation (the radiation memory and the
// database's excitation), one process, one run after the other:
//   Case 1 engine-only (control.controller=none), 120 s: hull.forces pressure without a
//     database, then with one (the memory and the diffraction part added)
//   scenarios/irregular/jonswap_hs2.yaml (MPTP, 300 s, 512 wave components): hull.forces
//     pressure without a database, then hull.forces linear with one (no pressure
//     integration: the hydro update is the sum over the components)
// The database is the synthetic one of the tests (tests/hydro/synthetic_database.h), of
// the same size as a strip-theory one (120 frequencies, 9 headings), until
// hull.database: strip_theory is on main; the run is RunScenario, as `heavesim run` does it
// (CSV and summary written).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_common.h"
#include "sim/run.h"
#include "tests/hydro/synthetic_database.h"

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

double Timed(const Scenario& s, std::shared_ptr<const HydroDatabase> db) {
  const auto dir = std::filesystem::temp_directory_path() / "heavesim_bench_cummins";
  RunOptions options;
  options.out_dir = dir.string();
  options.hydro_database = std::move(db);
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

std::shared_ptr<const HydroDatabase> DatabaseFor(const Scenario& s) {
  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  return std::make_shared<HydroDatabase>(testing_db::BoxDatabase(hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2).db);
}

void Report(const char* what, double simulated_s, double wall_s) {
  std::printf("%-52s %7.3f s wall, %5.0fx real time\n", what, wall_s, simulated_s / wall_s);
}

}  // namespace

int main() {
  // Case 1, engine only
  const Scenario case1 = Load("scenarios/paper/case1.yaml", {"duration_s=120", "control.controller=none"});
  Scenario case1_db = case1;
  // what the loader does for hull.database: the ratios' damping gives way to the memory
  case1_db.hull.heave_damping_ratio = case1_db.hull.roll_damping_ratio = case1_db.hull.pitch_damping_ratio = 0.0;
  const auto db1 = DatabaseFor(case1_db);
  Report("case1 engine-only, pressure, no database", 120, Timed(case1, nullptr));
  Report("case1 engine-only, pressure + database (memory, diffraction)", 120, Timed(case1_db, db1));

  // JONSWAP Hs 2 m, MPTP: the linear model
  const Scenario jonswap = Load("scenarios/irregular/jonswap_hs2.yaml", {});
  // hull.forces linear needs hull.database at the loader: set here with the database
  Scenario jonswap_linear = jonswap;
  jonswap_linear.hull.forces = HullForceModel::kLinear;
  jonswap_linear.hull.heave_damping_ratio = jonswap_linear.hull.roll_damping_ratio =
      jonswap_linear.hull.pitch_damping_ratio = 0.0;
  const auto db2 = DatabaseFor(jonswap_linear);
  Report("jonswap_hs2 (mptp), pressure, no database", jonswap.duration_s, Timed(jonswap, nullptr));
  Report("jonswap_hs2 (mptp), linear + database", jonswap_linear.duration_s, Timed(jonswap_linear, db2));
  return 0;
}
