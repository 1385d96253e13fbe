#include "drive/speed_loop.h"

#include <algorithm>
#include <cmath>

namespace heavesim {

SpeedLoopGains DesignSpeedLoop(double design_inertia_kg_m2, double torque_constant_Nm_A,
                               double current_limit_A, const SpeedLoopParams& p) {
  // poles of J s^2 + K_t Kp s + K_t Ki at -zeta w_n +- w_n sqrt(zeta^2 - 1)
  SpeedLoopGains g;
  g.period_s = 1.0 / p.rate_Hz;
  g.design_inertia_kg_m2 = design_inertia_kg_m2;
  g.torque_constant_Nm_A = torque_constant_Nm_A;
  g.current_limit_A = current_limit_A;
  g.setpoint_weight = p.setpoint_weight;
  g.tension_feedforward = p.tension_feedforward;
  const double w_n = p.natural_frequency_radps;
  g.kp_A_s_rad = 2.0 * p.damping_ratio * w_n * design_inertia_kg_m2 / torque_constant_Nm_A;
  g.ki_A_rad = w_n * w_n * design_inertia_kg_m2 / torque_constant_Nm_A;
  const double tau = g.kp_A_s_rad / g.ki_A_rad;
  g.reference_lag_gain = 1.0 - std::exp(-g.period_s / tau);
  return g;
}

namespace {

// the acceleration ramp of the speed reference (speed_loop.h); returns the new reference
double Ramp(const SpeedLoopGains& g, double target, SpeedLoopState* s) {
  if (!(g.max_acceleration_rad_s2 > 0.0)) return s->ramped_reference_rad_s = target;
  const double step = g.max_acceleration_rad_s2 * g.period_s;
  return s->ramped_reference_rad_s = std::clamp(target, s->ramped_reference_rad_s - step, s->ramped_reference_rad_s + step);
}

}  // namespace

SpeedLoopCommand UpdateSpeedLoop(const SpeedLoopGains& g, double speed_reference_rad_s,
                                 double speed_rad_s, SpeedLoopState* s, double load_torque_Nm) {
  // the set-point weight's prefilter (exact discretisation of the first-order lag), then
  // PI, then the current limit
  const double ramped = Ramp(g, speed_reference_rad_s, s);
  const double b = g.setpoint_weight;
  double reference = ramped;
  if (b < 1.0) {
    s->reference_lag_rad_s += g.reference_lag_gain * (ramped - s->reference_lag_rad_s);
    reference = b * ramped + (1.0 - b) * s->reference_lag_rad_s;
  }
  const double e = reference - speed_rad_s;
  const double feedforward = g.tension_feedforward ? -load_torque_Nm / g.torque_constant_Nm_A : 0.0;
  const double free = g.kp_A_s_rad * e + s->integral_A + feedforward;
  SpeedLoopCommand c;
  c.i_q_ref_A = std::clamp(free, -g.current_limit_A, g.current_limit_A);
  c.current_limited = c.i_q_ref_A != free;

  // forward-Euler integral with back-calculation (T_t = T_i = Kp / Ki), then bounded
  const double kit = g.ki_A_rad * g.period_s;
  s->integral_A += kit * (e + (c.i_q_ref_A - free) / g.kp_A_s_rad);
  s->integral_A = std::clamp(s->integral_A, -g.current_limit_A, g.current_limit_A);
  return c;
}

}  // namespace heavesim
