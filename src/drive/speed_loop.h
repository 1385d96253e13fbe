// Speed loop: the middle loop of the paper's Figure 7. Its reference is the motor speed
// the position controller (PI / ADRC / MPTP / PSO-MPTP, Formula 40) asks for.
//
//   inputs : speed_reference_rad_s, measured speed_rad_s (motor shaft)
//   outputs: i_q_ref_A, limited to +-current_limit_A; current_limited flag
//
//   i_q_ref = clamp(Kp e + x, +-I_max),  x <- x + Ki T (e + (i_sat - i_unsat) / Kp)
//
// Gains (DesignSpeedLoop) by pole placement: with the current loop taken as ideal
// (its 1 kHz bandwidth is 50x the speed loop's) and friction neglected the plant is
// K_t / (J s), K_t = 1.5 p psi_f (Formula 13, L_d = L_q). PI control gives
//   J s^2 + K_t Kp s + K_t Ki = 0  ->  Kp = 2 zeta w_n J / K_t,  Ki = w_n^2 J / K_t.
// With zeta = 1 the response to a reference step is 1 - e^{-w_n t} (1 - w_n t):
// 90 % at t = 0.78 / w_n, peak overshoot e^{-2} = 13.5 % at t = 2 / w_n (the PI zero at
// -w_n / 2 causes it). J is the design inertia: shaft + design_payload_kg (r / G)^2, the
// payload's inertia that reaches the shaft through the rope. Against a held tension (no
// payload inertia) the loop is sqrt(J_design / J_shaft) = 1.32x faster and more damped.
// Anti-windup: back-calculation with T_t = T_i, and the integral clamped to +-I_max
// (it cannot usefully ask for more; this also bounds it while the voltage limit, which
// the speed loop does not see, starves the current loop).
#pragma once

#include "common/types.h"

namespace heavesim {

struct SpeedLoopParams {
  double rate_Hz = 2e3;                               // 5 current-loop periods
  double natural_frequency_radps = 2.0 * kPi * 20.0;  // w_n: 20 Hz
  double damping_ratio = 1.0;                         // zeta
  double design_payload_kg = 1000.0;  // payload inertia the gains assume (0: shaft only)

  bool operator==(const SpeedLoopParams&) const = default;
};

struct SpeedLoopGains {
  double period_s = 0.0;
  double kp_A_s_rad = 0.0;
  double ki_A_rad = 0.0;        // per second of integrated speed error
  double current_limit_A = 0.0;
  double design_inertia_kg_m2 = 0.0;
  double torque_constant_Nm_A = 0.0;
};

struct SpeedLoopState {
  double integral_A = 0.0;
};

struct SpeedLoopCommand {
  double i_q_ref_A = 0.0;
  bool current_limited = false;  // the +-I_max clamp was active this update
};

SpeedLoopGains DesignSpeedLoop(double design_inertia_kg_m2, double torque_constant_Nm_A,
                               double current_limit_A, const SpeedLoopParams& p);

/// One update; call once per speed-loop period.
SpeedLoopCommand UpdateSpeedLoop(const SpeedLoopGains& g, double speed_reference_rad_s,
                                 double speed_rad_s, SpeedLoopState* s);

}  // namespace heavesim
