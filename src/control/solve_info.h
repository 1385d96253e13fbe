// What every position controller and every solver of src/control reports per call
// (the "info" of the OSQP shape: settings -> setup -> solve -> info, docs/design.md).
#pragma once

namespace heavesim {

/// Status codes, OSQP-like: positive is a usable result, negative is not.
enum SolveStatus : int {
  kSolveSolved = 1,          // optimal (exact QP), or finished (PSO, PI, ADRC)
  kSolveMaxIterations = 2,   // feasible but the active-set iteration cap was hit
  kSolveInvalidInput = -1,   // the input failed validation; the previous command is held
  kSolveNonConvex = -2,      // the Hessian is not positive definite
  kSolveInfeasibleStart = -3 // the starting point given to the active-set QP is infeasible
};

struct SolveInfo {
  int status = kSolveSolved;
  int iterations = 0;        // active-set iterations, PSO iterations; 0 for PI, ADRC, Nc = 1
  double cost = 0.0;         // Formula (31) at the returned point (MPTP); 0 for PI, ADRC
  double solve_time_s = 0.0; // wall time of the computation (steady_clock)
};

}  // namespace heavesim
