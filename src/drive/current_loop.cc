#include "drive/current_loop.h"

#include <algorithm>
#include <cmath>

namespace heavesim {

namespace {

// one axis: plant b / (z - a) at period t, closed-loop pole at e^{-w_c t}
void DesignAxis(double r_ohm, double l_H, double t_s, double w_c, double* kp, double* kit) {
  const double a = std::exp(-r_ohm * t_s / l_H);
  const double b = (1.0 - a) / r_ohm;
  const double z_c = std::exp(-w_c * t_s);
  *kp = (1.0 - z_c) / b;
  *kit = *kp * (1.0 - a);  // PI zero on the plant pole
}

}  // namespace

CurrentLoopGains DesignCurrentLoop(const PmsmParams& nominal, const CurrentLoopParams& p) {
  CurrentLoopGains g;
  g.period_s = 1.0 / p.rate_Hz;
  g.model = nominal.electrical;
  g.model_psi_f_Wb = nominal.psi_f_Wb;
  DesignAxis(g.model.R_s_ohm, g.model.L_d_H, g.period_s, p.bandwidth_radps, &g.kp_d_V_A,
             &g.kit_d_V_A);
  DesignAxis(g.model.R_s_ohm, g.model.L_q_H, g.period_s, p.bandwidth_radps, &g.kp_q_V_A,
             &g.kit_q_V_A);
  return g;
}

void LimitVoltage(double v_max_V, double* u_d_V, double* u_q_V) {
  *u_d_V = std::clamp(*u_d_V, -v_max_V, v_max_V);
  const double u_q_max = std::sqrt(std::max(0.0, v_max_V * v_max_V - *u_d_V * *u_d_V));
  *u_q_V = std::clamp(*u_q_V, -u_q_max, u_q_max);
}

CurrentLoopCommand UpdateCurrentLoop(const CurrentLoopGains& g, double i_d_ref_A, double i_q_ref_A,
                                     double i_d_A, double i_q_A, double w_e_rad_s, double v_max_V,
                                     CurrentLoopState* s) {
  // decoupling feed-forward: the rotational voltages of Formula 11 with the model's L, psi_f
  const double ff_d = -w_e_rad_s * g.model.L_q_H * i_q_A;
  const double ff_q = w_e_rad_s * (g.model.L_d_H * i_d_A + g.model_psi_f_Wb);

  // PI on each axis, then the voltage circle
  const double e_d = i_d_ref_A - i_d_A, e_q = i_q_ref_A - i_q_A;
  const double u_d_free = ff_d + g.kp_d_V_A * e_d + s->integral_d_V;
  const double u_q_free = ff_q + g.kp_q_V_A * e_q + s->integral_q_V;
  CurrentLoopCommand c{u_d_free, u_q_free, false};
  LimitVoltage(v_max_V, &c.u_d_V, &c.u_q_V);
  c.voltage_limited = c.u_d_V != u_d_free || c.u_q_V != u_q_free;

  // integrators with back-calculation (T_t = T_i): the clipped excess bleeds off the
  // integral so it does not wind up while the voltage is saturated
  s->integral_d_V += g.kit_d_V_A * (e_d + (c.u_d_V - u_d_free) / g.kp_d_V_A);
  s->integral_q_V += g.kit_q_V_A * (e_q + (c.u_q_V - u_q_free) / g.kp_q_V_A);
  return c;
}

}  // namespace heavesim
