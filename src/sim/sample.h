// SimSample: one instant of a run as the outputs see it (one row of timeseries.csv).
#pragma once

#include "engine/engine.h"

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

}  // namespace heavesim
