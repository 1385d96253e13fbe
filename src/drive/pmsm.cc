#include "drive/pmsm.h"

#include <cmath>

namespace heavesim {

Eigen::Matrix2d ElectricalSystemMatrix(const PmsmElectrical& e, double w_e_rad_s) {
  // Formulas 11-12 solved for the derivatives; psi_f only enters v, not A
  Eigen::Matrix2d a;
  a << -e.R_s_ohm / e.L_d_H, w_e_rad_s * e.L_q_H / e.L_d_H,
      -w_e_rad_s * e.L_d_H / e.L_q_H, -e.R_s_ohm / e.L_q_H;
  return a;
}

ElectricalStepMap DiscretiseElectrical(const PmsmElectrical& e, double w_e_rad_s, double h_s) {
  const Eigen::Matrix2d a = ElectricalSystemMatrix(e, w_e_rad_s);

  // Cayley-Hamilton for 2x2: with s = tr(A)/2 and d = s^2 - det(A),
  //   e^{Ah} = e^{sh} [ C I + S (A - s I) ],  C = cosh(sqrt(d) h), S = sinh(sqrt(d) h) / sqrt(d)
  // (cos / sin when d < 0, a series when d h^2 is tiny). det(A) = R^2/(L_d L_q) + w_e^2 > 0.
  // d is formed without the cancellation of s^2 - det (both ~ (R/L)^2 = 3e9 1/s^2)
  const double s = 0.5 * a.trace();
  const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  const double half_diff = 0.5 * (a(0, 0) - a(1, 1));
  const double d = half_diff * half_diff + a(0, 1) * a(1, 0);
  double c = 0.0, sh = 0.0;  // e^{sh} C and e^{sh} S
  if (std::abs(d) * h_s * h_s < 1e-4) {
    // series in x = d h^2; the first dropped term is x^3/720 < 1.4e-15
    const double x = d * h_s * h_s;
    const double decay = std::exp(s * h_s);
    c = decay * (1.0 + x / 2.0 + x * x / 24.0);
    sh = decay * h_s * (1.0 + x / 6.0 + x * x / 120.0);
  } else if (d > 0.0) {
    // real eigenvalues s +- q, both negative (q < |s|); the two exponentials avoid
    // cosh overflow for very long sub-steps
    const double q = std::sqrt(d);
    const double ep = std::exp((s + q) * h_s), em = std::exp((s - q) * h_s);
    c = 0.5 * (ep + em);
    sh = 0.5 * (ep - em) / q;
  } else {
    // complex pair s +- j q: a decaying rotation (exactly so when L_d = L_q, q = w_e)
    const double q = std::sqrt(-d);
    const double decay = std::exp(s * h_s);
    c = decay * std::cos(q * h_s);
    sh = decay * std::sin(q * h_s) / q;
  }

  ElectricalStepMap map;
  map.phi = c * Eigen::Matrix2d::Identity() + sh * (a - s * Eigen::Matrix2d::Identity());
  map.a_inv << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
  map.a_inv /= det;
  map.gamma = map.a_inv * (map.phi - Eigen::Matrix2d::Identity());
  return map;
}

double ElectromagneticTorque(const PmsmParams& m, const PmsmElectrical& e, double i_d_A,
                             double i_q_A) {
  // Formula 13 with psi_d = L_d i_d + psi_f, psi_q = L_q i_q (Formula 12)
  return 1.5 * m.pole_pairs * (m.psi_f_Wb * i_q_A + (e.L_d_H - e.L_q_H) * i_d_A * i_q_A);
}

double PmsmSubStep(const PmsmParams& m, const PmsmElectrical& active, const ShaftLoad& load,
                   double u_d_V, double u_q_V, double h_s, PmsmState* s) {
  // electrical part: exact for a held voltage and the electrical speed at the step's start
  const double w_e = m.pole_pairs * s->speed_rad_s;
  const ElectricalStepMap map = DiscretiseElectrical(active, w_e, h_s);
  const Eigen::Vector2d v(u_d_V / active.L_d_H, (u_q_V - w_e * m.psi_f_Wb) / active.L_q_H);
  const Eigen::Vector2d x0(s->i_d_A, s->i_q_A);
  const Eigen::Vector2d x1 = map.phi * x0 + map.gamma * v;

  // mean current over the step, exact: integral of x' = A x + v gives x1 - x0 = A X + h v.
  // Its torque is the exact mean torque when L_d = L_q (T_e linear in i_q), so the
  // mechanical work matches the electrical energy converted in the step.
  const Eigen::Vector2d x_mean = map.a_inv * (x1 - x0 - h_s * v) / h_s;
  const double torque_mean = ElectromagneticTorque(m, active, x_mean(0), x_mean(1));

  // mechanical part (Formula 14 with friction), semi-implicit: friction implicit so a
  // large b cannot make it oscillate, angle advanced with the new speed
  const double j = load.inertia_kg_m2;
  s->speed_rad_s = (s->speed_rad_s + h_s * (torque_mean + load.load_torque_Nm) / j) /
                   (1.0 + h_s * load.viscous_Nm_s_rad / j);
  s->angle_rad += h_s * s->speed_rad_s;
  s->i_d_A = x1(0);
  s->i_q_A = x1(1);
  return torque_mean;
}

namespace {

// |x| = |d| h^2 up to which PmsmSubStepPrecomputed uses the series; the first dropped
// terms are x^7 / 14! < 1.2e-18 and x^7 / 15! < 7.7e-20 (the sums are ~1)
constexpr double kSeriesLimit = 0.1;
// w_e^2 / det_at_rest up to which 1 / det A = (1 - e + e^2) / det_at_rest (rest < 1e-18)
constexpr double kDetSeriesLimit = 1e-6;

}  // namespace

PmsmStepConstants PrecomputeSubStep(const PmsmParams& m, const PmsmElectrical& active,
                                    const ShaftLoad& shaft, double h_s) {
  PmsmStepConstants c;
  c.motor = m;
  c.electrical = active;
  c.shaft = shaft;
  c.h_s = h_s;
  const Eigen::Matrix2d a0 = ElectricalSystemMatrix(active, 0.0);
  c.a_dd = a0(0, 0);
  c.a_qq = a0(1, 1);
  c.lq_over_ld = active.L_q_H / active.L_d_H;
  c.ld_over_lq = active.L_d_H / active.L_q_H;
  c.half_trace = 0.5 * (c.a_dd + c.a_qq);
  c.half_diff = 0.5 * (c.a_dd - c.a_qq);
  c.half_diff_sq = c.half_diff * c.half_diff;
  c.decay = std::exp(c.half_trace * h_s);
  c.det_at_rest = c.a_dd * c.a_qq;
  c.inv_det_at_rest = 1.0 / c.det_at_rest;
  c.inv_l_d = 1.0 / active.L_d_H;
  c.inv_l_q = 1.0 / active.L_q_H;
  c.inv_h = 1.0 / h_s;
  c.torque_per_iq = 1.5 * m.pole_pairs * m.psi_f_Wb;
  c.torque_per_idiq = 1.5 * m.pole_pairs * (active.L_d_H - active.L_q_H);
  c.h_over_j = h_s / shaft.inertia_kg_m2;
  c.inv_friction = 1.0 / (1.0 + h_s * shaft.viscous_Nm_s_rad / shaft.inertia_kg_m2);
  return c;
}

double PmsmSubStepPrecomputed(const PmsmStepConstants& c, double load_torque_Nm, double u_d_V,
                              double u_q_V, PmsmState* s) {
  // A's speed-dependent part and d = s^2 - det A, as in DiscretiseElectrical
  const double w_e = c.motor.pole_pairs * s->speed_rad_s;
  const double a_dq = w_e * c.lq_over_ld, a_qd = -w_e * c.ld_over_lq;
  const double d = c.half_diff_sq + a_dq * a_qd;
  const double x = d * c.h_s * c.h_s;
  if (!(std::abs(x) <= kSeriesLimit)) {
    ShaftLoad load = c.shaft;
    load.load_torque_Nm = load_torque_Nm;
    return PmsmSubStep(c.motor, c.electrical, load, u_d_V, u_q_V, c.h_s, s);
  }

  // e^{Ah} = e^{sh} [C I + S (A - s I)]: C = sum x^k / (2k)!, S = h sum x^k / (2k+1)!
  const double series_c =
      1.0 + x * (1.0 / 2 + x * (1.0 / 24 + x * (1.0 / 720 + x * (1.0 / 40320 +
      x * (1.0 / 3628800 + x * (1.0 / 479001600))))));
  const double series_s =
      1.0 + x * (1.0 / 6 + x * (1.0 / 120 + x * (1.0 / 5040 + x * (1.0 / 362880 +
      x * (1.0 / 39916800 + x * (1.0 / 6227020800.0))))));
  const double ch = c.decay * series_c;
  const double sh = c.decay * c.h_s * series_s;
  const double phi_dd = ch + sh * c.half_diff, phi_qq = ch - sh * c.half_diff;
  const double phi_dq = sh * a_dq, phi_qd = sh * a_qd;

  // A^-1 = adj(A) / det A; det A = R^2 / (L_d L_q) + w_e^2 > 0
  const double w_sq = -a_dq * a_qd;
  const double e = w_sq * c.inv_det_at_rest;
  const double inv_det =
      e <= kDetSeriesLimit ? c.inv_det_at_rest * (1.0 - e * (1.0 - e)) : 1.0 / (c.det_at_rest + w_sq);
  const double ai_dd = c.a_qq * inv_det, ai_qq = c.a_dd * inv_det;
  const double ai_dq = -a_dq * inv_det, ai_qd = -a_qd * inv_det;

  // x1 = Phi x0 + A^-1 (Phi - I) v with the held voltage
  const double v_d = u_d_V * c.inv_l_d;
  const double v_q = (u_q_V - w_e * c.motor.psi_f_Wb) * c.inv_l_q;
  const double i_d0 = s->i_d_A, i_q0 = s->i_q_A;
  const double t_d = (phi_dd - 1.0) * v_d + phi_dq * v_q;
  const double t_q = phi_qd * v_d + (phi_qq - 1.0) * v_q;
  const double i_d1 = phi_dd * i_d0 + phi_dq * i_q0 + ai_dd * t_d + ai_dq * t_q;
  const double i_q1 = phi_qd * i_d0 + phi_qq * i_q0 + ai_qd * t_d + ai_qq * t_q;

  // the exact mean current and its torque, then the mechanics, as in PmsmSubStep
  const double r_d = i_d1 - i_d0 - c.h_s * v_d, r_q = i_q1 - i_q0 - c.h_s * v_q;
  const double mean_d = (ai_dd * r_d + ai_dq * r_q) * c.inv_h;
  const double mean_q = (ai_qd * r_d + ai_qq * r_q) * c.inv_h;
  const double torque_mean = c.torque_per_iq * mean_q + c.torque_per_idiq * mean_d * mean_q;
  s->speed_rad_s = (s->speed_rad_s + c.h_over_j * (torque_mean + load_torque_Nm)) * c.inv_friction;
  s->angle_rad += c.h_s * s->speed_rad_s;
  s->i_d_A = i_d1;
  s->i_q_A = i_q1;
  return torque_mean;
}

}  // namespace heavesim
