#include "sim/pendulum_check.h"

#include <cmath>
#include <filesystem>
#include <vector>

#include "pendulum/spherical_pendulum.h"
#include "sim/recorder.h"
#include "sim/run.h"
#include "sim/data.h"
#include "sim/step.h"

namespace heavesim {

namespace {

// angle rates from the rope's relative velocity: r' = L' u + L (cos b a' e_a + b' e_b)
PendulumState StateFromEngine(const EngineState& e) {
  const Vec3 r = e.load.position_m - e.boom_tip_m;
  const Vec3 r_dot = e.load_twist.linear_mps - e.boom_tip_velocity_mps;
  const SwingAngles a = SwingAnglesFromRope(r);
  const double sa = std::sin(a.alpha_rad), ca = std::cos(a.alpha_rad);
  const double sb = std::sin(a.beta_rad), cb = std::cos(a.beta_rad);
  const double length = r.norm();
  PendulumState s;
  s.alpha_rad = a.alpha_rad;
  s.beta_rad = a.beta_rad;
  s.alpha_rate_rad_s = r_dot.dot(Vec3(ca, 0, sa)) / (length * cb);
  s.beta_rate_rad_s = r_dot.dot(Vec3(-sa * sb, -cb, ca * sb)) / length;
  return s;
}

struct DiffStats {
  double sum_sq = 0.0, max_abs = 0.0, amplitude = 0.0;
  long n = 0;
  // amplitude: the engine's largest excursion from `reference`
  void Add(double engine, double analytic, double reference = 0.0) {
    const double d = engine - analytic;
    sum_sq += d * d;
    max_abs = std::max(max_abs, std::abs(d));
    amplitude = std::max(amplitude, std::abs(engine - reference));
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum_sq / double(n)) : 0.0; }
};

}  // namespace

PendulumCheckResult RunPendulumCheck(const Scenario& scenario, const std::string& out_dir,
                                     const ProgressFn& progress) {
  EnsureDirectory(out_dir);
  // the pendulum is checked on the engine alone: the winch follows the pay-out profile
  CompileOptions passive;
  passive.force_passive = true;
  const auto model = CompileModel(scenario, passive);
  Data data(*model);
  const long total_steps = model->rates.total_steps;
  const long output_every = model->rates.output_every;

  // record the suspension at every step (the analytic model's input) and the engine's
  // swing at the output rate
  struct Recorder final : RunObserver {
    std::vector<Vec3> tips;
    std::vector<double> lengths;
    std::vector<SimSample> engine_rows;
    const ProgressFn* progress = nullptr;
    void Keep(const Data& d) {
      tips.push_back(d.engine_state().boom_tip_m);
      lengths.push_back(d.engine_state().rope_length_m);
    }
    void OnStep(const Model&, const Data& d) override { Keep(d); }
    void OnOutput(const Model& m, const Data& d, const SimSample& s) override {
      engine_rows.push_back(s);
      if (*progress) (*progress)(d.time_s(), m.scenario.duration_s);
    }
  } recorder;
  recorder.progress = &progress;
  recorder.tips.reserve(total_steps + 1);
  recorder.lengths.reserve(total_steps + 1);
  const PendulumState initial = StateFromEngine(data.engine_state());
  recorder.Keep(data);
  PendulumCheckResult result;
  const RunOutcome outcome = Run(*model, data, &recorder);
  result.exit_code = ExitCodeOf(outcome);
  // the row of a faulted state has no recorded suspension, so no analytic counterpart
  while (recorder.engine_rows.size() > (recorder.tips.size() - 1) / output_every + 1) recorder.engine_rows.pop_back();
  const std::vector<Vec3>& tips = recorder.tips;
  const std::vector<double>& lengths = recorder.lengths;
  const std::vector<SimSample>& engine_rows = recorder.engine_rows;

  // a run stopped within its first steps leaves no track to integrate along: its rows
  // are written without a comparison, and summary.json says why it stopped
  const bool comparable = tips.size() >= 3;
  std::vector<PendulumState> analytic;
  if (comparable)
    analytic = IntegrateAlong(SuspensionTrack(model->rates.physics_dt_s, tips, lengths), initial,
                              scenario.sea.gravity_mps2);

  const std::filesystem::path dir(out_dir);
  CsvWriter csv((dir / "pendulum.csv").string(),
                {"time_s", "alpha_engine_rad", "alpha_analytic_rad", "beta_engine_rad", "beta_analytic_rad",
                 "load_z_engine_m", "load_z_analytic_m", "swing_heave_engine_m", "swing_heave_analytic_m"});
  DiffStats alpha, beta, load_z;
  CsvLine line;
  for (std::size_t i = 0; comparable && i < engine_rows.size(); ++i) {
    const SimSample& e = engine_rows[i];
    const std::size_t k = std::min<std::size_t>(i * output_every, analytic.size() - 1);
    const PendulumState& a = analytic[k];
    const double length = lengths[k];
    // Formula (10) plus the boom tip's own heave: the load's height in the world
    const double z_analytic = tips[k].z() - length * std::cos(a.alpha_rad) * std::cos(a.beta_rad);
    alpha.Add(e.swing.alpha_rad, a.alpha_rad);
    beta.Add(e.swing.beta_rad, a.beta_rad);
    load_z.Add(e.engine.load.position_m.z(), z_analytic, engine_rows.front().engine.load.position_m.z());
    line.clear();
    line << e.time_s << e.swing.alpha_rad << a.alpha_rad << e.swing.beta_rad << a.beta_rad
         << e.engine.load.position_m.z() << z_analytic << e.swing_heave_m
         << SwingHeave(length, a.alpha_rad, a.beta_rad);
    csv.Write(line);
  }
  csv.Close();

  result.alpha_rms_diff_rad = alpha.rms();
  result.alpha_max_diff_rad = alpha.max_abs;
  result.alpha_amplitude_rad = alpha.amplitude;
  result.beta_rms_diff_rad = beta.rms();
  result.beta_max_diff_rad = beta.max_abs;
  result.beta_amplitude_rad = beta.amplitude;
  result.load_z_rms_diff_m = load_z.rms();
  result.load_z_max_diff_m = load_z.max_abs;

  nlohmann::ordered_json summary;
  summary["scenario"] = ScenarioIdentity(scenario);
  AddOutcome(outcome, model->limits.mbl_N, &summary);
  summary["model"] = "Formula (9) re-derived, RK4 at the physics step, driven by the engine's boom tip";
  auto block = [](const DiffStats& d, const char* unit) {
    nlohmann::ordered_json j;
    j[std::string("rms_diff_") + unit] = d.rms();
    j[std::string("max_diff_") + unit] = d.max_abs;
    j[std::string("engine_amplitude_") + unit] = d.amplitude;
    j["rms_diff_over_amplitude"] = d.amplitude > 0 ? d.rms() / d.amplitude : 0.0;
    return j;
  };
  if (comparable) {
    summary["alpha"] = block(alpha, "rad");
    summary["beta"] = block(beta, "rad");
    summary["load_z"] = block(load_z, "m");
  }
  WriteJson((dir / "summary.json").string(), summary);
  return result;
}

}  // namespace heavesim
