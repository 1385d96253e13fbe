// KKT conditions of the primal active-set solution (Nc = 3..5 and a generic dense QP).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "control/active_set_qp.h"
#include "control/mptp_problem.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::MakeRandomMptp;
using control_test::RandomMptp;

// oracle: the KKT conditions of a strictly convex QP, which only its minimiser meets,
// in OSQP's signs: stationarity H x + g + y_box + A' y_rows = 0; primal feasibility;
// dual feasibility and complementarity: y > 0 only on an upper bound it sits on, y < 0
// only on a lower bound it sits on (|y| x slack = 0). tolerance 1e-8 absolute on data
// of order 1 (H ~ 0.5, |g| ~ 1, |x| <= 1). Returns the number of active constraints.
int ExpectKkt(const ActiveSetQp& s) {
  const QpData& d = s.data();
  const Eigen::VectorXd& x = s.x();
  const Eigen::VectorXd stationarity = d.H * x + d.g + s.y_box() + d.A.transpose() * s.y_rows();
  EXPECT_LE(stationarity.cwiseAbs().maxCoeff(), 1e-8);
  int active = 0;
  auto check = [&](double ax, double lo, double hi, double y) {
    EXPECT_GE(ax, lo - 1e-8);
    EXPECT_LE(ax, hi + 1e-8);
    if (y > 0) {
      EXPECT_LE(y * (hi - ax), 1e-8);
    }
    if (y < 0) {
      EXPECT_LE(-y * (ax - lo), 1e-8);
    }
    active += y != 0.0;
  };
  for (int i = 0; i < d.variables(); ++i) check(x(i), d.x_lower(i), d.x_upper(i), s.y_box()(i));
  const Eigen::VectorXd ax = d.A * x;
  for (int r = 0; r < d.rows(); ++r) check(ax(r), d.row_lower(r), d.row_upper(r), s.y_rows()(r));
  EXPECT_EQ(active, s.active_count());
  return active;
}

// random MPTP problems with tight limits, so the box and the cumulative rows bind
TEST(ActiveSetQp, KktOfMptpProblemsNc3To5) {
  RandomStream rng = RandomStream::FromKey(21);
  for (int nc = 3; nc <= 5; ++nc) {
    for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
      MptpParams m;
      m.control_horizon = nc;
      m.form = form;
      MptpProblem prob;
      prob.Setup(m);
      ActiveSetQp solver;
      solver.Setup(nc, nc - 1);
      int with_active = 0, with_two = 0;
      for (int trial = 0; trial < 300; ++trial) {
        const RandomMptp p = MakeRandomMptp(rng, 20, trial % 3 != 0);
        prob.Build(p.step, p.limits, solver.data());
        ASSERT_EQ(solver.Solve(Eigen::VectorXd::Zero(nc)).status, kSolveSolved);
        const int active = ExpectKkt(solver);
        with_active += active > 0;
        with_two += active > 1;
      }
      // not vacuous: constraints decided most problems, several of them many
      EXPECT_GT(with_active, 100);
      EXPECT_GT(with_two, 30);
    }
  }
}

// a generic dense QP: random SPD H, dense A with bounds around a feasible start 0
void FillRandomDenseQp(RandomStream& rng, int n, int m, QpData& d) {
  Eigen::MatrixXd f(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) f(i, j) = rng.Uniform(-1, 1);
  d.H = f * f.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) {
    d.g(i) = rng.Uniform(-3, 3);
    d.x_lower(i) = -rng.Uniform(0.05, 1);
    d.x_upper(i) = rng.Uniform(0.05, 1);
  }
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j) d.A(r, j) = rng.Uniform(-1, 1);
    d.row_lower(r) = -rng.Uniform(0.01, 1);
    d.row_upper(r) = rng.Uniform(0.01, 1);
  }
}

// a solver of n variables and m rows set up with such a QP
const QpData& SetUpRandomDenseQp(RandomStream& rng, int n, int m, ActiveSetQp& solver) {
  solver.Setup(n, m);
  FillRandomDenseQp(rng, n, m, solver.data());
  return solver.data();
}

TEST(ActiveSetQp, KktOfGenericDenseProblems) {
  RandomStream rng = RandomStream::FromKey(22);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + trial % 4, m = 1 + trial % 6;
    ActiveSetQp solver;
    const QpData& d = SetUpRandomDenseQp(rng, n, m, solver);
    ASSERT_EQ(solver.Solve(Eigen::VectorXd::Zero(n)).status, kSolveSolved);
    ExpectKkt(solver);
    // and no better than the unconstrained minimiser, no worse than the start
    const Eigen::VectorXd free = -d.H.llt().solve(d.g);
    EXPECT_GE(solver.info().cost, d.Objective(free.data()) - 1e-12);
    EXPECT_LE(solver.info().cost, d.constant + 1e-15);
  }
}

// the hot start from the cold start's minimiser: it must stop there (KKT again, the
// same x to 1e-9), and mostly at once, its working set being the minimiser's
TEST(ActiveSetQp, HotStartAtTheMinimiserStaysThere) {
  RandomStream rng = RandomStream::FromKey(23);
  int trials_with_active = 0, hot_iterations = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + trial % 4, m = 1 + trial % 6;
    ActiveSetQp solver;
    SetUpRandomDenseQp(rng, n, m, solver);
    ASSERT_EQ(solver.Solve(Eigen::VectorXd::Zero(n)).status, kSolveSolved);
    const Eigen::VectorXd cold = solver.x();
    trials_with_active += solver.active_count() > 0;
    ASSERT_EQ(solver.Solve(cold, true).status, kSolveSolved) << trial;
    ExpectKkt(solver);
    EXPECT_LE((solver.x() - cold).cwiseAbs().maxCoeff(), 1e-9) << trial;
    hot_iterations += solver.info().iterations;
  }
  EXPECT_GT(trials_with_active, 200);  // not vacuous
  // one iteration where the minimiser's active constraints are independent and none is
  // weakly active; a few more where one must be dropped again
  EXPECT_LT(hot_iterations, 2 * 300);
}

TEST(ActiveSetQp, ReportsBadProblems) {
  ActiveSetQp solver;
  solver.Setup(2, 1);
  QpData& d = solver.data();
  d.H << 1, 0, 0, 1;
  d.x_lower << -1, -1;
  d.x_upper << 1, 1;
  d.A << 1, 1;
  d.row_lower << 0.5;
  d.row_upper << 1;
  // the start 0 violates the row
  EXPECT_EQ(solver.Solve(Eigen::VectorXd::Zero(2)).status, kSolveInfeasibleStart);
  EXPECT_EQ(solver.Solve(Eigen::Vector2d(0.5, 0.5)).status, kSolveSolved);
  d.H << 1, 0, 0, -1;
  EXPECT_EQ(solver.Solve(Eigen::Vector2d(0.5, 0.5)).status, kSolveNonConvex);
}

}  // namespace
}  // namespace heavesim
