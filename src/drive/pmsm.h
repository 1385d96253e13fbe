// PMSM in the rotor (dq) frame: the paper's Formulas 11-14, amplitude-invariant Park
// transform (hence the 3/2 in torque and power).
//
//   inputs : u_d_V, u_q_V (inverter average over a PWM period), load_torque_Nm
//   state  : i_d_A, i_q_A, speed_rad_s (mechanical, motor shaft), angle_rad
//   outputs: electromagnetic torque, electrical power
//
//   L_d di_d/dt = u_d - R_s i_d + w_e L_q i_q                      (11, 12)
//   L_q di_q/dt = u_q - R_s i_q - w_e (L_d i_d + psi_f)            (11, 12)
//   T_e = 1.5 p (psi_f i_q + (L_d - L_q) i_d i_q)                   (13)
//   J dw_m/dt = T_e + T_L - b w_m,   w_e = p w_m                    (14, see below)
//   P_el = 1.5 (u_d i_d + u_q i_q)
//
// Sign convention (the whole drive block): positive shaft rotation pays rope out
// (lowers the load), the same sense as the paper's Formula 15, theta = Delta Z / r.
// The rope pulls the drum in the pay-out sense, so the load torque T_L = F r / G >= 0
// *drives* the positive direction: Formula 14's "- T_L" becomes "+ T_L" here, and
// holding a hanging load needs T_e < 0, i.e. i_q < 0. b w_m is gearbox and bearing
// friction, which the paper leaves out.
//
// Integration (PmsmSubStep): with w_e frozen over a sub-step h and the voltage held
// (zero-order hold, the average of a PWM inverter) the electrical part is linear,
//   x' = A x + v,   x = (i_d, i_q),   v = (u_d / L_d, (u_q - w_e psi_f) / L_q),
// and is integrated exactly, x(h) = Phi x(0) + Gamma v with Phi = e^{Ah} and
// Gamma = A^-1 (Phi - I). Stability does not depend on h: A has trace < 0 and det > 0,
// so both eigenvalues have negative real part and |eig Phi| < 1 for every h
// (= e^{-R h / L} when L_d = L_q). L/R = 17.5 us at the paper's values. The mechanical part follows semi-implicitly
// (friction implicit, angle from the new speed) with the sub-step's mean torque.
#pragma once

#include <Eigen/Core>

namespace heavesim {

/// The parameters Case 8 changes at run time (paper: 4 ohm, 0.07 mH; Case 8: 5 ohm,
/// 0.08 mH). R_s_ohm > 0 keeps A invertible.
struct PmsmElectrical {
  double R_s_ohm = 4.0;
  double L_d_H = 0.07e-3;
  double L_q_H = 0.07e-3;

  bool operator==(const PmsmElectrical&) const = default;
};

/// The motor's own constants. Everything but `electrical` is our choice: the paper
/// gives no flux, pole pairs or inertia (see drive_params.h and README.md for sizing).
struct PmsmParams {
  PmsmElectrical electrical;            // nominal values, the controller's model
  double psi_f_Wb = 0.39;               // permanent-magnet flux linkage
  int pole_pairs = 4;                   // p in Formula 13, w_e = p w_m
  double rotor_inertia_kgm2 = 0.04;    // rotor + brake disc + coupling

  bool operator==(const PmsmParams&) const = default;
};

struct PmsmState {
  double i_d_A = 0.0;
  double i_q_A = 0.0;
  double speed_rad_s = 0.0;  // w_m, mechanical, positive pays rope out
  double angle_rad = 0.0;    // shaft angle, unwrapped
};

/// The motor shaft's mechanical load for one sub-step, all referred to the motor.
struct ShaftLoad {
  double inertia_kg_m2 = 0.0;       // J: rotor + drum / G^2
  double viscous_Nm_s_rad = 0.0;    // b
  double load_torque_Nm = 0.0;      // T_L, positive in the pay-out sense
};

/// The exact zero-order-hold map of the electrical ODE over one sub-step.
struct ElectricalStepMap {
  Eigen::Matrix2d phi;    // e^{A h}
  Eigen::Matrix2d gamma;  // A^-1 (e^{A h} - I): response to a held v
  Eigen::Matrix2d a_inv;  // A^-1, for the exact mean current over the step
};

/// A of x' = A x + v for a frozen electrical speed w_e (rad/s).
Eigen::Matrix2d ElectricalSystemMatrix(const PmsmElectrical& e, double w_e_rad_s);

/// e^{A h} and A^-1 (e^{A h} - I) by the closed form of a 2x2 exponential (valid for
/// any L_d, L_q; for L_d = L_q it reduces to e^{-R h / L} times a rotation by w_e h).
ElectricalStepMap DiscretiseElectrical(const PmsmElectrical& e, double w_e_rad_s, double h_s);

/// Formula 13 with the given (possibly scheduled) inductances.
double ElectromagneticTorque(const PmsmParams& m, const PmsmElectrical& e, double i_d_A,
                             double i_q_A);

/// 1.5 (u_d i_d + u_q i_q): power drawn from the inverter.
inline double ElectricalPower(double u_d_V, double u_q_V, double i_d_A, double i_q_A) {
  return 1.5 * (u_d_V * i_d_A + u_q_V * i_q_A);
}

/// Advances the motor by h_s: exact electrical step with w_e frozen at its start value,
/// then the mechanical part, semi-implicit. Returns the sub-step's mean T_e (N m).
/// Allocates nothing; stable for any h_s > 0 electrically. The reference form of the
/// step: everything, the exponential and the trigonometry included, from scratch.
double PmsmSubStep(const PmsmParams& m, const PmsmElectrical& active, const ShaftLoad& load,
                   double u_d_V, double u_q_V, double h_s, PmsmState* s);

/// What PmsmSubStep computes that does not depend on the shaft speed, for one motor,
/// one set of electrical values, one shaft (J, b) and one h: built once per parameter
/// change (PrecomputeSubStep), then used by every sub-step (PmsmSubStepPrecomputed).
struct PmsmStepConstants {
  PmsmParams motor;
  PmsmElectrical electrical;
  ShaftLoad shaft;                  // inertia and friction; the load torque comes per call
  double h_s = 0.0;
  double a_dd = 0.0, a_qq = 0.0;    // -R/L_d, -R/L_q: A's diagonal
  double lq_over_ld = 0.0, ld_over_lq = 0.0;  // A's off-diagonal per unit w_e
  double half_trace = 0.0;          // s = tr(A)/2
  double half_diff = 0.0;           // (a_dd - a_qq)/2
  double half_diff_sq = 0.0;
  double decay = 0.0;               // e^{s h}
  double det_at_rest = 0.0;         // det A at w_e = 0: R^2 / (L_d L_q)
  double inv_det_at_rest = 0.0;
  double inv_l_d = 0.0, inv_l_q = 0.0, inv_h = 0.0;
  double torque_per_iq = 0.0;       // 1.5 p psi_f
  double torque_per_idiq = 0.0;     // 1.5 p (L_d - L_q)
  double h_over_j = 0.0;            // h / J
  double inv_friction = 0.0;        // 1 / (1 + h b / J)
};

PmsmStepConstants PrecomputeSubStep(const PmsmParams& m, const PmsmElectrical& active,
                                    const ShaftLoad& shaft, double h_s);

/// The same step as PmsmSubStep, with the same w_e frozen over h and the same held
/// voltage, for the motor, electrical values, shaft and h of `c` (load.load_torque_Nm
/// per call). Equal to PmsmSubStep to round-off (tests/drive/pmsm_test.cc): the
/// exponential's speed-free factor e^{s h} comes from `c`; its speed-dependent factor
/// cosh / cos (sqrt(d) h) and sinh / sin (sqrt(d) h) / sqrt(d) is the Taylor series
/// in x = d h^2 (both are entire in x) to the term where the rest is below 1e-18,
/// for |x| <= kSeriesLimit; beyond it (|w_e h| > 0.3 at L_d = L_q, never at the default
/// 100 us and 277 rad/s top speed, where |x| <= 0.013) the closed form of
/// DiscretiseElectrical. Divisions become products with precomputed reciprocals, and
/// 1 / det A a two-term series in w_e^2 / det_at_rest while that is below 1e-6.
double PmsmSubStepPrecomputed(const PmsmStepConstants& c, double load_torque_Nm, double u_d_V,
                              double u_q_V, PmsmState* s);

}  // namespace heavesim
