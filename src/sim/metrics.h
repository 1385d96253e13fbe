// Compensation metrics (Formula 41 and the drive's peaks), accumulated in O(1) memory.
//   CE = (1 - std(d) / std(h)) x 100 %
// d: the load's vertical error from its set-point trajectory with compensation;
// h: the same quantity in the passive run of the same scenario (winch following only
//    the pay-out profile). The paper's literal variant takes h = the ship's heave at
//    the boom tip (docs/metrics.md says why the first is the one the table uses).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/recorder.h"

namespace heavesim {

struct PassiveStats {
  RunningStats load_error_m;     // h
  RunningStats boom_tip_heave_m; // h of the paper's literal reading
};

/// The drive and controller figures, read from the plugin's telemetry by name (a user
/// plugin that lacks a channel simply leaves that figure out).
class DriveMetrics {
 public:
  DriveMetrics(const std::vector<std::string>& telemetry_names, double speed_max_mps, double increment_max_mps);
  /// Every physics step; `control_due` marks a control period's first step.
  void Add(const std::vector<double>& telemetry, bool control_due, double dt_s);
  nlohmann::ordered_json Json() const;
  /// Controller solve time per control period (wall clock: kept out of the byte-stable part).
  nlohmann::ordered_json TimingJson() const;

 private:
  int Index(const char* name) const;
  std::vector<std::string> names_;
  double speed_max_, increment_max_;
  int i_w_, i_dw_, i_id_, i_iq_, i_ud_, i_uq_, i_torque_, i_power_, i_solve_;
  long control_steps_ = 0, w_violations_ = 0, dw_violations_ = 0;
  double peak_current_ = 0, peak_voltage_ = 0, peak_torque_ = 0, energy_ = 0, regenerated_ = 0;
  double solve_sum_ = 0, solve_worst_ = 0;
};

/// CE of Formula (41) in % from the two standard deviations (0 when h is 0).
double CompensationEfficiency(double std_d, double std_h);

}  // namespace heavesim
