#include "control/mptp_problem.h"

#include "control/speed_bounds.h"

#include <algorithm>
#include <cmath>

namespace heavesim {

void MptpProblem::Setup(const MptpParams& params) {
  params_ = params;
  const int np = params.prediction_horizon, nc = params.control_horizon;
  r_.setZero(np + 1);
  dr_.setZero(np);
  free_.setZero(np);
  phi_.setZero(np, nc);
  s_.setZero(nc);
  wr_.setZero(nc + 1);
}

void MptpProblem::Build(const MptpStep& st, const ControlLimits& lim, QpData& qp) {
  const int np = params_.prediction_horizon, nc = params_.control_horizon;
  const double q = params_.q_weight, rw = params_.r_weight;
  const bool deviation = params_.form == MptpForm::kPaperDeviation;
  // b_k = T cos(alpha) cos(beta)  (Formulas 24, 25)
  const double b = st.period_s * st.projection;
  const double w_prev = st.previous_command_rad_s;

  // the preview, held at its last value if short, and its differences b W_r(k+j)
  for (int i = 0; i <= np; ++i) r_(i) = st.reference_rad[std::min(i, st.reference_count - 1)];
  for (int j = 0; j < np; ++j) dr_(j) = r_(j + 1) - r_(j);
  const double dr_before =
      std::isfinite(st.previous_reference_step_rad) ? st.previous_reference_step_rad : dr_(0);

  // free response E_i: W(k-1) held, plus the reference-speed tail after Nc (deviation)
  double tail_sum = 0.0;  // b sum_{j=nc}^{i-1} tail_j
  for (int i = 1; i <= np; ++i) {
    const int j = i - 1;
    if (deviation && j >= nc) tail_sum += dr_(j) - dr_(nc - 1);
    free_(i - 1) = st.motor_angle_rad - r_(i) + i * b * w_prev + tail_sum;
  }
  // Phi(i, l) = b max(0, i - l)   (Formula 29)
  for (int i = 1; i <= np; ++i) {
    for (int l = 0; l < nc; ++l) phi_(i - 1, l) = b * std::max(0, i - l);
  }
  // s_l = W_r(k+l) - W_r(k+l-1) (deviation form), so that R weighs dW~
  for (int l = 0; l < nc; ++l) {
    s_(l) = deviation ? (dr_(l) - (l == 0 ? dr_before : dr_(l - 1))) / b : 0.0;
  }

  // Formula (38): H = 2 (Q Phi'Phi + R I), g = 2 (Q Phi'E - R s), constant = J(0)
  for (int a = 0; a < nc; ++a) {
    for (int c = 0; c <= a; ++c) {
      double sum = 0.0;
      for (int i = 0; i < np; ++i) sum += phi_(i, a) * phi_(i, c);
      qp.H(a, c) = qp.H(c, a) = 2.0 * q * sum + (a == c ? 2.0 * rw : 0.0);
    }
    double pe = 0.0;
    for (int i = 0; i < np; ++i) pe += phi_(i, a) * free_(i);
    qp.g(a) = 2.0 * (q * pe - rw * s_(a));
  }
  double ee = 0.0, ss = 0.0;
  for (int i = 0; i < np; ++i) ee += free_(i) * free_(i);
  for (int l = 0; l < nc; ++l) ss += s_(l) * s_(l);
  qp.constant = q * ee + rw * ss;

  // Formulas (36)-(37), with W_r(k+j) = (theta_r(k+j+1) - theta_r(k+j)) / (T c)
  wr_(0) = dr_before / b;
  for (int j = 0; j < nc; ++j) wr_(j + 1) = dr_(j) / b;
  WriteSpeedBounds(SpeedBoundsStep{nc, w_prev, wr_.data()}, lim, qp);
}

double SolveScalarQp(const QpData& qp) {
  return std::clamp(-qp.g(0) / qp.H(0, 0), qp.x_lower(0), qp.x_upper(0));
}

}  // namespace heavesim
