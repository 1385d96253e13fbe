#include "control/mptp_problem.h"

#include <algorithm>
#include <cmath>

namespace heavesim {
namespace {

struct Interval {
  double lower, upper;
  bool empty() const { return lower > upper; }
};
Interval Intersect(Interval a, Interval b) { return {std::max(a.lower, b.lower), std::min(a.upper, b.upper)}; }
// hard's part inside soft, or the point of hard nearest soft where they do not meet
Interval Restrict(Interval hard, Interval soft) {
  const Interval both = Intersect(hard, soft);
  if (!both.empty()) return both;
  const double edge = soft.upper < hard.lower ? hard.lower : hard.upper;
  return {edge, edge};
}

}  // namespace

void MptpProblem::Setup(const MptpParams& params) {
  params_ = params;
  const int np = params.prediction_horizon, nc = params.control_horizon;
  r_.setZero(np + 1);
  dr_.setZero(np);
  free_.setZero(np);
  phi_.setZero(np, nc);
  s_.setZero(nc);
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
      std::isfinite(st.previous_reference_rad) ? r_(0) - st.previous_reference_rad : dr_(0);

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

  // Formulas (36)-(37) on W(k+j) = W(k-1) + sum_{l<=j} dW_l and on dW_l, j, l < Nc.
  // Absolute mode bounds W and dW; deviation mode W~ = W - W_r and dW~ = dW - dW_r with
  // W_r(k+j) = (theta_r(k+j+1) - theta_r(k+j)) / (T c). The caps always hold; where a
  // deviation bound leaves them, the bound gives way (Restrict).
  const bool on_deviation = lim.mode == LimitMode::kDeviation;
  const double wmax = lim.speed_max_rad_s, dwmax = lim.increment_max_rad_s;
  const double cap = lim.speed_cap_rad_s, dcap = lim.increment_cap_rad_s;
  auto reference_speed = [&](int j) { return (j < 0 ? dr_before : dr_(j)) / b; };
  auto speed_bounds = [&](int j) {
    const double centre = on_deviation ? reference_speed(j) : 0.0;
    return Restrict({-cap - w_prev, cap - w_prev}, {centre - wmax - w_prev, centre + wmax - w_prev});
  };
  for (int l = 0; l < nc; ++l) {
    const double centre = on_deviation ? reference_speed(l) - reference_speed(l - 1) : 0.0;
    Interval box = Restrict({-dcap, dcap}, {centre - dwmax, centre + dwmax});
    if (l == 0) {
      // row j = 0 of (36) is dW_0's own bound: the caps of both first, then both limits
      const Interval speed = speed_bounds(0);
      const Interval hard = Intersect({-dcap, dcap}, {-cap - w_prev, cap - w_prev});
      const Interval soft = Intersect(box, speed);
      box = Restrict(hard, soft.empty() ? speed : soft);
    }
    qp.x_lower(l) = box.lower;
    qp.x_upper(l) = box.upper;
  }
  // rows j >= 1, each made reachable from the ones before: the sums S_j that rows 0..j
  // allow form the interval `reach`; where a deviation bound lies out of reach (the
  // reference asks for more than the increments allow) it gives way to the nearest
  // reachable speed, and a forced increment gives way to the caps. With that the QP is
  // always feasible, and the caps always hold.
  const Interval hard_row{-cap - w_prev, cap - w_prev};
  Interval reach{qp.x_lower(0), qp.x_upper(0)};
  for (int j = 1; j < nc; ++j) {
    for (int l = 0; l < nc; ++l) qp.A(j - 1, l) = l <= j ? 1.0 : 0.0;
    Interval next{reach.lower + qp.x_lower(j), reach.upper + qp.x_upper(j)};
    if (Intersect(next, hard_row).empty()) {
      qp.x_lower(j) = -dcap;
      qp.x_upper(j) = dcap;
      next = {reach.lower - dcap, reach.upper + dcap};
    }
    Interval row = speed_bounds(j);
    if (Intersect(next, row).empty()) row = Restrict(Intersect(next, hard_row), row);
    qp.row_lower(j - 1) = row.lower;
    qp.row_upper(j - 1) = row.upper;
    reach = Intersect(next, row);
  }
}

void FeasibleStart(const QpData& qp, Eigen::VectorXd& x, Eigen::VectorXd& scratch) {
  // backward: F_j, the sums S_j from which rows j+1.. can still be met,
  // F_j = row_j n (F_{j+1} - box_{j+1}) (row 0 is dW_0's box); held in x (lower) and
  // scratch (upper). Forward: each move the nearest to 0 that lands in F_j.
  const int n = qp.variables();
  for (int j = n - 1; j >= 0; --j) {
    double lo = j == 0 ? qp.x_lower(0) : qp.row_lower(j - 1);
    double hi = j == 0 ? qp.x_upper(0) : qp.row_upper(j - 1);
    if (j + 1 < n) {
      lo = std::max(lo, x(j + 1) - qp.x_upper(j + 1));
      hi = std::min(hi, scratch(j + 1) - qp.x_lower(j + 1));
    }
    x(j) = lo;
    scratch(j) = hi;
  }
  double sum = 0.0;
  for (int l = 0; l < n; ++l) {
    const double lo = std::max(x(l) - sum, qp.x_lower(l)), hi = std::min(scratch(l) - sum, qp.x_upper(l));
    const double move = std::clamp(0.0, lo, std::max(lo, hi));
    x(l) = move;
    sum += move;
  }
}

double SolveScalarQp(const QpData& qp) {
  return std::clamp(-qp.g(0) / qp.H(0, 0), qp.x_lower(0), qp.x_upper(0));
}

}  // namespace heavesim
