#include "sim/run.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "engine/load_hydro.h"
#include "hydro/natural_periods.h"
#include "sim/data.h"
#include "sim/fault_monitor.h"
#include "sim/lift_summary.h"
#include "sim/metrics.h"
#include "sim/oracle_record.h"
#include "sim/recorder.h"
#include "sim/run_columns.h"
#include "sim/sizing.h"

namespace heavesim {

int ExitCodeOf(const RunOutcome& outcome) {
  if (!outcome.faulted) return 0;
  return outcome.rope_parted ? kExitRopeParted : kExitNumericalFault;
}

void AddOutcome(const RunOutcome& outcome, double mbl_N, nlohmann::ordered_json* summary) {
  nlohmann::ordered_json& j = *summary;
  j["status"] = !outcome.faulted ? "ok" : outcome.rope_parted ? "rope_parted" : "failed";
  if (!outcome.faulted) return;
  j["reason"] = outcome.reason;
  j["stopped_at_s"] = outcome.stop_time_s;
  if (outcome.rope_parted)
    j["rope_parted"] = {{"time_s", outcome.stop_time_s}, {"tension_N", outcome.tension_N}, {"mbl_N", mbl_N}};
}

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

namespace {

nlohmann::ordered_json StatsJson(const RunningStats& s) {
  return {{"std", s.stddev()}, {"mean", s.mean()}, {"min", s.min()}, {"max", s.max()}, {"max_abs", s.max_abs()}};
}

long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kB on Linux
}

// which pre-run the oracle read its future from (predict.oracle_record)
nlohmann::ordered_json OracleJson(const Model& model) {
  nlohmann::ordered_json o;
  if (!model.oracle_record) {
    o["record"] = "passive";
    return o;
  }
  const OracleRecordReport r = ReportOraclePasses(model);
  o["record"] = "closed_loop";
  o["iterations"] = r.iterations;
  o["record_change_rms_m"] = r.record_change_rms_m;
  if (!r.faults.empty()) o["pass_faults"] = r.faults;
  return o;
}

// The run command's observer: the CSV rows, the progress bar, the checkpoint, and
// whatever the caller watches.
class RunWriter final : public RunObserver {
 public:
  RunWriter(const RunOptions& options, const std::string& csv_path, Data& data)
      : options_(options) {
    if (options.write_timeseries) csv_.emplace(csv_path, RunColumns(data));
  }
  void OnStep(const Model& model, const Data& data) override {
    if (options_.observer) options_.observer->OnStep(model, data);
  }
  void OnOutput(const Model& model, const Data& data, const SimSample& s) override {
    if (!sizing_warned_ && (!model.passive || model.passive->done())) WarnSizing(model);
    if (options_.progress) options_.progress(data.time_s(), model.scenario.duration_s);
    if (options_.observer) options_.observer->OnOutput(model, data, s);
    if (!csv_) return;
    row_.clear();
    AppendRunRow(s, data, row_);
    csv_->Write(row_);
  }
  void Close() {
    if (csv_) csv_->Close();
  }
  // what the drive sizing finds the built-in drive cannot follow, from the pre-run's
  // reference: said as soon as the pre-run (maybe on another core) has ended
  void WarnSizing(const Model& model) {
    sizing_warned_ = true;
    if (!options_.warn || !model.driven || model.scenario.control.mode != WinchMode::kBuiltin) return;
    for (const std::string& w : SizeDriveForSea(model.scenario, model.passive->record()).Warnings()) options_.warn(w);
  }
  bool sizing_warned() const { return sizing_warned_; }

 private:
  const RunOptions& options_;
  std::optional<BackgroundCsvWriter> csv_;
  std::vector<double> row_;
  bool sizing_warned_ = false;
};

nlohmann::ordered_json Summary(const Model& model, const Data& data, const RunOutcome& outcome, double wall_s) {
  const Scenario& scenario = model.scenario;
  const RunStatistics& st = data.stats;
  nlohmann::ordered_json summary;
  summary["scenario"] = ScenarioIdentity(scenario);
  AddOutcome(outcome, model.limits.mbl_N, &summary);
  summary["steps"] = data.step();
  summary["simulated_s"] = data.time_s();
  summary["output_rows"] = st.load_heave_m.count();
  const HullModel& hull = model.hull;
  const double g = scenario.sea.gravity_mps2;
  // with a database, the fixed points w^2 = C / (M + A(w)) (hydro/natural_periods.h)
  const HydroDatabase* database = model.hull_database ? &model.hull_database->database : nullptr;
  const HullNaturalPeriods periods = HullNaturalPeriodsOf(hull, database);
  summary["hull"] = {
      {"mass_kg", hull.mass_kg},
      {"equilibrium_draft_m", hull.equilibrium_draft_m},
      {"heave_natural_period_s", periods.heave_s},
      {"roll_natural_period_s", periods.roll_s},
      {"pitch_natural_period_s", periods.pitch_s},
      {"roll_eddy_damping_Nms2", hull.roll_eddy_damping_Nms2}};
  if (const HullDatabaseModel* db = model.hull_database.get()) {
    // Cummins' equation: the database and what its radiation realisation reproduces of it
    // (hydro/radiation_memory.h FitErrorOf), and the A(inf) coupling the engine leaves out
    const auto per_dof = [](const Vec6& v) {
      return nlohmann::ordered_json{{"surge", v(0)}, {"sway", v(1)}, {"heave", v(2)},
                                    {"roll", v(3)},  {"pitch", v(4)}, {"yaw", v(5)}};
    };
    summary["hull"]["database"] = {
        {"source", db->database.source},
        {"frequencies", db->database.omega_rad_s.size()},
        {"radiation_memory_s", (db->kernel.samples - 1) * db->kernel.dt_s},
        {"radiation_memory_dt_s", db->kernel.dt_s},
        {"radiation_fit_error", {{"damping_max", db->fit.damping_max},
                                 {"added_mass_max", db->fit.added_mass_max},
                                 {"damping", per_dof(db->fit.damping)},
                                 {"added_mass", per_dof(db->fit.added_mass)}}},
        {"added_mass_coupling_left_out", db->added_mass_coupling_left_out},
        {"radiation_damping_passive", db->passivity.passive()},
        {"radiation_damping_worst_eigenvalue_relative", db->passivity.relative},
        {"radiation_damping_worst_eigenvalue_omega_rad_s", db->passivity.omega_rad_s}};
  }
  summary["pendulum_period_s"] = 2 * kPi * std::sqrt(scenario.rope.length_m / g);
  if (scenario.payload.hydrodynamics) {
    // the load fully under water: its added mass in the swing's inertia, its buoyancy
    // against its weight (hydro/natural_periods.h)
    const PayloadParams& load = scenario.payload;
    const double coefficient = load.added_mass_coefficient.value_or(DefaultAddedMassCoefficient(load));
    const double displaced_kg = scenario.sea.water_density_kgpm3 * PayloadVolume(load);
    summary["pendulum_period_submerged_s"] =
        PendulumPeriod(scenario.rope.length_m, load.mass_kg, coefficient * displaced_kg, displaced_kg, g);
  }
  summary["load_heave_m"] = StatsJson(st.load_heave_m);
  summary["boom_tip_heave_m"] = StatsJson(st.tip_heave_m);
  summary["hull_heave_m"] = StatsJson(st.hull_heave_m);
  summary["wave_elevation_m"] = StatsJson(st.waves_m);
  summary["rope_tension_N"] = StatsJson(st.tension_N);
  summary["hull_drift_max_m"] = st.drift_m.max();  // horizontal distance from the start
  summary["alpha_max_abs_deg"] = RadToDeg(st.alpha_rad.max_abs());
  summary["beta_max_abs_deg"] = RadToDeg(st.beta_rad.max_abs());
  const WinchLoop* loop = data.winch.get();
  if (loop) {
    const PassiveStats& passive = model.passive->stats();
    const double std_d = st.load_error_m.stddev();
    const double std_h = passive.load_error_m.stddev();
    const double std_h_ship = passive.boom_tip_heave_m.stddev();
    const ControlParams& control = scenario.control;
    nlohmann::ordered_json c;
    c["winch"] = loop->plugin_name();
    c["controller"] = control.mode == WinchMode::kBuiltin ? ControllerKindName(control.controller.kind) : "plugin";
    c["predictor"] = loop->predictor_name();
    c["preview_rms_error_m"] = loop->preview_rms_error_m();
    if (scenario.predict.kind == PredictorKind::kOracle) c["oracle"] = OracleJson(model);
    c["ce_percent"] = CompensationEfficiency(std_d, std_h);
    c["ce_paper_literal_percent"] = CompensationEfficiency(std_d, std_h_ship);
    c["ce_by_window"] = WindowedCeJson(st.load_error_by_window_m, passive.load_error_by_window_m, scenario.duration_s);
    c["std_d_m"] = std_d;
    c["std_h_m"] = std_h;
    c["std_h_ship_heave_m"] = std_h_ship;
    c["max_abs_d_m"] = st.load_error_m.max_abs();
    c["passive_max_abs_h_m"] = passive.load_error_m.max_abs();
    // Formula (37) measured by the host from the winch's paid-out length
    c["limits"] = st.winch.Json(HostLimits(control));
    c["drive"] = loop->drive_metrics().Json(st.drive);
    c["drive"]["motor_parameter_changes"] = scenario.drive.schedule.size();
    if (control.mode == WinchMode::kBuiltin) {
      // the sizing rule against this sea (sim/sizing.h), from the passive run's reference
      nlohmann::ordered_json sizing;
      const SizingReport report = SizeDriveForSea(scenario, model.passive->record());
      for (const SizingLine& l : report.lines)
        sizing[l.what] = {{"unit", l.unit},
                          {"sea_need", l.sea_need},
                          {"need_within_W_limit", l.need},
                          {"drive", l.capability},
                          {"margin", l.margin()}};
      sizing["sized_by_rule"] = report.sized();
      c["drive_sizing"] = sizing;
    }
    c["rope_tension_peak_N"] = st.tension_N.max();
    c["rope_tension_min_N"] = st.tension_N.min();
    summary["compensation"] = c;
  } else {
    summary["load_error_m"] = StatsJson(st.load_error_m);
  }
  summary["rope"] = {{"slack_events", st.rope.slack_events},
                     {"slack_time_s", st.rope.slack_time_s},
                     {"snap_peak_tension_N", st.rope.snap_peak_N}};
  {
    // what the crane holds once the load is under water: (m - rho V) g (buoyancy is only
    // applied with payload.hydrodynamics on; the figure is the payload's either way)
    const Scenario& sc = scenario;
    nlohmann::ordered_json payload;
    payload["mass_kg"] = sc.payload.mass_kg;
    payload["volume_m3"] = PayloadVolume(sc.payload);
    payload["submerged_weight_N"] =
        (sc.payload.mass_kg - sc.sea.water_density_kgpm3 * PayloadVolume(sc.payload)) * sc.sea.gravity_mps2;
    payload["hydrodynamics"] = sc.payload.hydrodynamics;
    if (sc.payload.hydrodynamics) {
      payload["added_mass_kg"] = model.engine.load_hydro.full_added_mass_kg();
      payload["drag_coefficient"] = model.engine.load_hydro.drag_coefficient;
      payload["splash_zone_time_s"] = st.splash_zone_time_s;
    }
    summary["payload"] = payload;
  }
  summary["lift"] = LiftJson(model, st);
  if (scenario.sea.depth_m) summary["seabed"] = SeabedJson(model, data);
  if (loop) summary["sensors"] = loop->SensorReport();
  // wall-clock figures vary run to run: kept in their own block so the rest is byte-stable
  nlohmann::ordered_json timing = {{"wall_time_s", wall_s},
                                   {"real_time_factor", data.time_s() / std::max(wall_s, 1e-9)},
                                   {"peak_rss_kB", PeakRssKb()}};
  if (loop) timing.update(loop->drive_metrics().TimingJson(st.drive));
  summary["timing"] = timing;
  return summary;
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  // a checkpoint of another scenario or plugin build is refused before the Model loads its plugin
  if (options.resume) CheckResumable(*options.resume, scenario);
  CompileOptions compile;
  compile.passive = options.passive;
  compile.hydro_database = options.hydro_database;
  const std::shared_ptr<const Model> model = CompileModel(scenario, compile);
  // a database (strip theory or a file) that would feed the hull energy is run, and said
  if (options.warn && model->hull_database && !model->hull_database->passivity.passive())
    options.warn(DampingPassivityWarning(model->hull_database->database, model->hull_database->passivity));
  Data data(*model);
  if (options.resume) ResumeFrom(*options.resume, *model, data);
  long checkpoint_step = -1;
  if (!options.checkpoint_path.empty()) {
    checkpoint_step = std::lround(options.checkpoint_at_s / model->rates.physics_dt_s);
    if (checkpoint_step < data.step() || checkpoint_step > model->rates.total_steps)
      throw CheckpointError("--checkpoint-at " + std::to_string(options.checkpoint_at_s) + " s is outside the run");
    if (data.winch && !data.winch->plugin().can_checkpoint())
      throw PluginError(data.winch->plugin_name() +
                        ": this winch plugin has no save_state/restore_state, so the run cannot be "
                        "checkpointed; run it without --checkpoint");
  }

  EnsureDirectory(options.out_dir);
  const std::filesystem::path dir(options.out_dir);
  // the resolved scenario beside the results: the run can be re-made, and rendered
  WriteFileAtomically((dir / "scenario.yaml").string(), scenario.resolved_yaml, Durability::kRenamed);
  RunWriter writer(options, (dir / "timeseries.csv").string(), data);
  RunOutcome outcome;
  if (checkpoint_step >= 0) {
    outcome = Run(*model, data, &writer, checkpoint_step);
    if (!outcome.faulted) WriteCheckpoint(options.checkpoint_path, *model, data);
  }
  if (!outcome.faulted) outcome = Run(*model, data, &writer);
  writer.Close();
  if (!writer.sizing_warned()) writer.WarnSizing(*model);
  // CE and the oracle read the passive pre-run to its end: one that a fault stopped
  // leaves this run without its reference
  if (!outcome.faulted && model->passive && !model->passive->stopped_by().empty())
    outcome = {true, "the passive pre-run (the reference of CE and the oracle) stopped: " + model->passive->stopped_by(),
               false, data.time_s(), data.engine_state().rope_tension_N};

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  RunResult result;
  result.fault = {outcome.faulted, outcome.reason};
  result.exit_code = ExitCodeOf(outcome);
  result.summary = Summary(*model, data, outcome, wall_s);
  result.passive = model->passive;
  // where the passive pre-run came from: made for this run, or handed in (compare's
  // controllers of one scenario, a campaign's cases of one sea); timing, like the rest of
  // this block, is not part of what a run must reproduce
  if (model->passive) result.summary["timing"]["passive_pre_run"] = options.passive ? "shared" : "own";
  WriteJson((dir / "summary.json").string(), result.summary);
  return result;
}

}  // namespace heavesim
