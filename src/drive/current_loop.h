// Current loop of field-oriented control: the innermost loop of the paper's Figure 7.
//
//   inputs : i_d_ref_A (= 0, no field weakening), i_q_ref_A (from the speed loop),
//            measured i_d_A, i_q_A, electrical speed w_e_rad_s, voltage limit
//   outputs: u_d_V, u_q_V held over the next PWM period; voltage_limited flag
//
//   u_k = ff_k + Kp_k e_k + x_k,  x_k <- x_k + KiT_k (e_k + (u_sat - u_unsat)_k / Kp_k)
//   ff_d = -w_e L_q i_q,   ff_q = w_e (L_d i_d + psi_f)       (decoupling, Formula 11)
//   |u| <= V_dc / sqrt(3)   (the SVPWM linear range; d-axis has priority)
//
// Gains (DesignCurrentLoop), one axis: with the decoupling terms cancelled the plant seen
// at the PWM instants is the exact ZOH map i[k+1] = a i[k] + b u[k], a = e^{-R T / L},
// b = (1 - a) / R. The PI zero cancels the plant pole (KiT / Kp = 1 - a), leaving the
// closed-loop pole z_c = 1 - Kp b, placed at z_c = e^{-w_c T} for the chosen bandwidth
// w_c. As T << L/R this tends to the usual rule Kp = w_c L, Ki = w_c R (technical optimum
// / internal-model design); here T = 100 us is 5.7 L/R, so the exact discrete form
// matters (Kp = 1.87 V/A, not 0.44). Anti-windup: back-calculation with tracking time
// T_t = T_i = Kp / Ki. The controller keeps its own nominal model: a scheduled change
// of the motor (Case 8) is not told to it.
#pragma once

#include "common/types.h"
#include "drive/pmsm.h"

namespace heavesim {

struct CurrentLoopParams {
  double rate_Hz = 10e3;                        // = PWM frequency, one update per period
  // electrical sub-steps per PWM period: 1 is the exact ZOH step at the inverter's own
  // rate (the voltage is held over the period), w_e frozen over 100 us; finer steps move
  // CE and the peaks by < 1e-4 relative (tests/sim/closed_loop_test.cc)
  int substeps_per_period = 1;
  double bandwidth_radps = 2.0 * kPi * 1000.0;  // w_c: 1 kHz = rate / 10

  bool operator==(const CurrentLoopParams&) const = default;
};

struct CurrentLoopGains {
  double period_s = 0.0;
  double kp_d_V_A = 0.0, kp_q_V_A = 0.0;    // proportional
  double kit_d_V_A = 0.0, kit_q_V_A = 0.0;  // integral gain times the period (V/A per update)
  PmsmElectrical model;                     // nominal R, L used for design and decoupling
  double model_psi_f_Wb = 0.0;
};

struct CurrentLoopState {
  double integral_d_V = 0.0;
  double integral_q_V = 0.0;
};

struct CurrentLoopCommand {
  double u_d_V = 0.0;
  double u_q_V = 0.0;
  bool voltage_limited = false;  // the circle |u| <= V_max clipped this update
};

/// Exact discrete pole placement (see above) from the nominal motor model.
CurrentLoopGains DesignCurrentLoop(const PmsmParams& nominal, const CurrentLoopParams& p);

/// Limits (u_d, u_q) to the circle of radius v_max_V, keeping u_d first (it carries the
/// small decoupling voltage; torque comes from q).
void LimitVoltage(double v_max_V, double* u_d_V, double* u_q_V);

/// One update of both PI controllers; call once per PWM period.
CurrentLoopCommand UpdateCurrentLoop(const CurrentLoopGains& g, double i_d_ref_A, double i_q_ref_A,
                                     double i_d_A, double i_q_A, double w_e_rad_s, double v_max_V,
                                     CurrentLoopState* s);

}  // namespace heavesim
