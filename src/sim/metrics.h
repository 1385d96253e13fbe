// Compensation metrics (Formula 41 and the drive's peaks), accumulated in O(1) memory.
//   CE = (1 - std(d) / std(h)) x 100 %
// d: the load's vertical error from its set-point trajectory with compensation;
// h: the same quantity in the passive run of the same scenario (winch following only
//    the pay-out profile). The paper's literal variant takes h = the ship's heave at
//    the boom tip (docs/metrics.md says why the first is the one the table uses).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/control_params.h"
#include "sim/recorder.h"

namespace heavesim {

/// Formula (41) over parts of the run too: windows of kCeWindowSeconds, so a CE that
/// changes during the run (a hoist into the swing's resonance, Cases 3 and 6) shows
/// where it changes. Fixed in time, not a fraction of the duration, so a run resumed
/// with a longer duration bins as the straight run does; the last window takes the rest
/// of a run longer than kCeWindows of them.
inline constexpr double kCeWindowSeconds = 10.0;
inline constexpr int kCeWindows = 64;
/// The window of time t: a row on a boundary closes its window (t = 10 s is the first
/// window's last row), t = 0 opens the first.
int CeWindow(double t_s);
using WindowedStats = std::array<RunningStats, kCeWindows>;

struct PassiveStats {
  RunningStats load_error_m;     // h
  RunningStats boom_tip_heave_m; // h of the paper's literal reading
  WindowedStats load_error_by_window_m;  // h in each window
};

/// Formula (37) as the host measures it, whatever the winch plugin reports: the rope
/// speed over each control period, W(k) = (l(k+1) - l(k)) / T from the paid-out length
/// (the drum joint's, or the length the winch commanded), and its change between
/// periods, dW(k) = W(k) - W(k-1). In deviation mode (control.limits) the limits bound
/// W~ = W - W_r and dW~ with the true reference speed W_r(k) = (l_ref(k+1) - l_ref(k)) / T
/// (the reference of sim/winch_loop.h from the engine's state, not the sensed one); the
/// caps (control.speed_cap_mps, acceleration_cap_mps2) bound W and dW in both modes.
///
/// A violation is a period above the limit by more than kWinchLimitTolerance of it. A
/// controller that commands the limit exactly leaves the drive to regulate the rope to
/// it, and a speed loop holds a speed within a fraction of a per cent, not exactly: with
/// the built-in drive the rope passes a saturated command by 3e-7 of it in steady
/// tracking and by up to 0.7 % for a few milliseconds where an acceleration ramp ends
/// (the load's inertia, answered by the tension feed-forward one step late). Every
/// period above the bare limit is still counted, in `*_over_limit_periods`, and the peak
/// is reported as measured.
inline constexpr double kWinchLimitTolerance = 0.01;

/// The limits the host checks, in rope units (from ControlParams).
struct WinchLimits {
  bool on_deviation = false;
  double speed_max_mps = 1.0, increment_max_mps = 0.5;  // per control period
  double speed_cap_mps = 1e300, increment_cap_mps = 1e300;
  /// What the commanded W and dW themselves must meet: Formula (37) in absolute mode
  /// (and the caps), the caps alone in deviation mode.
  double command_speed_bound() const { return on_deviation ? speed_cap_mps : std::min(speed_max_mps, speed_cap_mps); }
  double command_increment_bound() const {
    return on_deviation ? increment_cap_mps : std::min(increment_max_mps, increment_cap_mps);
  }
};
WinchLimits HostLimits(const ControlParams& control);

struct WinchLimitCounter {
  long periods = 0;            // control periods measured
  long w_violations = 0;       // |W| (or |W~|) above speed_max_mps (1 + tolerance)
  long dw_violations = 0;      // |dW| (or |dW~|) above increment_max_mps (1 + tolerance)
  long w_over = 0, dw_over = 0;  // above the bare limits
  long w_cap_violations = 0, dw_cap_violations = 0;  // |W|, |dW| above the caps (1 + tolerance)
  double peak_w_mps = 0.0, peak_dw_mps = 0.0;          // of the bounded quantity
  double peak_speed_mps = 0.0, peak_increment_mps = 0.0;  // of W and dW themselves
  // the rope's acceleration over each period, dW / T of W itself (the effort a rope
  // speed change asks of the drive in both modes), for its rms
  long increments = 0;
  double increment_rate_sq_sum_m2ps4 = 0.0;
  double last_length_m = 0.0, last_reference_m = 0.0, last_w_mps = 0.0, last_bounded_w_mps = 0.0;
  bool has_length = false, has_w = false;
  /// At every control tick: the paid-out length and the true reference now.
  void AddTick(double winch_length_m, double reference_m, double period_s, const WinchLimits& limits);
  nlohmann::ordered_json Json(const WinchLimits& limits) const;
};

/// The drive and controller figures, read from the plugin's telemetry by name (a user
/// plugin that lacks a channel simply leaves that figure out).
class DriveMetrics {
 public:
  /// What accumulates (plain values: a checkpoint copies them).
  struct Sums {
    long control_steps = 0, w_reported_violations = 0, dw_reported_violations = 0;
    double peak_current = 0, peak_voltage = 0, peak_torque = 0, peak_power = 0, energy = 0, regenerated = 0;
    double solve_sum = 0, solve_worst = 0;
    // the integral of |i_dq|^2 and the time it covers, for the rms current; the sum of
    // the commanded (dW / T)^2 over the control periods, for its rms
    double current_sq_integral_A2s = 0, time_s = 0, command_increment_rate_sq_sum_m2ps4 = 0;
  };
  /// The reported W and dW are checked against limits.command_*_bound(); dW is per
  /// control period `period_s`.
  DriveMetrics(const std::vector<std::string>& telemetry_names, const WinchLimits& limits, double period_s);
  /// Every physics step; `control_due` marks a control period's first step.
  void Add(const std::vector<double>& telemetry, bool control_due, double dt_s, Sums& sums) const;
  nlohmann::ordered_json Json(const Sums& sums) const;
  /// Controller solve time per control period (wall clock: kept out of the byte-stable part).
  nlohmann::ordered_json TimingJson(const Sums& sums) const;

 private:
  int Index(const char* name) const;
  std::vector<std::string> names_;
  double speed_max_, increment_max_, period_s_;
  int i_w_, i_dw_, i_id_, i_iq_, i_ud_, i_uq_, i_torque_, i_power_, i_solve_;
};

/// CE of Formula (41) in % from the two standard deviations (0 when h is 0).
double CompensationEfficiency(double std_d, double std_h);

/// [{from_s, to_s, ce_percent, std_d_m, std_h_m}] of each window that has rows, to_s
/// at most duration_s.
nlohmann::ordered_json WindowedCeJson(const WindowedStats& d, const WindowedStats& h, double duration_s);

}  // namespace heavesim
