// The simulation loop: the one place that knows the order of the blocks.
//   sea (WaveField) -> hull forces (hydro, at hull.hydro_rate_hz, extrapolated between)
//   -> damping and mooring (every step) -> winch command -> engine step
// inputs: a validated Scenario   outputs: SimSample per step (engine state + derived)
#pragma once

#include <memory>

#include "engine/engine.h"
#include "hydro/hull_forces.h"
#include "scenario/scenario.h"
#include "sea/wave_field.h"
#include "sim/payout.h"
#include "sim/winch_loop.h"

namespace heavesim {

/// What a run reports at one instant (one row of timeseries.csv).
struct SimSample {
  double time_s = 0.0;
  EngineState engine;
  SwingAngles swing;             // world-frame inner / outer angles of the rope
  double wave_elevation_m = 0.0; // at the hull CoG's horizontal position
  double load_heave_m = 0.0;     // load z minus its z at t = 0
  double boom_tip_heave_m = 0.0; // boom-tip z minus its z at t = 0
  double hull_heave_m = 0.0;     // hull CoG z minus its equilibrium z
  double swing_heave_m = 0.0;    // Formula (10): L cos(a) cos(b) - L
  double setpoint_z_m = 0.0;     // z*(t): the load's set-point trajectory
  double load_error_m = 0.0;     // z_G - z*: d with compensation, h without (Formula 41)
  double reference_m = 0.0;      // true l_ref(t) (rope length that puts the load on z*)
  double measured_reference_m = 0.0;   // what the controller got (sensors), closed loop
  double predicted_reference_m = 0.0;  // the predictor's l_ref(k + Np), closed loop
};

/// How a Simulation drives its winch.
struct SimulationOptions {
  bool force_passive = false;                // ignore control: follow the pay-out profile
  const PassiveRecord* passive = nullptr;    // the passive pre-run (oracle, noise scale)
  std::string plugin_config;                 // YAML handed to the winch plugin's init
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario, const SimulationOptions& options = {});
  ~Simulation();

  /// One physics step of 1 / physics.rate_hz.
  void Step();
  SimSample Sample() const;

  double time_s() const { return engine_->state().time_s; }
  long steps() const { return engine_->state().steps; }
  double dt_s() const { return dt_; }
  const EngineState& engine_state() const { return engine_->state(); }
  const HullModel& hull() const { return hull_; }
  const WaveField& waves() const { return waves_; }
  const Scenario& scenario() const { return scenario_; }
  /// The winch loop when the winch is driven (null when passive).
  WinchLoop* winch_loop() const { return winch_loop_.get(); }
  /// The hydro wrench applied in the last step (hydrostatic + wave + damping + mooring).
  const Wrench& last_hull_wrench() const { return applied_; }

  /// The hull's rest pose (static balance with the load hanging).
  const Pose& rest_pose() const { return rest_pose_; }
  /// The engine's definition (benchmarks build the bare world from it).
  static EngineDef MakeEngineDef(const Scenario& scenario, const HullModel& hull, const Pose& hull_pose);

 private:
  Wrench HydroWrench();
  double SetpointZ(double payout_length_m) const;

  Scenario scenario_;
  double dt_ = 1e-3;
  WaveField waves_;
  HullModel hull_;
  Pose rest_pose_;
  std::unique_ptr<HullForceModelBase> forces_;
  std::unique_ptr<Engine> engine_;
  PayoutProfile payout_;
  std::unique_ptr<WinchLoop> winch_loop_;
  double initial_length_m_ = 0.0;
  int hydro_every_ = 1;        // physics steps per hydro update
  long steps_since_hydro_ = 0;
  Wrench hydro_last_, hydro_previous_;
  bool hydro_has_previous_ = false;
  long hydro_updates_ = 0;
  Wrench applied_;
  double load_z0_ = 0.0, tip_z0_ = 0.0;
};

}  // namespace heavesim
