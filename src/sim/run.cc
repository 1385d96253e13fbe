#include "sim/run.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "sim/recorder.h"
#include "sim/simulation.h"

namespace heavesim {

nlohmann::ordered_json ScenarioIdentity(const Scenario& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["source"] = s.source_path;
  j["content_hash"] = s.content_hash;
  j["seed"] = s.seed;
  j["duration_s"] = s.duration_s;
  j["physics_rate_hz"] = s.physics.rate_hz;
  return j;
}

std::string NonFiniteQuantity(const EngineState& e) {
  auto finite = [](const Vec3& v) { return v.allFinite(); };
  if (!finite(e.hull_cog.position_m)) return "hull position";
  if (!e.hull_cog.orientation.coeffs().allFinite()) return "hull orientation";
  if (!finite(e.hull_twist.linear_mps) || !finite(e.hull_twist.angular_rad_s)) return "hull velocity";
  if (!finite(e.load.position_m)) return "load position";
  if (!finite(e.load_twist.linear_mps)) return "load velocity";
  if (!std::isfinite(e.rope_length_m)) return "rope length";
  if (!std::isfinite(e.rope_tension_N)) return "rope tension";
  return "";
}

namespace {
nlohmann::ordered_json StatsJson(const RunningStats& s) {
  return {{"std", s.stddev()}, {"mean", s.mean()}, {"min", s.min()}, {"max", s.max()}, {"max_abs", s.max_abs()}};
}
}  // namespace

int RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  EnsureDirectory(options.out_dir);
  const std::filesystem::path dir(options.out_dir);

  Simulation sim(scenario);
  CsvWriter timeseries((dir / "timeseries.csv").string(), TimeseriesColumns());
  const long total_steps = std::lround(scenario.duration_s * scenario.physics.rate_hz);
  const long output_every = std::max(1L, std::lround(scenario.physics.rate_hz / scenario.physics.output_rate_hz));

  RunningStats load_heave, tip_heave, hull_heave, tension, alpha, beta, waves;
  CsvLine line;
  auto record = [&](const SimSample& s) {
    line.clear();
    AppendTimeseriesRow(s, line);
    timeseries.Write(line);
    load_heave.Add(s.load_heave_m);
    tip_heave.Add(s.boom_tip_heave_m);
    hull_heave.Add(s.hull_heave_m);
    tension.Add(s.engine.rope_tension_N);
    alpha.Add(s.swing.alpha_rad);
    beta.Add(s.swing.beta_rad);
    waves.Add(s.wave_elevation_m);
  };
  record(sim.Sample());

  RunFault fault;
  for (long k = 1; k <= total_steps; ++k) {
    sim.Step();
    const std::string bad = NonFiniteQuantity(sim.engine_state());
    if (!bad.empty()) {
      fault = {true, bad + " became NaN or inf at t = " + std::to_string(sim.time_s()) + " s (step " +
                         std::to_string(k) + ")"};
      break;
    }
    if (k % output_every == 0) {
      record(sim.Sample());
      if (options.progress) options.progress(sim.time_s(), scenario.duration_s);
    }
  }
  timeseries.Close();

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::ordered_json summary;
  summary["scenario"] = ScenarioIdentity(scenario);
  summary["status"] = fault.failed ? "failed" : "ok";
  if (fault.failed) summary["reason"] = fault.reason;
  summary["steps"] = sim.steps();
  summary["simulated_s"] = sim.time_s();
  summary["output_rows"] = load_heave.count();
  const HullModel& hull = sim.hull();
  const double g = scenario.sea.gravity_mps2;
  summary["hull"] = {
      {"mass_kg", hull.mass_kg},
      {"equilibrium_draft_m", hull.equilibrium_draft_m},
      {"heave_natural_period_s", 2 * kPi * std::sqrt((hull.mass_kg + hull.added_mass_kg.z()) / hull.heave_stiffness_Npm)},
      {"roll_natural_period_s", 2 * kPi * std::sqrt((hull.inertia_kgm2.x() + hull.added_inertia_kgm2.x()) / hull.roll_stiffness_Nmprad)},
      {"pitch_natural_period_s", 2 * kPi * std::sqrt((hull.inertia_kgm2.y() + hull.added_inertia_kgm2.y()) / hull.pitch_stiffness_Nmprad)}};
  summary["pendulum_period_s"] = 2 * kPi * std::sqrt(scenario.rope.length_m / g);
  summary["load_heave_m"] = StatsJson(load_heave);
  summary["boom_tip_heave_m"] = StatsJson(tip_heave);
  summary["hull_heave_m"] = StatsJson(hull_heave);
  summary["wave_elevation_m"] = StatsJson(waves);
  summary["rope_tension_N"] = StatsJson(tension);
  summary["alpha_max_abs_deg"] = RadToDeg(alpha.max_abs());
  summary["beta_max_abs_deg"] = RadToDeg(beta.max_abs());
  // wall-clock figures vary run to run: kept in their own block so the rest is byte-stable
  summary["timing"] = {{"wall_time_s", wall_s}, {"real_time_factor", sim.time_s() / std::max(wall_s, 1e-9)}};
  WriteJson((dir / "summary.json").string(), summary);
  return fault.failed ? 3 : 0;
}

}  // namespace heavesim
