#include "sim/captive.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <vector>

#include "hydro/hull_forces.h"
#include "sea/wave_field.h"
#include "sim/recorder.h"
#include "sim/data.h"
#include "sim/run.h"
#include "sim/step.h"

namespace heavesim {

namespace {
constexpr const char* kNames[6] = {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"};
}

CaptiveResult RunCaptiveTest(const Scenario& scenario, const std::string& out_dir) {
  EnsureDirectory(out_dir);
  const double rho = scenario.sea.water_density_kgpm3, g = scenario.sea.gravity_mps2;
  // the same Step as every run, with the hull held at its still-water equilibrium and
  // the winch on its pay-out profile; the hull forces are read at each hydro update
  Scenario held = scenario;
  held.physics.fixed_hull = true;
  CompileOptions options;
  options.force_passive = true;
  options.hull_at_still_water_equilibrium = true;
  const auto model = CompileModel(held, options);
  const WaveField& waves = model->waves;
  const HullModel& hull = model->hull;
  const WaveField still = WaveField::FromComponents({}, rho, g);
  const auto still_forces = MakeHullForces(scenario.hull, hull, still);
  const Pose pose = model->initial_pose;
  const Wrench rest = still_forces->Compute(pose, 0.0);

  const std::filesystem::path dir(out_dir);
  CsvWriter csv((dir / "forces.csv").string(),
                {"time_s", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm", "wave_elevation_m"});

  // regular sea: project onto the wave frequency over whole periods after the ramp
  const bool regular = scenario.sea.model == SeaModel::kRegular;
  const auto& components = waves.ComponentsAt(scenario.duration_s);
  const double omega = regular && !components.empty() ? components.front().omega_rad_s : 0.0;
  const double fit_start = scenario.sea.ramp_s;
  double fit_end = scenario.duration_s;
  if (omega > 0) {
    const double period = 2 * kPi / omega;
    fit_end = fit_start + std::floor((scenario.duration_s - fit_start) / period) * period;
  }
  const double dt = model->rates.hydro_every * model->rates.physics_dt_s;
  double c[6] = {}, s[6] = {}, sum[6] = {}, sum_sq[6] = {};
  long fit_n = 0;
  CsvLine line;
  // one row per hydro update: the wave part of the wrench the step applied
  struct Rows final : RunObserver {
    std::function<void(double, const Wrench&)> take;
    long updates = 0;
    void OnStep(const Model& m, const Data& d) override {
      if (d.hydro.updates == updates) return;
      updates = d.hydro.updates;
      take(d.time_s() - m.rates.physics_dt_s, d.hydro.last);
    }
  } rows;
  rows.take = [&](double t, const Wrench& w) {
    double v[6];
    for (int i = 0; i < 3; ++i) {
      v[i] = w.force_N[i] - rest.force_N[i];
      v[i + 3] = w.moment_Nm[i] - rest.moment_Nm[i];
    }
    line.clear();
    line << t;
    for (double x : v) line << x;
    line << waves.Elevation(pose.position_m.x(), pose.position_m.y(), t);
    csv.Write(line);
    if (t >= fit_start && t < fit_end - 0.5 * dt) {
      for (int i = 0; i < 6; ++i) {
        c[i] += v[i] * std::cos(omega * t);
        s[i] += v[i] * std::sin(omega * t);
        sum[i] += v[i];
        sum_sq[i] += v[i] * v[i];
      }
      ++fit_n;
    }
  };
  Data data(*model);
  // the last update at t = duration is one step past the run: take the run one step on
  const RunOutcome outcome = Run(*model, data, &rows, model->rates.total_steps + 1);
  csv.Close();

  CaptiveResult result;
  result.exit_code = ExitCodeOf(outcome);
  nlohmann::ordered_json amplitudes;
  // a run that stopped early has no amplitudes: a part of the fit window is no result
  for (int i = 0; i < 6; ++i) {
    if (fit_n == 0 || outcome.faulted) break;
    if (omega > 0) {
      result.amplitude[i] = 2.0 / double(fit_n) * std::hypot(c[i], s[i]);
    } else {
      const double mean = sum[i] / double(fit_n);
      result.amplitude[i] = std::sqrt(2.0 * std::max(0.0, sum_sq[i] / double(fit_n) - mean * mean));
    }
    amplitudes[kNames[i]] = result.amplitude[i];
  }
  nlohmann::ordered_json summary;
  summary["scenario"] = ScenarioIdentity(scenario);
  AddOutcome(outcome, model->limits.mbl_N, &summary);
  summary["force_model"] = scenario.hull.forces == HullForceModel::kPressure ? "pressure" : "paper";
  summary["pose"] = "held at the still-water equilibrium";
  summary["amplitude_definition"] = omega > 0 ? "first harmonic at the wave frequency, whole periods after the ramp"
                                              : "sqrt(2) x standard deviation after the ramp";
  summary["amplitudes"] = amplitudes;
  if (omega > 0 && hull.length_m > 0 && !outcome.faulted) {
    // the box's closed form is deep-water in its decay (hydro/paper_forces.cc says what
    // that is at finite depth); k is the component's own
    const auto& wave = components.front();
    const double heading = wave.direction_rad;  // hull at rest is aligned with world x
    result.closed_form_heave_amplitude_N = BoxHeaveForceAmplitude(
        rho, g, wave.amplitude_m, wave.wavenumber_rad_m, hull.equilibrium_draft_m, hull.length_m, hull.beam_m, heading);
    summary["closed_form_heave_amplitude_N"] = result.closed_form_heave_amplitude_N;
    summary["heave_amplitude_ratio"] = result.amplitude[2] / result.closed_form_heave_amplitude_N;
  }
  WriteJson((dir / "summary.json").string(), summary);
  return result;
}

}  // namespace heavesim
