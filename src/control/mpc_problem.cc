#include "control/mpc_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/speed_bounds.h"

namespace heavesim {

void MpcProblem::Setup(const MpcParams& params, double period_s) {
  params_ = params;
  const int np = params.prediction_horizon, nc = params.control_horizon;
  step_.setZero(np + 1);
  coast_.setZero(np + 1);
  r_.setZero(np + 1);
  free_.setZero(np);
  phi_.setZero(np, nc);
  wr_.setZero(nc + 1);
  h_.setZero(nc, nc);
  h_projection_ = h_period_s_ = std::numeric_limits<double>::quiet_NaN();
  Tabulate(period_s);
}

void MpcProblem::Tabulate(double period_s) {
  period_s_ = period_s;
  const double tau = params_.speed_loop_lag_s;
  const double a = tau > 0.0 ? std::exp(-period_s / tau) : 0.0;
  double am = 1.0;  // a^m
  for (int m = 0; m < step_.size(); ++m) {
    step_(m) = period_s * m - tau * (1.0 - am);
    coast_(m) = tau * (1.0 - am);
    am *= a;
  }
}

void MpcProblem::Build(const MpcStep& st, const ControlLimits& lim, QpData& qp) {
  const int np = params_.prediction_horizon, nc = params_.control_horizon;
  if (st.period_s != period_s_) Tabulate(st.period_s);
  const double c = st.projection, q = params_.q_weight, rw = params_.r_weight;
  const double w_prev = st.previous_command_rad_s;
  for (int i = 0; i <= np; ++i) r_(i) = st.reference_rad[std::min(i, st.reference_count - 1)];

  for (int i = 1; i <= np; ++i) {
    free_(i - 1) = st.motor_angle_rad + c * (coast_(i) * st.motor_speed_rad_s + step_(i) * w_prev) - r_(i);
    for (int l = 0; l < nc; ++l) phi_(i - 1, l) = i > l ? c * step_(i - l) : 0.0;
  }
  // H depends on c only (and on T through Phi): written again only when c changes
  const bool new_h = c != h_projection_ || st.period_s != h_period_s_;
  h_projection_ = c;
  h_period_s_ = st.period_s;
  for (int a = 0; a < nc; ++a) {
    for (int b = 0; b <= a && new_h; ++b) {
      double sum = 0.0;
      for (int i = 0; i < np; ++i) sum += phi_(i, a) * phi_(i, b);
      h_(a, b) = h_(b, a) = 2.0 * q * sum + (a == b ? 2.0 * rw : 0.0);
    }
    double pe = 0.0;
    for (int i = 0; i < np; ++i) pe += phi_(i, a) * free_(i);
    qp.g(a) = 2.0 * q * pe;
  }
  qp.H = h_;
  qp.constant = q * free_.squaredNorm();

  // the reference speeds for the deviation bounds, as the MPTP reads them
  const double b = st.period_s * c;
  wr_(0) = (std::isfinite(st.previous_reference_step_rad) ? st.previous_reference_step_rad : r_(1) - r_(0)) / b;
  for (int j = 0; j < nc; ++j) wr_(j + 1) = (r_(j + 1) - r_(j)) / b;
  WriteSpeedBounds(SpeedBoundsStep{nc, w_prev, wr_.data()}, lim, qp);
}

}  // namespace heavesim
