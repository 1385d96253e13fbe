// The winch in the loop: sensors -> predictor -> winch plugin (drive + controller).
// Every physics step it measures the engine's state through the sensor models, at each
// control tick (RateTable::control_every) forms the reference
//     l_ref(t) = (z_A(t) - z*(t)) / (cos(alpha) cos(beta))
// (the rope length that puts the load on its set-point z*(t) = z_G(0) - (payout(t) -
// l_0), boom tip A measured by the MRU, swing angles by the load tracker) and its
// prediction over the horizon, hands both to the plugin and returns its command.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/state_archive.h"
#include "engine/engine.h"
#include "plugin/plugin_host.h"
#include "predict/predictor.h"
#include "scenario/scenario.h"
#include "sensors/mru.h"
#include "sensors/sensors.h"
#include "sim/metrics.h"
#include "sim/payout.h"

namespace heavesim {

struct RateTable;

/// What the passive pre-run of the same scenario knows: the reference it would have
/// needed at every control period (the oracle's record) and its std (noise scale).
struct PassiveRecord {
  std::vector<double> reference_m;  // l_ref at t = i * control period
  double reference_std_m = 0.0;
};

/// The true reference from the engine state (no sensor): the oracle's record and the
/// accuracy check of the measured one. `stretch_factor` = 1 + m g / EA turns the
/// geometric rope length into the unstretched length the winch pays out (1: rigid rope).
double TrueReference(const EngineState& e, double setpoint_z_m, double stretch_factor);
/// 1 + m g / EA of a scenario's rope under its static load.
double StaticStretchFactor(const Scenario& s);

/// The rope at t = 0, before the engine exists (the plugin's drum shapes the engine).
struct InitialRope {
  double length_m = 0.0;   // paid out
  double tension_N = 0.0;  // the payload's weight
};

class WinchLoop {
 public:
  /// Loads and initialises the winch plugin: the built-in one with the scenario's typed
  /// drive and control parameters, a user's with the `drive` and `control` sections.
  /// `recorded`: the passive pre-run's reference (the oracle reads it; may be null when
  /// the scenario's predictor is not the oracle); `passive_heave_std_m`: the standard
  /// deviation of that run's boom-tip heave dZ (sensors.noise_fraction scales the heave
  /// noise by it).
  WinchLoop(const Scenario& scenario, const RecordedReference* recorded, double passive_heave_std_m,
            const InitialRope& initial, const RateTable& rates);
  ~WinchLoop();

  /// The winch command for the step that starts at state `e` and time e.time_s.
  /// `payout` is the pay-out profile advanced to the end of this step.
  hs_winch_command Command(const EngineState& e, const PayoutState& payout, double setpoint_z_m);

  /// The plugin's telemetry into the drive figures (every physics step).
  void AccumulateTelemetry(bool control_due, double dt_s, DriveMetrics::Sums& sums);
  const DriveMetrics& drive_metrics() const { return metrics_; }

  const std::vector<std::string>& telemetry_names() const { return plugin_->telemetry_names(); }
  const std::vector<double>& Telemetry() { return plugin_->Telemetry(); }
  const char* predictor_name() const { return predictor_->name(); }
  const std::string& plugin_name() const { return plugin_->name(); }
  const WinchPlugin& plugin() const { return *plugin_; }
  /// The drum joint the plugin asks the engine for (none: a kinematic winch).
  const std::optional<DrumDef>& drum() const { return drum_; }
  /// The last reference handed over: measured l_ref(k) and the prediction l_ref(k+Np).
  double measured_reference_m() const { return measured_reference_m_; }
  double predicted_reference_m() const { return preview_.empty() ? 0.0 : preview_.back(); }
  /// RMS of the preview's l_ref(k) against the true reference of this run (how exact a
  /// preview recorded from the passive run stays once the winch moves), m.
  double preview_rms_error_m() const;
  /// What the sensors did: noise level, dropped samples, delay changes.
  nlohmann::ordered_json SensorReport() const;

  /// Sensors, predictor, plugin (through its ABI) and the loop's own counters. Throws
  /// PluginError when the plugin cannot be checkpointed.
  void SaveState(StateWriter& out) const;
  void LoadState(StateReader& in);

 private:
  const Scenario& scenario_;
  std::unique_ptr<WinchPlugin> plugin_;
  std::unique_ptr<ReferencePredictor> predictor_;
  // the boom tip's z as the MRU at the hull's CoG gives it (sensors.heave.model: mru)
  double MruTipZ(const EngineState& e);
  SensorChannel heave_, alpha_, beta_;
  std::unique_ptr<Mru> mru_;  // null: the ideal heave sensor
  // the MRU's fixed geometry, from the first step: the CoG's z, the hull's attitude and
  // the boom tip in the hull's frame
  bool mru_mounted_ = false;
  double mru_cog_z0_m_ = 0.0;
  Quat mru_attitude0_ = Quat::Identity();
  Vec3 mru_tip_body_m_ = Vec3::Zero();
  DriveMetrics metrics_;
  int control_every_ = 1;
  double dt_ = 1e-3;
  std::vector<double> preview_;
  double measured_reference_m_ = 0.0;
  double preview_sq_sum_ = 0.0;
  long preview_n_ = 0;
  double heave_noise_sigma_m_ = 0.0;
  double delay_at_end_s_ = 0.0;
  double stretch_factor_ = 1.0;
  std::optional<DrumDef> drum_;
};

}  // namespace heavesim
