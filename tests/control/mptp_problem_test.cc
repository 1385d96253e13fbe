// The condensed MPTP problem against two independent oracles: the paper's own matrices
// (Formulas 26-29, 31) built literally, and a direct rollout of the prediction; then its
// exact solution against brute force on a fine grid (Nc = 1 and 2).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "control/active_set_qp.h"
#include "control/mptp_problem.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::MakeRandomMptp;
using control_test::RandomMptp;

// Formula (31) through Formulas (26)-(29) as printed, in the deviation variables:
// W_r from the preview, theta(k) = [theta_m - theta_r(k), W(k-1) - W_r(k-1)],
// Y = Psi theta(k) + Phi dW~, J = Q Y'Y + R dW~'dW~, dW~_l = dW_l - (W_r(k+l) - W_r(k+l-1))
double PaperCost(const RandomMptp& p, const MptpParams& m, const Eigen::VectorXd& dw) {
  const int np = m.prediction_horizon, nc = m.control_horizon;
  const double b = p.step.period_s * p.step.projection;
  const std::vector<double>& r = p.reference;
  auto wr = [&](int j) {  // W_r(k+j), j >= -1
    return j < 0 ? p.step.previous_reference_step_rad / b : (r[j + 1] - r[j]) / b;
  };
  Eigen::Matrix2d a;
  a << 1, b, 0, 1;
  const Eigen::Vector2d bt(b, 1.0);
  const Eigen::RowVector2d ct(1.0, 0.0);
  Eigen::MatrixXd psi(np, 2), phi = Eigen::MatrixXd::Zero(np, nc);
  Eigen::Matrix2d power = Eigen::Matrix2d::Identity();  // a~^(i-1)
  std::vector<Eigen::Matrix2d> powers;
  for (int i = 1; i <= np; ++i) {
    powers.push_back(power);
    power = a * power;
    psi.row(i - 1) = ct * power;  // c~ a~^i
  }
  for (int i = 1; i <= np; ++i) {
    for (int l = 0; l < nc && l <= i - 1; ++l) phi(i - 1, l) = ct * powers[i - 1 - l] * bt;
  }
  const Eigen::Vector2d state(p.step.motor_angle_rad - r[0], p.step.previous_command_rad_s - wr(-1));
  Eigen::VectorXd dwt(nc);
  for (int l = 0; l < nc; ++l) dwt(l) = dw(l) - (wr(l) - wr(l - 1));
  const Eigen::VectorXd y = psi * state + phi * dwt;
  return m.q_weight * y.squaredNorm() + m.r_weight * dwt.squaredNorm();
}

// both forms by direct simulation: W(k+j) = W(k-1) + the moves so far for j < Nc; after
// Nc the hold form keeps W, the deviation form keeps W - W_r (adds W_r(k+j) - W_r(k+Nc-1));
// theta_m(k+i) = theta_m(k) + T c sum W; J = Q sum e^2 + R sum (dW - s)^2, s = dW_r or 0
double RolloutCost(const RandomMptp& p, const MptpParams& m, const Eigen::VectorXd& dw) {
  const int nc = m.control_horizon;
  const bool deviation = m.form == MptpForm::kPaperDeviation;
  const double b = p.step.period_s * p.step.projection;
  const std::vector<double>& r = p.reference;
  auto wr = [&](int j) {
    return j < 0 ? p.step.previous_reference_step_rad / b : (r[j + 1] - r[j]) / b;
  };
  double w = p.step.previous_command_rad_s, theta = p.step.motor_angle_rad, cost = 0.0;
  for (int i = 1; i <= m.prediction_horizon; ++i) {
    const int j = i - 1;
    if (j < nc) {
      w += dw(j);
      const double s = deviation ? wr(j) - wr(j - 1) : 0.0;
      cost += m.r_weight * (dw(j) - s) * (dw(j) - s);
    }
    const double wj = (deviation && j >= nc) ? w + wr(j) - wr(nc - 1) : w;
    theta += b * wj;
    cost += m.q_weight * (theta - r[i]) * (theta - r[i]);
  }
  return cost;
}

MptpParams Params(int nc, MptpForm form) {
  MptpParams m;
  m.control_horizon = nc;
  m.form = form;
  return m;
}

// oracle: PaperCost (deviation form) and RolloutCost (both forms) above; the QP's
// 1/2 x'Hx + g'x + constant must equal them at random moves. tolerance 1e-10 relative: W_r = dtheta_r / (T c) amplifies the
// rounding of theta_r ~ 1 by 1 / (T c) <= 500
TEST(MptpProblem, QpEqualsFormula29AndTheRollout) {
  RandomStream rng = RandomStream::FromKey(3);
  for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
    for (int nc : {1, 2, 5, 20}) {
      const MptpParams m = Params(nc, form);
      MptpProblem prob;
      prob.Setup(m);
      QpData qp;
      qp.Resize(nc, nc - 1);
      for (int trial = 0; trial < 50; ++trial) {
        const RandomMptp p = MakeRandomMptp(rng, 20, trial % 2 == 0);
        prob.Build(p.step, p.limits, qp);
        Eigen::VectorXd dw(nc);
        for (int l = 0; l < nc; ++l) dw(l) = rng.Uniform(-1, 1);
        const double oracle = RolloutCost(p, m, dw);
        const double tol = 1e-10 * std::max(1.0, oracle);
        EXPECT_NEAR(qp.Objective(dw.data()), oracle, tol) << "form " << int(form) << " nc " << nc;
        if (form == MptpForm::kPaperDeviation) {
          EXPECT_NEAR(PaperCost(p, m, dw), oracle, tol);
        }
      }
    }
  }
}

// a short preview is the same problem as the preview padded with its last value
TEST(MptpProblem, ShortPreviewHoldsTheLastValue) {
  RandomStream rng = RandomStream::FromKey(4);
  RandomMptp p = MakeRandomMptp(rng, 20, false);
  const MptpParams m = Params(3, MptpForm::kPaperDeviation);
  MptpProblem prob;
  prob.Setup(m);
  QpData short_qp, padded_qp;
  short_qp.Resize(3, 2);
  padded_qp.Resize(3, 2);
  p.step.reference_count = 6;
  prob.Build(p.step, p.limits, short_qp);
  for (int i = 6; i <= 20; ++i) p.reference[i] = p.reference[5];
  p.step.reference_count = 21;
  prob.Build(p.step, p.limits, padded_qp);
  EXPECT_EQ(short_qp.H, padded_qp.H);
  EXPECT_EQ(short_qp.g, padded_qp.g);
  EXPECT_EQ(short_qp.constant, padded_qp.constant);
}

// oracle: brute force over 100001 points of the feasible interval of (36)/(37), computed
// here from the limits, with the oracle cost. tolerance: the closed form is no worse than
// the best grid point (1e-12 relative) and lies within one grid spacing of it (the cost
// is a strictly convex parabola); the active-set solver gives the same point (1e-12)
TEST(MptpProblem, ScalarSolutionBeatsAFineGrid) {
  RandomStream rng = RandomStream::FromKey(5);
  for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
    const MptpParams m = Params(1, form);
    MptpProblem prob;
    prob.Setup(m);
    ActiveSetQp solver;
    solver.Setup(1, 0);
    int clipped = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const RandomMptp p = MakeRandomMptp(rng, 20, trial % 2 == 0);
      prob.Build(p.step, p.limits, solver.data());
      const double x = SolveScalarQp(solver.data());
      const double wp = p.step.previous_command_rad_s;
      const double lo = std::max(-p.limits.increment_max_rad_s, -p.limits.speed_max_rad_s - wp);
      const double hi = std::min(p.limits.increment_max_rad_s, p.limits.speed_max_rad_s - wp);
      const int points = 100001;
      const double h = (hi - lo) / (points - 1);
      double best = 1e300, arg = 0.0;
      Eigen::VectorXd u(1);
      for (int i = 0; i < points; ++i) {
        u(0) = lo + i * h;
        const double j = RolloutCost(p, m, u);
        if (j < best) best = j, arg = u(0);
      }
      u(0) = x;
      const double jx = RolloutCost(p, m, u);
      EXPECT_LE(jx, best * (1 + 1e-12));
      EXPECT_LE(std::abs(x - arg), h * (1 + 1e-9));
      EXPECT_GE(x, lo);
      EXPECT_LE(x, hi);
      clipped += (x == lo || x == hi);
      ASSERT_EQ(solver.Solve(Eigen::VectorXd::Zero(1)).status, kSolveSolved);
      EXPECT_NEAR(solver.x()(0), x, 1e-12);
    }
    // both kinds of solution occurred
    EXPECT_GT(clipped, 10);
    EXPECT_LT(clipped, 190);
  }
}

// oracle: brute force over a 601 x 601 grid of the box, keeping the points that satisfy
// the cumulative row of (36) (checked here). tolerance: the active-set solution is no
// worse than any feasible grid point (1e-12 relative) and at most the cost change over
// 3 grid spacings worse than the best: |grad J| 3h + lambda_max (3h)^2 / 2
TEST(MptpProblem, TwoMoveSolutionBeatsAFineGrid) {
  RandomStream rng = RandomStream::FromKey(6);
  for (MptpForm form : {MptpForm::kPaperDeviation, MptpForm::kHoldSpeed}) {
    const MptpParams m = Params(2, form);
    MptpProblem prob;
    prob.Setup(m);
    ActiveSetQp solver;
    solver.Setup(2, 1);
    int row_active = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const RandomMptp p = MakeRandomMptp(rng, 20, trial % 4 != 0);
      prob.Build(p.step, p.limits, solver.data());
      ASSERT_EQ(solver.Solve(Eigen::VectorXd::Zero(2)).status, kSolveSolved);
      const Eigen::VectorXd x = solver.x();
      const double wp = p.step.previous_command_rad_s, wmax = p.limits.speed_max_rad_s;
      const double dwmax = p.limits.increment_max_rad_s;
      const double lo0 = std::max(-dwmax, -wmax - wp), hi0 = std::min(dwmax, wmax - wp);
      const int points = 601;
      const double h0 = (hi0 - lo0) / (points - 1), h1 = 2 * dwmax / (points - 1);
      double best = 1e300;
      Eigen::VectorXd u(2);
      for (int i = 0; i < points; ++i) {
        for (int j = 0; j < points; ++j) {
          u << lo0 + i * h0, -dwmax + j * h1;
          const double w1 = wp + u(0) + u(1);
          if (w1 < -wmax || w1 > wmax) continue;
          best = std::min(best, RolloutCost(p, m, u));
        }
      }
      const double jx = RolloutCost(p, m, x);
      const Eigen::MatrixXd& hm = solver.data().H;
      const double grad = (hm * x + solver.data().g).norm();
      const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hm).eigenvalues().maxCoeff();
      const double d = 3 * std::max(h0, h1);
      EXPECT_LE(jx, best * (1 + 1e-12) + 1e-15);
      EXPECT_LE(best - jx, grad * d + 0.5 * lmax * d * d);
      const double w1 = wp + x(0) + x(1);
      EXPECT_LE(std::abs(w1), wmax * (1 + 1e-12));
      row_active += std::abs(std::abs(w1) - wmax) < 1e-12;
    }
    EXPECT_GT(row_active, 0);  // the cumulative constraint decided some of them
  }
}

}  // namespace
}  // namespace heavesim
