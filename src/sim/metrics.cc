#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace heavesim {

namespace {
// a hair of slack: a limit met exactly stays met through the rounding of r / G and of
// the length differences
bool Over(double value, double limit) { return std::abs(value) > limit * (1.0 + 1e-9) + 1e-12; }
bool Violates(double value, double limit) { return Over(value, limit * (1.0 + kWinchLimitTolerance)); }
}  // namespace

int CeWindow(double t_s) {
  // a boundary reached as a sum of steps (9.9999999999 or 10.0000000001) is the same
  // row either way: 1e-6 s is far below any output period
  const double k = std::ceil(t_s / kCeWindowSeconds - 1e-6 / kCeWindowSeconds) - 1.0;
  return static_cast<int>(std::clamp(k, 0.0, double(kCeWindows - 1)));
}

nlohmann::ordered_json WindowedCeJson(const WindowedStats& d, const WindowedStats& h, double duration_s) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int w = 0; w < kCeWindows; ++w) {
    if (d[w].count() == 0) continue;
    const double sd = d[w].stddev(), sh = h[w].stddev();
    const double to = w == kCeWindows - 1 ? duration_s : std::min(kCeWindowSeconds * (w + 1), duration_s);
    out.push_back({{"from_s", kCeWindowSeconds * w},
                   {"to_s", to},
                   {"ce_percent", CompensationEfficiency(sd, sh)},
                   {"std_d_m", sd},
                   {"std_h_m", sh}});
  }
  return out;
}

double CompensationEfficiency(double std_d, double std_h) {
  return std_h > 0.0 ? (1.0 - std_d / std_h) * 100.0 : 0.0;
}

WinchLimits HostLimits(const ControlParams& c) {
  WinchLimits l;
  l.on_deviation = c.limit_mode == LimitMode::kDeviation;
  l.speed_max_mps = c.speed_max_mps;
  l.increment_max_mps = c.increment_max_mps;
  l.speed_cap_mps = c.speed_cap_mps;
  l.increment_cap_mps = c.acceleration_cap_mps2 * c.period_s;
  return l;
}

void WinchLimitCounter::AddTick(double length_m, double reference_m, double period_s, const WinchLimits& lim) {
  if (has_length) {
    const double w = (length_m - last_length_m) / period_s;
    const double bounded = lim.on_deviation ? w - (reference_m - last_reference_m) / period_s : w;
    ++periods;
    if (Violates(bounded, lim.speed_max_mps)) ++w_violations;
    if (Over(bounded, lim.speed_max_mps)) ++w_over;
    if (Violates(w, lim.speed_cap_mps)) ++w_cap_violations;
    peak_w_mps = std::max(peak_w_mps, std::abs(bounded));
    peak_speed_mps = std::max(peak_speed_mps, std::abs(w));
    if (has_w) {
      const double dw = bounded - last_bounded_w_mps;
      if (Violates(dw, lim.increment_max_mps)) ++dw_violations;
      if (Over(dw, lim.increment_max_mps)) ++dw_over;
      if (Violates(w - last_w_mps, lim.increment_cap_mps)) ++dw_cap_violations;
      peak_dw_mps = std::max(peak_dw_mps, std::abs(dw));
      peak_increment_mps = std::max(peak_increment_mps, std::abs(w - last_w_mps));
      const double rate = (w - last_w_mps) / period_s;
      ++increments;
      increment_rate_sq_sum_m2ps4 += rate * rate;
    }
    last_w_mps = w;
    last_bounded_w_mps = bounded;
    has_w = true;
  }
  last_length_m = length_m;
  last_reference_m = reference_m;
  has_length = true;
}

nlohmann::ordered_json WinchLimitCounter::Json(const WinchLimits& lim) const {
  nlohmann::ordered_json j;
  j["control_periods"] = periods;
  j["on"] = lim.on_deviation ? "deviation" : "absolute";
  j["W_limit_mps"] = lim.speed_max_mps;
  j["dW_limit_mps"] = lim.increment_max_mps;
  j["tolerance_fraction"] = kWinchLimitTolerance;
  j["W_violations"] = w_violations;
  j["dW_violations"] = dw_violations;
  j["W_over_limit_periods"] = w_over;
  j["dW_over_limit_periods"] = dw_over;
  j["W_peak_mps"] = peak_w_mps;
  j["dW_peak_mps"] = peak_dw_mps;
  // the drive's reach, on W and dW themselves in both modes
  j["W_cap_mps"] = lim.speed_cap_mps;
  j["dW_cap_mps"] = lim.increment_cap_mps;
  j["W_cap_violations"] = w_cap_violations;
  j["dW_cap_violations"] = dw_cap_violations;
  j["speed_peak_mps"] = peak_speed_mps;
  j["increment_peak_mps"] = peak_increment_mps;
  j["rms_dW_dt_mps2"] = increments ? std::sqrt(increment_rate_sq_sum_m2ps4 / double(increments)) : 0.0;
  return j;
}

DriveMetrics::DriveMetrics(const std::vector<std::string>& names, const WinchLimits& limits, double period_s)
    : names_(names),
      speed_max_(limits.command_speed_bound()),
      increment_max_(limits.command_increment_bound()),
      period_s_(period_s) {
  i_w_ = Index("speed_command_mps");
  i_dw_ = Index("speed_increment_mps");
  i_id_ = Index("i_d_A");
  i_iq_ = Index("i_q_A");
  i_ud_ = Index("u_d_V");
  i_uq_ = Index("u_q_V");
  i_torque_ = Index("torque_Nm");
  i_power_ = Index("electrical_power_W");
  i_solve_ = Index("timing_solve_s");
}

int DriveMetrics::Index(const char* name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

void DriveMetrics::Add(const std::vector<double>& v, bool control_due, double dt_s, Sums& s) const {
  auto at = [&](int i) { return i >= 0 ? v[i] : 0.0; };
  if (control_due) {
    ++s.control_steps;
    if (i_w_ >= 0 && Over(at(i_w_), speed_max_)) ++s.w_reported_violations;
    if (i_dw_ >= 0 && Over(at(i_dw_), increment_max_)) ++s.dw_reported_violations;
    const double command_rate = at(i_dw_) / period_s_;
    s.command_increment_rate_sq_sum_m2ps4 += command_rate * command_rate;
    if (i_solve_ >= 0) {
      s.solve_sum += at(i_solve_);
      s.solve_worst = std::max(s.solve_worst, at(i_solve_));
    }
  }
  const double current = std::hypot(at(i_id_), at(i_iq_));
  s.peak_current = std::max(s.peak_current, current);
  s.current_sq_integral_A2s += current * current * dt_s;
  s.time_s += dt_s;
  s.peak_voltage = std::max(s.peak_voltage, std::hypot(at(i_ud_), at(i_uq_)));
  s.peak_torque = std::max(s.peak_torque, std::abs(at(i_torque_)));
  const double p = at(i_power_);
  s.peak_power = std::max(s.peak_power, std::abs(p));
  s.energy += p * dt_s;
  if (p < 0) s.regenerated -= p * dt_s;
}

nlohmann::ordered_json DriveMetrics::Json(const Sums& s) const {
  nlohmann::ordered_json j;
  j["control_steps"] = s.control_steps;
  // what the plugin says it commanded (its telemetry; absent channels count nothing)
  if (i_w_ >= 0) j["W_reported_violations"] = s.w_reported_violations;
  if (i_dw_ >= 0) j["dW_reported_violations"] = s.dw_reported_violations;
  j["peak_current_A"] = s.peak_current;
  j["peak_voltage_V"] = s.peak_voltage;
  j["peak_torque_Nm"] = s.peak_torque;
  j["peak_power_kW"] = 1e-3 * s.peak_power;  // |electrical power|, motoring or regenerating
  j["electrical_energy_J"] = s.energy;
  j["regenerated_energy_J"] = s.regenerated;
  // effort over the run: rms of |i_dq| in time, and the energy drawn from the bus
  // (motoring power only; what regeneration returns is regenerated_energy_J) per minute
  j["rms_current_A"] = s.time_s > 0 ? std::sqrt(s.current_sq_integral_A2s / s.time_s) : 0.0;
  j["energy_per_min_kJ"] = s.time_s > 0 ? 1e-3 * (s.energy + s.regenerated) * 60.0 / s.time_s : 0.0;
  // the controller's commanded rope acceleration, dW / T per control period (the rope's
  // own, after the speed loop, is limits.rms_dW_dt_mps2)
  if (i_dw_ >= 0)
    j["rms_command_dW_dt_mps2"] =
        s.control_steps ? std::sqrt(s.command_increment_rate_sq_sum_m2ps4 / double(s.control_steps)) : 0.0;
  return j;
}

nlohmann::ordered_json DriveMetrics::TimingJson(const Sums& s) const {
  nlohmann::ordered_json j;
  j["controller_mean_solve_s"] = s.control_steps ? s.solve_sum / double(s.control_steps) : 0.0;
  j["controller_worst_solve_s"] = s.solve_worst;
  return j;
}

}  // namespace heavesim
