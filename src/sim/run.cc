#include "sim/run.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "sim/fault_monitor.h"
#include "sim/metrics.h"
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

long OutputEvery(const Scenario& s) {
  return std::max(1L, std::lround(s.physics.rate_hz / s.physics.output_rate_hz));
}

// The passive pre-run of a driven scenario: the same sea and seed, the winch following
// only the pay-out profile. It gives h of Formula (41) and the oracle's record.
struct PassiveRun {
  PassiveRecord record;
  PassiveStats stats;
};

PassiveRun RunPassive(const Scenario& scenario) {
  PassiveRun out;
  SimulationOptions options;
  options.force_passive = true;
  Simulation sim(scenario, options);
  const long total = std::lround(scenario.duration_s * scenario.physics.rate_hz);
  const long control_every = std::max(1L, std::lround(scenario.control.period_s * scenario.physics.rate_hz));
  const long output_every = OutputEvery(scenario);
  RunningStats reference;
  for (long k = 0;; ++k) {
    if (k % control_every == 0 || k % output_every == 0) {
      const SimSample s = sim.Sample();
      if (k % control_every == 0) {
        out.record.reference_m.push_back(s.reference_m);
        reference.Add(s.reference_m);
      }
      if (k % output_every == 0) {
        out.stats.load_error_m.Add(s.load_error_m);
        out.stats.boom_tip_heave_m.Add(s.boom_tip_heave_m);
      }
    }
    if (k == total) break;
    sim.Step();
    if (!CheckState(sim.engine_state(), FaultLimitsFor(scenario)).empty()) break;
  }
  // a preview past the end of the run is never needed beyond Np periods: hold the last
  out.record.reference_std_m = reference.stddev();
  return out;
}

std::vector<std::string> Columns(const Simulation& sim) {
  std::vector<std::string> columns = TimeseriesColumns();
  for (const char* c : {"setpoint_z_m", "load_error_m", "reference_m"}) columns.push_back(c);
  if (WinchLoop* loop = sim.winch_loop()) {
    columns.push_back("measured_reference_m");
    columns.push_back("predicted_reference_m");
    for (const auto& name : loop->telemetry_names())
      if (name.rfind("timing_", 0) != 0) columns.push_back(name);  // wall-clock: summary only
  }
  return columns;
}

void AppendRow(Simulation& sim, const SimSample& s, CsvLine& line) {
  AppendTimeseriesRow(s, line);
  line << s.setpoint_z_m << s.load_error_m << s.reference_m;
  if (WinchLoop* loop = sim.winch_loop()) {
    line << s.measured_reference_m << s.predicted_reference_m;
    const auto& names = loop->telemetry_names();
    const auto& values = loop->Telemetry();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind("timing_", 0) != 0) line << values[i];
  }
}

// Slack and snap: a rope that goes slack when a crest lifts the load and then snaps
// taut again; the snap load is the peak tension in the second after re-tautening.
class RopeEvents {
 public:
  void Add(const EngineState& e) {
    const bool slack = e.rope_tension_N <= 0.0;
    if (slack && !slack_) ++slack_events_;
    if (slack) slack_time_s_ += dt(e);
    if (!slack && slack_) snap_until_s_ = e.time_s + 1.0;
    if (e.time_s <= snap_until_s_) snap_peak_N_ = std::max(snap_peak_N_, e.rope_tension_N);
    slack_ = slack;
    last_t_ = e.time_s;
  }
  nlohmann::ordered_json Json() const {
    return {{"slack_events", slack_events_}, {"slack_time_s", slack_time_s_}, {"snap_peak_tension_N", snap_peak_N_}};
  }

 private:
  double dt(const EngineState& e) const { return last_t_ < 0 ? 0.0 : e.time_s - last_t_; }
  bool slack_ = false;
  long slack_events_ = 0;
  double slack_time_s_ = 0.0, snap_until_s_ = -1.0, snap_peak_N_ = 0.0, last_t_ = -1.0;
};

long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kB on Linux
}

}  // namespace

int RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const bool driven = scenario.control.mode != WinchMode::kPassive;

  // the passive pre-run first (a driven scenario needs its h and its oracle record)
  std::optional<PassiveRun> passive;
  if (driven) passive = RunPassive(scenario);

  SimulationOptions sim_options;
  sim_options.passive = passive ? &passive->record : nullptr;
  sim_options.plugin_config = scenario.resolved_yaml;
  Simulation sim(scenario, sim_options);

  EnsureDirectory(options.out_dir);
  const std::filesystem::path dir(options.out_dir);
  // the resolved scenario beside the results: the run can be re-made, and rendered
  WriteFileAtomically((dir / "scenario.yaml").string(), scenario.resolved_yaml);
  CsvWriter timeseries((dir / "timeseries.csv").string(), Columns(sim));
  const long total_steps = std::lround(scenario.duration_s * scenario.physics.rate_hz);
  const long output_every = OutputEvery(scenario);
  const long control_every = std::max(1L, std::lround(scenario.control.period_s * scenario.physics.rate_hz));
  std::optional<DriveMetrics> drive;
  if (WinchLoop* loop = sim.winch_loop())
    drive.emplace(loop->telemetry_names(), scenario.control.speed_max_mps, scenario.control.increment_max_mps);

  RunningStats load_heave, tip_heave, hull_heave, tension, alpha, beta, waves, error, drift;
  const Vec3 hull_start = sim.engine_state().hull_cog.position_m;
  CsvLine line;
  auto record = [&](const SimSample& s) {
    line.clear();
    AppendRow(sim, s, line);
    timeseries.Write(line);
    load_heave.Add(s.load_heave_m);
    tip_heave.Add(s.boom_tip_heave_m);
    hull_heave.Add(s.hull_heave_m);
    tension.Add(s.engine.rope_tension_N);
    alpha.Add(s.swing.alpha_rad);
    beta.Add(s.swing.beta_rad);
    waves.Add(s.wave_elevation_m);
    error.Add(s.load_error_m);
    drift.Add((s.engine.hull_cog.position_m - hull_start).head<2>().norm());
  };
  record(sim.Sample());

  const FaultLimits limits = FaultLimitsFor(scenario);
  RopeEvents rope;
  RunFault fault;
  for (long k = 1; k <= total_steps; ++k) {
    try {
      sim.Step();
    } catch (const std::runtime_error& e) {
      fault = {true, e.what()};
      break;
    }
    const EngineState& e = sim.engine_state();
    const std::string bad = CheckState(e, limits);
    if (!bad.empty()) {
      fault = {true, bad};
      record(sim.Sample());  // the state that tripped the check, for the post-mortem
      break;
    }
    rope.Add(e);
    if (options.on_step) options.on_step(sim);
    if (drive) drive->Add(sim.winch_loop()->Telemetry(), (k - 1) % control_every == 0, sim.dt_s());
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
  summary["hull_drift_max_m"] = drift.max();  // horizontal distance from the start
  summary["alpha_max_abs_deg"] = RadToDeg(alpha.max_abs());
  summary["beta_max_abs_deg"] = RadToDeg(beta.max_abs());
  if (driven) {
    WinchLoop* loop = sim.winch_loop();
    const double std_d = error.stddev();
    const double std_h = passive->stats.load_error_m.stddev();
    const double std_h_ship = passive->stats.boom_tip_heave_m.stddev();
    nlohmann::ordered_json c;
    c["winch"] = loop->plugin_name();
    c["controller"] = scenario.control.mode == WinchMode::kBuiltin ? ControllerKindName(scenario.control.controller.kind) : "plugin";
    c["predictor"] = loop->predictor_name();
    c["preview_rms_error_m"] = loop->preview_rms_error_m();
    c["ce_percent"] = CompensationEfficiency(std_d, std_h);
    c["ce_paper_literal_percent"] = CompensationEfficiency(std_d, std_h_ship);
    c["std_d_m"] = std_d;
    c["std_h_m"] = std_h;
    c["std_h_ship_heave_m"] = std_h_ship;
    c["max_abs_d_m"] = error.max_abs();
    c["passive_max_abs_h_m"] = passive->stats.load_error_m.max_abs();
    c["drive"] = drive->Json();
    c["drive"]["motor_parameter_changes"] = scenario.drive.schedule.size();
    c["rope_tension_peak_N"] = tension.max();
    c["rope_tension_min_N"] = tension.min();
    summary["compensation"] = c;
  } else {
    summary["load_error_m"] = StatsJson(error);
  }
  summary["rope"] = rope.Json();
  if (WinchLoop* loop = sim.winch_loop()) summary["sensors"] = loop->SensorReport();
  // wall-clock figures vary run to run: kept in their own block so the rest is byte-stable
  nlohmann::ordered_json timing = {{"wall_time_s", wall_s},
                                   {"real_time_factor", sim.time_s() / std::max(wall_s, 1e-9)},
                                   {"peak_rss_kB", PeakRssKb()}};
  if (drive) timing.update(drive->TimingJson());
  summary["timing"] = timing;
  WriteJson((dir / "summary.json").string(), summary);
  return fault.failed ? 3 : 0;
}

}  // namespace heavesim
