#include "sim/metrics.h"

#include <cmath>
#include <cstring>

namespace heavesim {

double CompensationEfficiency(double std_d, double std_h) {
  return std_h > 0.0 ? (1.0 - std_d / std_h) * 100.0 : 0.0;
}

DriveMetrics::DriveMetrics(const std::vector<std::string>& names, double speed_max_mps, double increment_max_mps)
    : names_(names), speed_max_(speed_max_mps), increment_max_(increment_max_mps) {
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

void DriveMetrics::Add(const std::vector<double>& v, bool control_due, double dt_s) {
  auto at = [&](int i) { return i >= 0 ? v[i] : 0.0; };
  if (control_due) {
    ++control_steps_;
    // a hair of slack: the limits are met exactly, rounding of r / G aside
    if (i_w_ >= 0 && std::abs(at(i_w_)) > speed_max_ * (1.0 + 1e-9)) ++w_violations_;
    if (i_dw_ >= 0 && std::abs(at(i_dw_)) > increment_max_ * (1.0 + 1e-9)) ++dw_violations_;
    if (i_solve_ >= 0) {
      solve_sum_ += at(i_solve_);
      solve_worst_ = std::max(solve_worst_, at(i_solve_));
    }
  }
  peak_current_ = std::max(peak_current_, std::hypot(at(i_id_), at(i_iq_)));
  peak_voltage_ = std::max(peak_voltage_, std::hypot(at(i_ud_), at(i_uq_)));
  peak_torque_ = std::max(peak_torque_, std::abs(at(i_torque_)));
  const double p = at(i_power_);
  energy_ += p * dt_s;
  if (p < 0) regenerated_ -= p * dt_s;
}

nlohmann::ordered_json DriveMetrics::Json() const {
  nlohmann::ordered_json j;
  j["control_steps"] = control_steps_;
  j["W_limit_mps"] = speed_max_;
  j["dW_limit_mps"] = increment_max_;
  j["W_violations"] = w_violations_;
  j["dW_violations"] = dw_violations_;
  j["peak_current_A"] = peak_current_;
  j["peak_voltage_V"] = peak_voltage_;
  j["peak_torque_Nm"] = peak_torque_;
  j["electrical_energy_J"] = energy_;
  j["regenerated_energy_J"] = regenerated_;
  return j;
}

}  // namespace heavesim

namespace heavesim {
nlohmann::ordered_json DriveMetrics::TimingJson() const {
  nlohmann::ordered_json j;
  j["controller_mean_solve_s"] = control_steps_ ? solve_sum_ / double(control_steps_) : 0.0;
  j["controller_worst_solve_s"] = solve_worst_;
  return j;
}
}  // namespace heavesim
