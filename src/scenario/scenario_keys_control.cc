// The `control` and `predict` sections of the schema. The position
// controller's defaults follow from the control period and the drive
// (DefaultControllerParams, LimitsFromRope in src/control/position_controller.h); the
// keys a scenario gives are laid over them, and MakeController's own validation runs last.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "scenario/scenario_keys_sections.h"

namespace heavesim::scenario_detail {
namespace {

// particle evaluations of pso-mptp per control period: 550 x the default 30 x 61
constexpr double kMaxPsoEvaluations = 1e6;

// the loop in sim/ starts a control period on a physics step: T = n / rate, n >= 1
void CheckWholeSteps(ReadContext& ctx, double period_s, double rate_hz) {
  if (ctx.HadError("control.period_s") || ctx.HadError("physics.rate_Hz")) return;
  const double steps = period_s * rate_hz;
  if (IsWholeStepCount(steps, std::numeric_limits<double>::infinity())) return;
  const std::string step = "the physics step 1/physics.rate_Hz = " + FormatNumber(1.0 / rate_hz) +
                           " s (within 1e-9 relative)";
  if (const YNode* n = ctx.Given("control.period_s")) {
    ctx.Error(n->pos, "control.period_s",
              "must be a whole multiple of " + step + ", got " + n->text + " (" + FormatStepCount(steps) +
                  " steps)");
  } else if (const YNode* m = ctx.Given("physics.rate_Hz")) {
    ctx.Error(m->pos, "physics.rate_Hz",
              "must make control.period_s (" + FormatNumber(period_s) +
                  ") a whole multiple of the physics step 1/physics.rate_Hz (within 1e-9 "
                  "relative), got " +
                  m->text + " (" + FormatStepCount(steps) + " steps)");
  }
}

// control.controller: none or one of the built-in kinds; nullopt is none (or a bad name)
std::optional<ControllerKind> ReadControllerChoice(ReadContext& ctx, MapView& control) {
  static const ControllerKind kKinds[] = {ControllerKind::kPi, ControllerKind::kAdrc, ControllerKind::kMptp,
                                          ControllerKind::kPsoMptp, ControllerKind::kMpc};
  std::vector<std::string> names = {"none"};
  for (ControllerKind k : kKinds) names.emplace_back(ControllerKindName(k));
  const YNode* given = control.Find("controller");
  if (!given) return std::nullopt;
  const int i = ReadChoice(ctx, *given, control.KeyPath("controller"), names);
  if (i <= 0) return std::nullopt;  // none, or reported
  return kKinds[i - 1];
}

// Formula (37)'s limits, on W or on W~, and the drive's reach that caps them
void ReadLimits(ReadContext& ctx, MapView& control, const Scenario& s, ControlParams* p) {
  control.Enum("limits", &p->limit_mode,
               {{"absolute", LimitMode::kAbsolute}, {"deviation", LimitMode::kDeviation}});
  control.Number("speed_max_mps", &p->speed_max_mps, Range::Positive());
  const YNode* increment = control.Number("increment_max_mps", &p->increment_max_mps, Range::Positive());
  double acceleration = 0.0;
  if (const YNode* a = control.Number("acceleration_max_mps2", &acceleration, Range::Positive())) {
    if (increment)
      ctx.Error(a->pos, "control.acceleration_max_mps2",
                "give control.increment_max_mps (per control period) or control.acceleration_max_mps2, "
                "not both (control.increment_max_mps is at line " + std::to_string(increment->pos.line) + ")");
    else
      p->increment_max_mps = acceleration * p->period_s;
  }
  // the speed cap's default: what the drive does holding the payload (drive_params.h);
  // the acceleration has none (scenarios/README.md: the speed loop's ramp limits it already)
  if (!ctx.HadErrorIn("drive") && !ctx.HadErrorIn("payload") && !ctx.HadErrorIn("sea")) {
    const DriveReach reach = ReachOfDrive(s.drive, s.payload.mass_kg * s.sea.gravity_mps2);
    if (reach.rope_speed_mps > 0.0) p->speed_cap_mps = reach.rope_speed_mps;
  }
  control.Number("speed_cap_mps", &p->speed_cap_mps, Range::Positive());
  control.Number("acceleration_cap_mps2", &p->acceleration_cap_mps2, Range::Positive());
}

// the gain keys, laid over the defaults already in *c
void ReadGains(ReadContext& ctx, MapView& control, ControllerParams* c) {
  {
    MapView pi = control.Section("pi");
    pi.Number("kp_1ps", &c->pi.kp_1ps, Range::NonNegative());
    pi.Number("ki_1ps2", &c->pi.ki_1ps2, Range::NonNegative());
  }
  {
    MapView adrc = control.Section("adrc");
    adrc.Number("b0", &c->adrc.b0, Range::Positive());
    adrc.Number("controller_bandwidth_radps", &c->adrc.controller_bandwidth_radps,
                Range::Positive());
    adrc.Number("observer_bandwidth_radps", &c->adrc.observer_bandwidth_radps, Range::Positive());
    adrc.Number("td_bandwidth_radps", &c->adrc.td_bandwidth_radps, Range::NonNegative());
  }
  {
    MapView mptp = control.Section("mptp");
    mptp.Integer("prediction_horizon", &c->mptp.prediction_horizon, 1, 200);
    mptp.Integer("control_horizon", &c->mptp.control_horizon, 1, 200);
    CheckOrder(ctx, "control.mptp.control_horizon", c->mptp.control_horizon,
               "control.mptp.prediction_horizon", c->mptp.prediction_horizon, true);
    mptp.Number("q_weight", &c->mptp.q_weight, Range::Positive());
    mptp.Number("r_weight", &c->mptp.r_weight, Range::NonNegative());
    mptp.Enum("form", &c->mptp.form,
              {{"paper_deviation", MptpForm::kPaperDeviation}, {"hold_speed", MptpForm::kHoldSpeed}});
  }
  {
    MapView mpc = control.Section("mpc");
    mpc.Integer("prediction_horizon", &c->mpc.prediction_horizon, 1, 200);
    mpc.Integer("control_horizon", &c->mpc.control_horizon, 1, 100);
    CheckOrder(ctx, "control.mpc.control_horizon", c->mpc.control_horizon, "control.mpc.prediction_horizon",
               c->mpc.prediction_horizon, true);
    mpc.Number("q_weight", &c->mpc.q_weight, Range::Positive());
    mpc.Number("r_weight", &c->mpc.r_weight, Range::NonNegative());
    mpc.Number("speed_loop_lag_s", &c->mpc.speed_loop_lag_s, Range::NonNegative());
  }
  {
    // a swarm is allocated when the controller is built (here too, to validate it)
    MapView pso = control.Section("pso");
    pso.Integer("swarm_size", &c->pso.swarm_size, 1, 10000);
    pso.Integer("iterations", &c->pso.iterations, 0, 100000);
    pso.Number("inertia", &c->pso.inertia, Range::NonNegative());
    pso.Number("cognitive", &c->pso.cognitive, Range::NonNegative());
    pso.Number("social", &c->pso.social, Range::NonNegative());
    pso.Number("velocity_clamp", &c->pso.velocity_clamp, Range::Positive());
    pso.Number("penalty_factor", &c->pso.penalty_factor, Range{1.0, Range{}.hi, false, false});
    // the swarm runs every control period: a budget that would stall the run, not fail it
    const double evaluations =
        static_cast<double>(c->pso.swarm_size) * (static_cast<double>(c->pso.iterations) + 1.0);
    if (evaluations > kMaxPsoEvaluations && !ctx.HadErrorIn("control.pso")) {
      const YNode* at = ctx.Given("control.pso.iterations");
      const std::string key = at ? "control.pso.iterations" : "control.pso.swarm_size";
      if (!at) at = ctx.Given("control.pso.swarm_size");
      if (at)
        ctx.Error(at->pos, key,
                  "makes " + FormatWhole(evaluations) +
                      " cost evaluations per control period (swarm_size x (iterations + 1), at "
                      "most " +
                      FormatWhole(kMaxPsoEvaluations) + "), got " + at->text);
    }
  }
  {
    MapView qp = control.Section("qp");
    qp.Integer("max_iterations", &c->qp.max_iterations, 0, 1000000);
    qp.Number("dual_tolerance", &c->qp.dual_tolerance, Range::NonNegative());
  }
}

}  // namespace

void ReadControl(ReadContext& ctx, MapView& control, const Scenario& s, const Pos& fallback,
                 ControlParams* p) {
  // which winch: passive (none), a built-in controller, or a user's plugin
  const std::optional<ControllerKind> kind = ReadControllerChoice(ctx, control);
  const YNode* plugin = control.Find("plugin");
  if (plugin && plugin->IsNull()) p->plugin_path.clear();  // null drops an inherited plugin
  const bool has_plugin = plugin && !plugin->IsNull();
  if (has_plugin) {
    std::string resolved;
    if (ReadExistingFile(ctx, *plugin, "control.plugin", &resolved)) p->plugin_path = resolved;
    if (kind)
      ctx.Error(plugin->pos, "control.plugin",
                std::string("give control.plugin or a built-in control.controller (") +
                    ControllerKindName(*kind) + "), not both; set control.controller: none to "
                                                "run the plugin");
  }
  p->mode = has_plugin ? WinchMode::kPlugin : kind ? WinchMode::kBuiltin : WinchMode::kPassive;

  control.Number("period_s", &p->period_s, Range::Positive());
  CheckOrder(ctx, "control.period_s", p->period_s, "duration_s", s.duration_s, true);
  CheckWholeSteps(ctx, p->period_s, s.physics.rate_hz);
  ReadLimits(ctx, control, s, p);

  // defaults from the tuning rule at this period and the drive's speed-loop bandwidth,
  // Formula (37)'s limits in motor units through the drum and gearbox
  try {
    p->controller = DefaultControllerParams(kind.value_or(ControllerKind::kMptp), p->period_s,
                                            s.drive.speed_loop.natural_frequency_radps);
    p->controller.limits = LimitsFromRope(p->speed_max_mps, p->increment_max_mps,
                                          s.drive.winch.drum_radius_m, s.drive.winch.gear_ratio);
    const ControlLimits caps =
        LimitsFromRope(p->speed_cap_mps, p->acceleration_cap_mps2 * p->period_s,
                       s.drive.winch.drum_radius_m, s.drive.winch.gear_ratio);
    p->controller.limits.mode = p->limit_mode;
    // the mpc's model of the drive: its speed loop's reference response, a first-order
    // lag 2 zeta (1 - b) / w_n (the mean delay of (2 zeta b w_n s + w_n^2) / (s^2 + 2 zeta
    // w_n s + w_n^2), exact for b = 1 / (2 zeta)), and its ramp in motor units
    const SpeedLoopParams& sl = s.drive.speed_loop;
    p->controller.mpc.speed_loop_lag_s =
        std::max(0.0, 2.0 * sl.damping_ratio * (1.0 - sl.setpoint_weight) / sl.natural_frequency_radps);
    p->controller.mpc.ramp_rad_s2 =
        sl.max_acceleration_mps2 * s.drive.winch.gear_ratio / s.drive.winch.drum_radius_m;
    p->controller.limits.speed_cap_rad_s = caps.speed_max_rad_s;
    p->controller.limits.increment_cap_rad_s = caps.increment_max_rad_s;
  } catch (const FieldErrorException& e) {
    ReportBlockError(ctx, e.error(), "control", {}, fallback);
  }
  p->controller.seed = s.seed;
  ReadGains(ctx, control, &p->controller);

  // the controller's own validation, as the run will meet it
  if (p->mode != WinchMode::kBuiltin || ctx.HadErrorIn("control") || ctx.HadErrorIn("drive"))
    return;
  try {
    MakeController(p->controller);
  } catch (const FieldErrorException& e) {
    ReportBlockError(ctx, e.error(), "control", {}, fallback);
  }
}

void ReadPredict(ReadContext& ctx, MapView& predict, double control_period_s, PredictorParams* p) {
  predict.Enum("mode", &p->kind,
               {{"oracle", PredictorKind::kOracle},
                {"ar", PredictorKind::kAutoregressive},
                {"harmonic", PredictorKind::kHarmonic},
                {"combined", PredictorKind::kCombined}});
  predict.Integer("ar_order", &p->ar_order, 0, 64);
  predict.Number("ar_forgetting", &p->ar_forgetting, Range{0.0, 1.0, true, false});
  predict.Integer("ar_decimation", &p->ar_decimation, 1, 1000);
  predict.Number("oracle_offset_s", &p->oracle_offset_s, Range::Positive());
  predict.Enum("oracle_record", &p->oracle_record,
               {{"passive", OracleRecord::kPassive}, {"closed_loop", OracleRecord::kClosedLoop}});
  predict.Integer("oracle_iterations", &p->oracle_iterations, 1, 10);
  predict.Integer("harmonic_count", &p->harmonic_count, 1, 100);
  predict.Number("harmonic_min_radps", &p->harmonic_min_radps, Range::Positive());
  predict.Number("harmonic_max_radps", &p->harmonic_max_radps, Range::Positive());
  predict.Number("harmonic_heave_m", &p->harmonic_heave_m, Range::Positive());
  predict.Number("harmonic_coherence_s", &p->harmonic_coherence_s, Range::Positive());
  predict.Number("harmonic_noise_m", &p->harmonic_noise_m, Range::Positive());
  predict.Number("harmonic_level_rate_mps", &p->harmonic_level_rate_mps, Range::Positive());
  predict.Number("combined_memory_s", &p->combined_memory_s, Range::Positive());
  // the preview is computed that much longer (predictor.h, MakeLatencyCompensated)
  predict.Number("latency_s", &p->latency_s, Range::Closed(0.0, kMaxPreviewShift_s));
  // the oscillator bank as the predictor will check it, reported here at its key
  CheckOrder(ctx, "predict.harmonic_min_radps", p->harmonic_min_radps, "predict.harmonic_max_radps",
             p->harmonic_max_radps, false);
  const double nyquist = std::acos(-1.0) / control_period_s;
  if (p->harmonic_max_radps >= nyquist && !ctx.HadError("predict.harmonic_max_radps") &&
      !ctx.HadError("control.period_s")) {
    const YNode* at = ctx.Given("predict.harmonic_max_radps");
    if (!at) at = ctx.Given("control.period_s");
    if (at)
      ctx.Error(at->pos, at == ctx.Given("control.period_s") ? "control.period_s" : "predict.harmonic_max_radps",
                "predict.harmonic_max_radps must be below the Nyquist rate pi / control.period_s = " +
                    FormatNumber(nyquist) + " rad/s, got " + FormatNumber(p->harmonic_max_radps));
  }
}

}  // namespace heavesim::scenario_detail
