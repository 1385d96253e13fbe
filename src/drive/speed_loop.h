// Speed loop: the middle loop of the paper's Figure 7. Its reference is the motor speed
// the position controller (PI / ADRC / MPTP / PSO-MPTP, Formula 40) asks for.
//
//   inputs : speed_reference_rad_s, measured speed_rad_s (motor shaft)
//   outputs: i_q_ref_A, limited to +-current_limit_A; current_limited flag
//
//   i_q_ref = clamp(Kp e + x + i_ff, +-I_max),  x <- x + Ki T (e + (i_sat - i_unsat) / Kp),
//   i_ff = -T_L / K_t from the load cell (tension feed-forward; 0 when switched off),
//   e = w_f - w,  w_f = b w_r + (1 - b) LowPass(w_r, Kp / Ki),
//   w_r = w_ref ramped at most max_acceleration per second
//
// The ramp is the acceleration limit every industrial drive puts on its speed
// reference. Here it keeps the drum from paying rope out faster than the load can
// fall: a drum that accelerates beyond g leaves the rope slack, and the snap when it
// catches up is several times the load's weight (scenarios/README.md, Sizing).
//
// The tension feed-forward is what winch drives with a load cell do: the current that
// holds the measured rope tension goes straight to the current loop, so a change of
// tension (the swing, the hull's heave through the rope, an elastic rope's ringing)
// does not first have to become a speed error for the integral to answer it. The
// integral is left with friction and the feed-forward's one-step lag.//
// Gains (DesignSpeedLoop) by pole placement: with the current loop taken as ideal
// (its 1 kHz bandwidth is 50x the speed loop's) and friction neglected the plant is
// K_t / (J s), K_t = 1.5 p psi_f (Formula 13, L_d = L_q). PI control gives
//   J s^2 + K_t Kp s + K_t Ki = 0  ->  Kp = 2 zeta w_n J / K_t,  Ki = w_n^2 J / K_t.
// With zeta = 1 the response to a reference step is 1 - e^{-w_n t} (1 - w_n t):
// 90 % at t = 0.78 / w_n, peak overshoot e^{-2} = 13.5 % at t = 2 / w_n (the PI zero at
// -w_n / 2 causes it). Set-point weighting (Astrom & Hagglund's 2-DOF PI, the
// proportional term on b w_ref - w) moves that zero to -w_n / (2 zeta b) for the
// reference while the disturbance response keeps both poles; b = 1 / (2 zeta) puts it
// onto one pole, and the reference response is the first-order 1 - e^{-w_n t}: no
// overshoot, so a rope-speed command at its limit is not overshot by the drive (the
// default, b = 0.5 with zeta = 1). It is built as the equivalent reference prefilter
// (Kp b s + Ki) / (Kp s + Ki) = b + (1 - b) / (1 + s Kp / Ki), so that the integral
// holds only the steady current and its +-I_max bound below stays right. J is the design inertia: shaft + design_payload_kg (r / G)^2, the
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
  double setpoint_weight = 0.5;       // b of the proportional term (1: classic PI)
  double max_acceleration_mps2 = 5.0; // the reference ramp, as rope acceleration (0: none)
  bool tension_feedforward = true;     // i_ff from the rope tension

  bool operator==(const SpeedLoopParams&) const = default;
};

struct SpeedLoopGains {
  double period_s = 0.0;
  double kp_A_s_rad = 0.0;
  double ki_A_rad = 0.0;        // per second of integrated speed error
  double current_limit_A = 0.0;
  double setpoint_weight = 1.0;
  double max_acceleration_rad_s2 = 0.0;  // motor shaft; 0: no ramp
  bool tension_feedforward = false;
  double design_inertia_kg_m2 = 0.0;
  double torque_constant_Nm_A = 0.0;
  // the prefilter's step gain 1 - e^{-period / tau}, tau = Kp / Ki (exact for a held input)
  double reference_lag_gain = 0.0;
};

struct SpeedLoopState {
  double integral_A = 0.0;
  double reference_lag_rad_s = 0.0;  // the prefilter's low-passed reference
  double ramped_reference_rad_s = 0.0;
};

struct SpeedLoopCommand {
  double i_q_ref_A = 0.0;
  bool current_limited = false;  // the +-I_max clamp was active this update
};

SpeedLoopGains DesignSpeedLoop(double design_inertia_kg_m2, double torque_constant_Nm_A,
                               double current_limit_A, const SpeedLoopParams& p);

/// One update; call once per speed-loop period.
/// `load_torque_Nm`: T_L of the measured tension (pay-out sense), for the feed-forward.
SpeedLoopCommand UpdateSpeedLoop(const SpeedLoopGains& g, double speed_reference_rad_s,
                                 double speed_rad_s, SpeedLoopState* s, double load_torque_Nm = 0.0);

}  // namespace heavesim
