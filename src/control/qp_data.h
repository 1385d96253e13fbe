// The dense box-and-rows QP that both MPTP solvers take (exact active set and PSO), so
// the two are compared on identical data:
//   minimise   1/2 x' H x + g' x + constant
//   subject to x_lower <= x <= x_upper              (box: Formula 37's |dW| bound)
//              row_lower <= A x <= row_upper        (rows: Formula 36's cumulative W bound)
// Sizes are fixed by Resize (the solvers' Setup); callers overwrite the values in place
// between solves, which allocates nothing.
#pragma once

#include <Eigen/Core>

namespace heavesim {

struct QpData {
  Eigen::MatrixXd H;          // n x n, symmetric positive definite
  Eigen::VectorXd g;          // n
  double constant = 0.0;      // added to the reported cost (Formula 31 includes it)
  Eigen::VectorXd x_lower;    // n
  Eigen::VectorXd x_upper;    // n
  Eigen::MatrixXd A;          // m x n
  Eigen::VectorXd row_lower;  // m
  Eigen::VectorXd row_upper;  // m

  void Resize(int n, int m) {
    H.setZero(n, n);
    g.setZero(n);
    x_lower.setZero(n);
    x_upper.setZero(n);
    A.setZero(m, n);
    row_lower.setZero(m);
    row_upper.setZero(m);
    constant = 0.0;
  }
  int variables() const { return static_cast<int>(g.size()); }
  int rows() const { return static_cast<int>(A.rows()); }

  /// 1/2 x'Hx + g'x + constant, without temporaries (x has n entries).
  double Objective(const double* x) const {
    const int n = variables();
    double v = constant;
    for (int i = 0; i < n; ++i) {
      double hx = 0.0;
      for (int j = 0; j < n; ++j) hx += H(i, j) * x[j];
      v += x[i] * (0.5 * hx + g(i));
    }
    return v;
  }
};

/// Settings of the exact (primal active-set) solver.
struct QpSettings {
  int max_iterations = 0;       // 0: 10 (n + m) + 10, far above the finite-termination count
  double dual_tolerance = 1e-12; // multipliers above -tol * scale count as >= 0

  bool operator==(const QpSettings&) const = default;
};

/// Settings of the particle swarm solver (pso_qp.h): global-best PSO (Kennedy &
/// Eberhart 1995) with inertia weight (Shi & Eberhart 1998).
struct PsoSettings {
  int swarm_size = 30;
  int iterations = 60;           // 40 left no margin on the 1e-6 target (README.md)
  double inertia = 0.7;          // w
  double cognitive = 1.5;        // c1
  double social = 1.5;           // c2
  double velocity_clamp = 0.5;   // |v_d| <= this x (box width in dimension d)
  double penalty_factor = 10.0;  // Nc > 1: L1 penalty weight on the rows, x a bound of |grad J|

  bool operator==(const PsoSettings&) const = default;
};

}  // namespace heavesim
