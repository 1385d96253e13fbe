// Formulas (36)-(37) as the bounds of a condensed QP whose variables are the moves
// dW_l = W(k+l) - W(k+l-1), l = 0..Nc-1, so that W(k+j) = W(k-1) + sum_{l<=j} dW_l;
// shared by the MPTPs (mptp_problem.h) and the mpc (mpc_problem.h):
//   absolute mode   |dW_l| <= dWmax,            |W(k+j)| <= Wmax
//   deviation mode  |dW_l - dW_r,l| <= dWmax,   |W(k+j) - W_r(k+j)| <= Wmax   (W~ of 36)
//   always          |dW_l| <= dW cap,           |W(k+j)| <= W cap  (the drive's reach)
// Rows j >= 1 are the cumulative sums M dW of (35)-(36); row j = 0 is a box bound, so
// it is folded into dW_0's interval. Where a deviation bound lies outside the caps, or
// out of reach of the increments before it, it gives way to the nearest reachable
// value: the QP is always feasible and the caps always hold.
#pragma once

#include <Eigen/Core>

#include "control/active_set_qp.h"
#include "control/position_controller.h"
#include "control/qp_data.h"

namespace heavesim {

struct SpeedBoundsStep {
  int moves = 1;                         // Nc
  double previous_command_rad_s = 0.0;   // W(k-1), |W(k-1)| <= the speed cap
  const double* reference_speed_rad_s = nullptr;  // W_r(k-1), W_r(k), ..., W_r(k+Nc-1)
};

/// Writes the box and the Nc - 1 rows (A, row bounds) of qp, sized Resize(Nc, Nc - 1).
void WriteSpeedBounds(const SpeedBoundsStep& step, const ControlLimits& limits, QpData& qp);

/// A start inside the box and the rows of WriteSpeedBounds (for the active-set solver):
/// the moves nearest `guess` (nearest 0 without one) from which every later row can
/// still be met. x and scratch have Nc entries; guess, when given, too. Allocates nothing.
void FeasibleStart(const QpData& qp, Eigen::VectorXd& x, Eigen::VectorXd& scratch,
                   const Eigen::VectorXd* guess = nullptr);

/// The exact first move dW_0 of the QP in solver.data(): the clipped parabola for
/// Nc = 1, the active set from FeasibleStart otherwise (its iterate is feasible even at
/// the iteration cap). On a failed solve *first_move is 0: W(k-1) is held.
/// `guess` (Nc moves, not aliasing start or scratch): start from the feasible moves
/// nearest it, with the working set hot (ActiveSetQp::Solve); null: the cold start
/// nearest 0.
SolveInfo SolveFirstMove(ActiveSetQp& solver, Eigen::VectorXd& start, Eigen::VectorXd& scratch, double* first_move,
                         const Eigen::VectorXd* guess = nullptr);

}  // namespace heavesim
