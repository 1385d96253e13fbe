// Formulas (36)-(37) as bounds on the moves of a condensed QP (speed_bounds.h).
#include "control/speed_bounds.h"

#include <algorithm>

#include "control/mptp_problem.h"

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

void WriteSpeedBounds(const SpeedBoundsStep& st, const ControlLimits& lim, QpData& qp) {
  const int nc = st.moves;
  const double w_prev = st.previous_command_rad_s;
  const bool on_deviation = lim.mode == LimitMode::kDeviation;
  const double wmax = lim.speed_max_rad_s, dwmax = lim.increment_max_rad_s;
  const double cap = lim.speed_cap_rad_s, dcap = lim.increment_cap_rad_s;
  auto reference_speed = [&](int j) { return st.reference_speed_rad_s[j + 1]; };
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

void FeasibleStart(const QpData& qp, Eigen::VectorXd& x, Eigen::VectorXd& scratch, const Eigen::VectorXd* guess) {
  // backward: F_j, the sums S_j from which rows j+1.. can still be met,
  // F_j = row_j n (F_{j+1} - box_{j+1}) (row 0 is dW_0's box); held in x (lower) and
  // scratch (upper). Forward: each move the nearest to its guess (to 0) that lands in F_j.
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
    const double move = std::clamp(guess ? (*guess)(l) : 0.0, lo, std::max(lo, hi));
    x(l) = move;
    sum += move;
  }
}

SolveInfo SolveFirstMove(ActiveSetQp& solver, Eigen::VectorXd& start, Eigen::VectorXd& scratch, double* first_move,
                         const Eigen::VectorXd* guess) {
  SolveInfo info;
  *first_move = 0.0;
  const int n = solver.data().variables();
  if (n == 1) {
    *first_move = SolveScalarQp(solver.data());
    info.cost = solver.data().Objective(first_move);
    return info;
  }
  FeasibleStart(solver.data(), start, scratch, guess);
  info = solver.Solve(start, guess != nullptr);
  if (info.status > 0) *first_move = solver.x()(0);
  return info;
}

}  // namespace heavesim
