#include "sim/winch_loop.h"

#include <cmath>

#include "common/random.h"
#include "plugin/builtin/builtin_winch.h"
#include "scenario/scenario_loader.h"
#include "sim/model.h"
#include "sim/recorder.h"

namespace heavesim {

// the GNSS height of a gnss_aided MRU, a stream named like those of common/random.h
constexpr std::string_view kMruGnssStream = "sensors.mru.gnss";

namespace {

SensorChannelParams Channel(const SensorsParams& s, double sigma) {
  SensorChannelParams p;
  p.rate_hz = s.rate_hz;
  p.delay_s = s.delay_s;
  p.noise_sigma = sigma;
  p.dropouts = s.dropouts;
  p.delay_changes = s.delay_changes;
  return p;
}

// the heave channel carries the MRU's latency on top of the transport delay
SensorChannelParams HeaveChannel(const SensorsParams& s, double sigma) {
  SensorChannelParams p = Channel(s, sigma);
  const double extra_s = HeaveLatency(s) - s.delay_s;
  p.delay_s += extra_s;
  for (DelayChange& c : p.delay_changes) c.delay_s += extra_s;
  return p;
}

// the swing-angle sensor: its own noise and its delay on top of the transport delay
SensorChannelParams SwingChannel(const SensorsParams& s) {
  SensorChannelParams p = Channel(s, s.swing_noise_sigma_rad.value_or(DegToRad(s.angle_noise_sigma_deg)));
  p.delay_s += s.swing_delay_s;
  for (DelayChange& c : p.delay_changes) c.delay_s += s.swing_delay_s;
  return p;
}

double Projection(double alpha, double beta) { return std::max(0.1, std::cos(alpha) * std::cos(beta)); }

// what the preview is shifted by: the key, or the heave sensor's own latency
double AssumedLatency(const Scenario& s) { return s.predict.latency_s.value_or(HeaveLatency(s.sensors)); }

double HeaveNoiseSigma(const Scenario& s, double passive_heave_std_m) {
  return std::max(s.sensors.noise_sigma_m, s.sensors.noise_fraction * passive_heave_std_m);
}

std::unique_ptr<WinchPlugin> MakePlugin(const Scenario& s, const InitialRope& initial) {
  if (s.control.mode == WinchMode::kPlugin) {
    auto plugin = WinchPlugin::Load(s.control.plugin_path);
    plugin->Init(WinchConfigYaml(s), s.seed, initial.length_m, initial.tension_N);
    return plugin;
  }
  auto plugin = WinchPlugin::FromTable(BuiltinWinchTable());
  const BuiltinWinchConfig config{s.drive, s.control.controller, s.seed};
  plugin->InitWith([&](void* state, char* error, std::size_t error_bytes) {
    return InitBuiltinWinch(state, config, initial.length_m, initial.tension_N, error, error_bytes);
  });
  return plugin;
}

std::optional<DrumDef> DrumOf(const WinchPlugin& plugin) {
  const auto d = plugin.Drum();
  if (!d) return std::nullopt;
  return DrumDef{d->reflected_inertia_kg, d->reflected_damping_Nspm};
}

}  // namespace

double TrueReference(const EngineState& e, double setpoint_z_m, double stretch_factor) {
  const SwingAngles a = SwingAnglesFromRope(e.load.position_m - e.boom_tip_m);
  return (e.boom_tip_m.z() - setpoint_z_m) / Projection(a.alpha_rad, a.beta_rad) / stretch_factor;
}

double StaticStretchFactor(const Scenario& s) {
  const double ea = s.rope.axial_stiffness_N;
  return ea > 0.0 ? 1.0 + s.payload.mass_kg * s.sea.gravity_mps2 / ea : 1.0;
}

WinchLoop::WinchLoop(const Scenario& s, const RecordedReference* recorded, double passive_heave_std_m,
                     const InitialRope& initial, const RateTable& rates)
    // every random source from the scenario seed, one named stream per channel
    // (docs/design.md, Seeded random streams)
    : scenario_(s),
      plugin_(MakePlugin(s, initial)),
      heave_(HeaveChannel(s.sensors, HeaveNoiseSigma(s, passive_heave_std_m)), StreamKey(s.seed, streams::kSensorsHeave)),
      alpha_(SwingChannel(s.sensors), StreamKey(s.seed, streams::kSensorsAlpha)),
      beta_(SwingChannel(s.sensors), StreamKey(s.seed, streams::kSensorsBeta)),
      metrics_(plugin_->telemetry_names(), HostLimits(s.control), s.control.period_s),
      control_every_(rates.control_every),
      dt_(rates.physics_dt_s),
      stretch_factor_(StaticStretchFactor(s)),
      drum_(DrumOf(*plugin_)) {
  if (s.sensors.heave_model == HeaveModel::kMru)
    mru_ = std::make_unique<Mru>(s.sensors.mru, StreamKey(s.seed, streams::kSensorsMruAccelerometer),
                                 StreamKey(s.seed, streams::kSensorsMruGyro), StreamKey(s.seed, kMruGnssStream));
  heave_noise_sigma_m_ = HeaveNoiseSigma(s, passive_heave_std_m);
  delay_at_end_s_ = s.sensors.delay_s;
  for (const auto& c : s.sensors.delay_changes)
    if (c.at_s <= s.duration_s) delay_at_end_s_ = c.delay_s;
  // the predictor previews from the time its measurement refers to; behind the latency
  // shift the controller's preview starts now (predict.latency_s)
  const int horizon = PreviewHorizon(s.control.controller);
  const double latency_s = AssumedLatency(s);
  const int inner_horizon = ShiftedPreviewLength(horizon, latency_s / s.control.period_s) - 1;
  if (s.predict.kind == PredictorKind::kOracle) {
    predictor_ = MakeOraclePredictor(recorded, s.control.period_s, s.predict.oracle_offset_s);
  } else if (s.predict.kind == PredictorKind::kHarmonic) {
    predictor_ = MakeHarmonicPredictor(s.predict, s.control.period_s);
  } else if (s.predict.kind == PredictorKind::kCombined) {
    predictor_ = MakeCombinedPredictor(s.predict, s.control.period_s, inner_horizon);
  } else {
    predictor_ = MakeArPredictor(s.predict, s.control.period_s);
  }
  if (latency_s > 0.0)
    predictor_ = MakeLatencyCompensated(std::move(predictor_), latency_s, s.control.period_s, horizon);
  preview_.assign(static_cast<std::size_t>(PreviewHorizon(s.control.controller)) + 1, initial.length_m);
}

WinchLoop::~WinchLoop() = default;

hs_winch_command WinchLoop::Command(const EngineState& e, const PayoutState& payout, double setpoint_z_m) {
  const double t = e.time_s;
  const SwingAngles swing = SwingAnglesFromRope(e.load.position_m - e.boom_tip_m);
  // the sensors run every step (they keep their own sample clocks)
  const double tip_z = heave_.Measure(t, mru_ ? MruTipZ(e) : e.boom_tip_m.z());
  const double alpha = alpha_.Measure(t, swing.alpha_rad);
  const double beta = beta_.Measure(t, swing.beta_rad);

  hs_winch_measurements m{};
  m.control_due = RateTable::Due(e.steps, control_every_) ? 1 : 0;
  if (m.control_due) {
    measured_reference_m_ = (tip_z - setpoint_z_m) / Projection(alpha, beta) / stretch_factor_;
    predictor_->Observe(t, measured_reference_m_);
    predictor_->Predict(static_cast<int>(preview_.size()) - 1, preview_.data());
    const double err = preview_.front() - TrueReference(e, setpoint_z_m, stretch_factor_);
    preview_sq_sum_ += err * err;
    ++preview_n_;
  }
  m.time_s = t;
  m.dt_s = dt_;
  m.rope_tension_N = e.rope_tension_N;
  m.rope_length_m = e.rope_length_m;
  for (int i = 0; i < 3; ++i) {
    m.hull_position_m[i] = e.hull_cog.position_m[i];
    m.hull_velocity_mps[i] = e.hull_twist.linear_mps[i];
    m.boom_tip_m[i] = e.boom_tip_m[i];
    m.boom_tip_velocity_mps[i] = e.boom_tip_velocity_mps[i];
    m.load_position_m[i] = e.load.position_m[i];
  }
  m.boom_tip_m[2] = tip_z;
  const Vec3 rpy = RollPitchYaw(e.hull_cog.orientation);
  for (int i = 0; i < 3; ++i) m.hull_roll_pitch_yaw_rad[i] = rpy[i];
  m.alpha_rad = alpha;
  m.beta_rad = beta;
  m.control_period_s = scenario_.control.period_s;
  m.reference_length_m = preview_.data();
  m.reference_count = static_cast<int>(preview_.size());
  m.payout_length_m = payout.length_m;
  m.payout_rate_mps = payout.rate_mps;
  m.drum_paid_out_m = e.winch_length_m;
  m.drum_rate_mps = e.winch_rate_mps;

  hs_winch_command cmd{e.winch_length_m, 0.0, 0.0};
  if (!plugin_->Step(m, cmd)) throw std::runtime_error(plugin_->name() + ": plugin asked to stop at t = " + std::to_string(t) + " s");
  return cmd;
}

double WinchLoop::MruTipZ(const EngineState& e) {
  if (!mru_mounted_) {
    mru_cog_z0_m_ = e.hull_cog.position_m.z();
    mru_attitude0_ = e.hull_cog.orientation;
    mru_tip_body_m_ = mru_attitude0_.conjugate() * (e.boom_tip_m - e.hull_cog.position_m);
    mru_mounted_ = true;
  }
  // the gyro turns with the hull: its axes are the body's
  const Vec3 rate_body = e.hull_cog.orientation.conjugate() * e.hull_twist.angular_rad_s;
  const MruReading r = mru_->Measure(
      e.time_s, {e.hull_acceleration_mps2.z(), rate_body.x(), rate_body.y(), e.hull_cog.position_m.z() - mru_cog_z0_m_});
  // the tip from the CoG's heave and the attitude: the mean attitude turned by the
  // measured small rotation (roll, pitch about the body axes)
  const Vec3 turn(r.roll_rad, r.pitch_rad, 0.0);
  const double angle = turn.norm();
  const Quat attitude =
      angle > 0.0 ? mru_attitude0_ * Quat(Eigen::AngleAxisd(angle, turn / angle)) : mru_attitude0_;
  return mru_cog_z0_m_ + r.heave_m + (attitude * mru_tip_body_m_).z();
}

void WinchLoop::AccumulateTelemetry(bool control_due, double dt_s, DriveMetrics::Sums& sums) {
  metrics_.Add(plugin_->Telemetry(), control_due, dt_s, sums);
}

nlohmann::ordered_json WinchLoop::SensorReport() const {
  return {{"heave_noise_sigma_m", heave_noise_sigma_m_},
          {"dropped_samples", heave_.dropped_samples()},
          {"dropouts", scenario_.sensors.dropouts.size()},
          {"delay_changes", scenario_.sensors.delay_changes.size()},
          {"delay_s_at_end", delay_at_end_s_},
          {"preview_shift_s", AssumedLatency(scenario_)}};
}

double WinchLoop::preview_rms_error_m() const { return preview_n_ ? std::sqrt(preview_sq_sum_ / double(preview_n_)) : 0.0; }

void WinchLoop::SaveState(StateWriter& out) const {
  out.Tag(0x57494e31);  // "WIN1"
  heave_.SaveState(out);
  alpha_.SaveState(out);
  beta_.SaveState(out);
  if (mru_) {
    mru_->SaveState(out);
    out.Put(mru_mounted_);
    out.Put(mru_cog_z0_m_);
    out.Put(mru_attitude0_);
    out.Put(mru_tip_body_m_);
  }
  predictor_->SaveState(out);
  out.PutVector(preview_);
  out.Put(measured_reference_m_);
  out.Put(preview_sq_sum_);
  out.Put(preview_n_);
  out.PutString(plugin_->name());
  out.Put(plugin_->state_format_version());
  out.PutBytes(plugin_->SaveState());
}

void WinchLoop::LoadState(StateReader& in) {
  in.ExpectTag(0x57494e31, "the winch loop");
  heave_.LoadState(in);
  alpha_.LoadState(in);
  beta_.LoadState(in);
  if (mru_) {
    mru_->LoadState(in);
    in.Get(mru_mounted_);
    in.Get(mru_cog_z0_m_);
    in.Get(mru_attitude0_);
    in.Get(mru_tip_body_m_);
    if (!std::isfinite(mru_cog_z0_m_) || !mru_attitude0_.coeffs().allFinite() || !mru_tip_body_m_.allFinite() ||
        std::abs(mru_attitude0_.norm() - 1.0) > 1e-6)
      throw StateError("checkpoint state: the MRU's mounting is not finite or not a rotation");
  }
  predictor_->LoadState(in);
  in.GetVectorOfSize(preview_, "the preview horizon");
  in.Get(measured_reference_m_);
  in.Get(preview_sq_sum_);
  in.Get(preview_n_);
  if (preview_n_ < 0) throw StateError("checkpoint state: preview count " + std::to_string(preview_n_) + " < 0");
  for (const double v : preview_)
    if (!std::isfinite(v)) throw StateError("checkpoint state: a preview value is " + std::to_string(v) + ", not finite");
  if (!std::isfinite(measured_reference_m_) || !(preview_sq_sum_ >= 0.0) || !std::isfinite(preview_sq_sum_))
    throw StateError("checkpoint state: the measured reference or the preview's error sum is not finite");
  const std::string name = in.GetString();
  const auto format = in.Get<std::uint32_t>();
  if (name != plugin_->name() || format != plugin_->state_format_version())
    throw StateError("checkpoint was written by winch plugin " + name + " (state format " + std::to_string(format) +
                     "), this run uses " + plugin_->name() + " (state format " +
                     std::to_string(plugin_->state_format_version()) + ")");
  // a plugin that refuses its bytes refuses the state (Python's Data.restore: StateError)
  try {
    plugin_->RestoreState(in.GetBytes());
  } catch (const PluginError& e) {
    throw StateError(e.what());
  }
}

}  // namespace heavesim
