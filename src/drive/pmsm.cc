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

}  // namespace heavesim
