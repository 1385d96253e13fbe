// Exact solver of the dense QP of qp_data.h by the primal active-set method
// (Nocedal & Wright, Numerical Optimization, 2nd ed., Algorithm 16.3), for the MPTP's
// Formula (39) with Nc > 1. The equality-constrained subproblems are solved in range
// space with Eigen's Cholesky (LLT) factor of H (H is positive definite: Formula 38 with
// R > 0, or R = 0 and Phi of full column rank).
// Shape (docs/design.md, OSQP-shaped solvers): QpSettings -> Setup (allocates) -> fill
// data() -> Solve (allocates nothing: the factorisations reuse buffers sized in Setup)
// -> x(), multipliers, info().
// Multipliers follow OSQP's sign: H x + g + y_box + A' y_rows = 0, y_i > 0 where the
// upper bound is active, y_i < 0 where the lower bound is active, 0 where inactive.
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "control/qp_data.h"
#include "control/solve_info.h"

namespace heavesim {

class ActiveSetQp {
 public:
  /// n variables, m general rows (m may be 0). Allocates every buffer Solve uses.
  void Setup(int n, int m, const QpSettings& settings = {});

  /// The problem; overwrite its entries (not its sizes) before each Solve.
  QpData& data() { return data_; }
  const QpData& data() const { return data_; }

  /// Solves from a feasible start (projected onto the box first; the rows must hold
  /// within 1e-9 relative, else kSolveInfeasibleStart). Allocates nothing.
  /// `hot`: the working set starts with the constraints that hold with equality at the
  /// start (a linearly independent subset, in index order) instead of empty. From the
  /// last period's solution shifted by one move, that is most of the new working set,
  /// and the solve takes a few iterations instead of one per active constraint
  /// (Nocedal & Wright, section 16.5, on warm starts of active-set methods). Either start
  /// reaches the same optimum (the QP is strictly convex), to rounding.
  const SolveInfo& Solve(const Eigen::VectorXd& x_start, bool hot = false);

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& y_box() const { return y_box_; }
  const Eigen::VectorXd& y_rows() const { return y_rows_; }
  const SolveInfo& info() const { return info_; }
  /// Number of constraints in the final working set.
  int active_count() const { return working_; }

 private:
  // a'x and a'v of constraint c (c < n: box of x_c; else row c - n)
  double Dot(int c, const Eigen::VectorXd& v) const;
  // solves the equality-constrained step at x_ for the current working set into p_, mu_
  bool SolveEqualityStep();
  // true if constraint c's normal lies in the span of the working set's (then it cannot
  // block the step: a'p is rounding); uses the factors of the last SolveEqualityStep
  bool DependsOnWorkingSet(int c);
  // the hot start's working set: the constraints with equality at x_, independent
  void StartFromActive();

  QpSettings settings_;
  QpData data_;
  int n_ = 0, m_ = 0;
  Eigen::LLT<Eigen::MatrixXd> h_llt_;  // H = L L'; n x n, sized in Setup
  Eigen::MatrixXd V_, M_;    // L^-1 A_w', and A_w H^-1 A_w' (factorised in place)
  Eigen::VectorXd x_, q_, p_, h_, mu_, y_box_, y_rows_;
  Eigen::VectorXd dep_v_, dep_t_;  // DependsOnWorkingSet's buffers (n)
  Eigen::MatrixXd basis_;          // StartFromActive's orthonormal normals (n x n)
  std::vector<int> active_;  // working set: constraint index ...
  std::vector<int> side_;    // ... and its side: +1 lower bound, -1 upper bound
  std::vector<char> in_set_; // n + m flags
  int working_ = 0;
  SolveInfo info_;
};

}  // namespace heavesim
