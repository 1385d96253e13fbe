// `heavesim pendulum`: the engine's load swing against the analytic spherical pendulum
// (pendulum/spherical_pendulum.h) driven by the boom-tip motion and rope length that
// the engine run recorded at every physics step.
#pragma once

#include "scenario/scenario.h"
#include "sim/output.h"

namespace heavesim {

struct PendulumCheckResult {
  double alpha_rms_diff_rad = 0.0, alpha_max_diff_rad = 0.0, alpha_amplitude_rad = 0.0;
  double beta_rms_diff_rad = 0.0, beta_max_diff_rad = 0.0, beta_amplitude_rad = 0.0;
  double load_z_rms_diff_m = 0.0, load_z_max_diff_m = 0.0;
  int exit_code = 0;
};

/// Writes DIR/pendulum.csv and DIR/summary.json.
PendulumCheckResult RunPendulumCheck(const Scenario& scenario, const std::string& out_dir,
                                     const ProgressFn& progress = {});

}  // namespace heavesim
