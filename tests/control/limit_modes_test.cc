// Formula (36)-(37)'s limits on the deviation W~ = W - W_r, the drive's caps, and the
// anti-windup of CommandMemory.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "control/active_set_qp.h"
#include "control/mptp_problem.h"
#include "control/position_controller.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::MakeRandomMptp;
using control_test::RandomMptp;

// 1e-9 on quantities of order 1 rad/s: the bounds are computed by a few additions
constexpr double kTol = 1e-9;

// W_r(k+j) = (theta_r(k+j+1) - theta_r(k+j)) / (T c) straight from the reference the
// problem was built from (j = -1: from the last step's theta_r(k) - theta_r(k-1))
double ReferenceSpeed(const RandomMptp& p, int j) {
  const double b = p.step.period_s * p.step.projection;
  return j < 0 ? p.step.previous_reference_step_rad / b : (p.reference[j + 1] - p.reference[j]) / b;
}

// A deviation-mode problem that is feasible by construction: a smooth reference (speed,
// acceleration), W(k-1) within dW~max of W_r(k-1), caps above what W = W_r needs; so
// W(k+j) = W_r(k+j) meets every bound, and the solution must too.
RandomMptp MakeFeasibleDeviationProblem(RandomStream& rng, int np) {
  RandomMptp p = MakeRandomMptp(rng, np, true);
  const double a = rng.Uniform(-1, 1), v = rng.Uniform(-2, 2), acc = rng.Uniform(-5, 5);
  for (int i = 0; i <= np; ++i) {
    const double t = 0.01 * i;
    p.reference[i] = a + v * t + 0.5 * acc * t * t;
  }
  p.step.previous_reference_step_rad = a - (a - 0.01 * v + 0.5 * acc * 0.01 * 0.01);
  p.limits.mode = LimitMode::kDeviation;
  p.limits.speed_max_rad_s = rng.Uniform(0.05, 1.0);
  p.limits.increment_max_rad_s = rng.Uniform(0.02, 0.3);
  double peak_w = 0.0, peak_dw = 0.0;
  for (int j = -1; j < np; ++j) {
    peak_w = std::max(peak_w, std::abs(ReferenceSpeed(p, j)));
    if (j >= 0) peak_dw = std::max(peak_dw, std::abs(ReferenceSpeed(p, j) - ReferenceSpeed(p, j - 1)));
  }
  p.step.previous_command_rad_s = ReferenceSpeed(p, -1) + 0.9 * p.limits.increment_max_rad_s * rng.Uniform(-1, 1);
  p.limits.speed_cap_rad_s = (peak_w + 0.5 * p.limits.increment_max_rad_s) * rng.Uniform(1.0, 2.0);
  p.limits.increment_cap_rad_s = (peak_dw + p.limits.increment_max_rad_s) * rng.Uniform(1.0, 2.0);
  return p;
}

// oracle: the bounds checked on the rolled-out speeds W(k+j) = W(k-1) + sum dW with the
// reference speeds above, not on the QP's rows. `deviation_bounds`: the problem is
// feasible, so |W~| and |dW~| hold too; the caps hold always.
void ExpectWithinLimits(const RandomMptp& p, const Eigen::VectorXd& dw, bool deviation_bounds) {
  const ControlLimits& lim = p.limits;
  double w = p.step.previous_command_rad_s;
  for (int j = 0; j < dw.size(); ++j) {
    w += dw(j);
    EXPECT_LE(std::abs(w), lim.speed_cap_rad_s + kTol) << "j " << j;
    EXPECT_LE(std::abs(dw(j)), lim.increment_cap_rad_s + kTol) << "j " << j;
    if (!deviation_bounds) continue;
    const double wr = ReferenceSpeed(p, j), dwr = wr - ReferenceSpeed(p, j - 1);
    EXPECT_LE(std::abs(w - wr), lim.speed_max_rad_s + kTol) << "j " << j;
    EXPECT_LE(std::abs(dw(j) - dwr), lim.increment_max_rad_s + kTol) << "j " << j;
  }
}

// the exact solution of one problem: dW of Nc moves; KKT checked on the way (as
// active_set_qp_test.cc checks them); returns whether a constraint is active
bool SolveAndCheckKkt(MptpProblem& prob, ActiveSetQp& solver, const RandomMptp& p, Eigen::VectorXd& dw) {
  const int nc = prob.control_horizon();
  prob.Build(p.step, p.limits, solver.data());
  const QpData& d = solver.data();
  if (nc == 1) {
    // the scalar KKT: the unconstrained minimiser, or the bound it pushes against
    const double free = -d.g(0) / d.H(0, 0);
    dw(0) = SolveScalarQp(d);
    EXPECT_NEAR(dw(0), std::clamp(free, d.x_lower(0), d.x_upper(0)), 1e-12);
    return free < d.x_lower(0) || free > d.x_upper(0);
  }
  Eigen::VectorXd start(nc), scratch(nc);
  FeasibleStart(d, start, scratch);
  const SolveInfo& info = solver.Solve(start);
  EXPECT_EQ(info.status, kSolveSolved);
  dw = solver.x();
  const Eigen::VectorXd st = d.H * dw + d.g + solver.y_box() + d.A.transpose() * solver.y_rows();
  EXPECT_LE(st.cwiseAbs().maxCoeff(), 1e-8);
  for (int i = 0; i < nc; ++i) {
    if (solver.y_box()(i) > 0) {
      EXPECT_NEAR(dw(i), d.x_upper(i), 1e-8);
    }
    if (solver.y_box()(i) < 0) {
      EXPECT_NEAR(dw(i), d.x_lower(i), 1e-8);
    }
  }
  const Eigen::VectorXd ax = d.A * dw;
  for (int r = 0; r < d.rows(); ++r) {
    EXPECT_GE(ax(r), d.row_lower(r) - 1e-8);
    EXPECT_LE(ax(r), d.row_upper(r) + 1e-8);
    if (solver.y_rows()(r) > 0) {
      EXPECT_NEAR(ax(r), d.row_upper(r), 1e-8);
    }
    if (solver.y_rows()(r) < 0) {
      EXPECT_NEAR(ax(r), d.row_lower(r), 1e-8);
    }
  }
  return solver.active_count() > 0;
}

// random deviation-mode problems, Nc = 1..5, solved exactly: feasible ones keep |W~| and
// |dW~| inside the limits; wild ones (a noisy preview whose W_r jumps by rad/s, tight
// caps) stay solvable and inside the caps
TEST(LimitModes, DeviationQpSolutionsKeepWithinTheBoundsAndMeetKkt) {
  RandomStream rng = RandomStream::FromKey(36);
  int binding = 0;
  for (int nc = 1; nc <= 5; ++nc) {
    MptpParams m;
    m.control_horizon = nc;
    MptpProblem prob;
    prob.Setup(m);
    ActiveSetQp solver;
    solver.Setup(nc, nc - 1);
    Eigen::VectorXd dw(nc);
    for (int trial = 0; trial < 400; ++trial) {
      const RandomMptp p = MakeFeasibleDeviationProblem(rng, 20);
      binding += SolveAndCheckKkt(prob, solver, p, dw);
      ExpectWithinLimits(p, dw, true);

      RandomMptp wild = MakeRandomMptp(rng, 20, true);
      wild.limits.mode = LimitMode::kDeviation;
      wild.limits.speed_cap_rad_s = rng.Uniform(0.5, 3.0);
      wild.limits.increment_cap_rad_s = rng.Uniform(0.05, 0.5);
      wild.step.previous_command_rad_s = wild.limits.speed_cap_rad_s * rng.Uniform(-1, 1);
      SolveAndCheckKkt(prob, solver, wild, dw);
      ExpectWithinLimits(wild, dw, false);
    }
  }
  // not vacuous: the limits decided many of the 2000 feasible problems
  EXPECT_GT(binding, 300);
}

// absolute mode with the caps above the limits is the paper's Formula (37): the same box
// as without caps, bit for bit
TEST(LimitModes, CapsAboveTheLimitsLeaveAbsoluteModeAsPrinted) {
  RandomStream rng = RandomStream::FromKey(37);
  MptpProblem prob;
  prob.Setup(MptpParams{});
  QpData plain, capped;
  plain.Resize(1, 0);
  capped.Resize(1, 0);
  for (int trial = 0; trial < 200; ++trial) {
    RandomMptp p = MakeRandomMptp(rng, 20, true);
    prob.Build(p.step, p.limits, plain);
    ControlLimits lim = p.limits;
    lim.speed_cap_rad_s = 1.5 * lim.speed_max_rad_s;
    lim.increment_cap_rad_s = 1.5 * lim.increment_max_rad_s;
    prob.Build(p.step, lim, capped);
    EXPECT_EQ(plain.x_lower(0), capped.x_lower(0));
    EXPECT_EQ(plain.x_upper(0), capped.x_upper(0));
  }
}

// a caps-bound reference: the deviation limit asks for a speed beyond the cap, and the
// command rides the cap
TEST(LimitModes, TheCapWinsOverTheDeviationBound) {
  MptpParams m;
  ControllerParams params;
  params.kind = ControllerKind::kMptp;
  params.limits.mode = LimitMode::kDeviation;
  params.limits.speed_max_rad_s = 0.1;
  params.limits.increment_max_rad_s = 10.0;
  params.limits.speed_cap_rad_s = 1.0;
  auto c = MakeController(params);
  // the reference runs at 3 rad/s: W_r - W~max = 2.9 is out of the cap's reach
  std::vector<double> ref(21);
  PositionControlInput in;
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i <= 20; ++i) ref[i] = 3.0 * 0.01 * (k + i);
    in.time_s = 0.01 * k;
    in.motor_angle_rad = 0.01 * k * 1.0;
    in.reference_rad = ref.data();
    in.reference_count = 21;
    const PositionControlOutput out = c->Step(in);
    EXPECT_LE(std::abs(out.speed_command_rad_s), 1.0);
    if (k > 0) {
      EXPECT_EQ(out.speed_command_rad_s, 1.0);
    }
  }
}

// anti-windup: while the drive reports saturation, W(k-1) is the measured speed, so every
// controller's next command is within one increment of what the drum really does
TEST(LimitModes, SaturationRestartsEveryControllerFromTheMeasuredSpeed) {
  for (ControllerKind kind :
       {ControllerKind::kPi, ControllerKind::kAdrc, ControllerKind::kMptp, ControllerKind::kPsoMptp}) {
    ControllerParams params = DefaultControllerParams(kind, 0.01, 125.0);
    params.limits.speed_max_rad_s = 10.0;
    params.limits.increment_max_rad_s = 0.5;
    auto c = MakeController(params);
    std::vector<double> ref(21);
    PositionControlInput in;
    in.reference_rad = ref.data();
    in.reference_count = 21;
    // a reference running away at 8 rad/s; the drum, saturated, manages 2 rad/s
    double theta = 0.0, commanded = 0.0;
    for (int k = 0; k < 300; ++k) {
      for (int i = 0; i <= 20; ++i) ref[i] = 8.0 * 0.01 * (k + i);
      in.motor_angle_rad = theta;
      in.motor_speed_rad_s = std::min(commanded, 2.0);
      in.drive_saturated = commanded > 2.0;
      const PositionControlOutput out = c->Step(in);
      if (in.drive_saturated) {
        EXPECT_LE(std::abs(out.speed_command_rad_s - in.motor_speed_rad_s), 0.5 + 1e-12)
            << ControllerKindName(kind) << " k " << k;
      }
      commanded = out.speed_command_rad_s;
      theta += 0.01 * std::min(commanded, 2.0);
    }
    // it did saturate: the test is not vacuous
    EXPECT_GT(commanded, 2.0) << ControllerKindName(kind);
  }
}

}  // namespace
}  // namespace heavesim
