// The mpc: its prediction against a simulation of the lagged plant, and its tracking of
// a moving reference on that plant against the MPTP's, which ignores the lag.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "control/active_set_qp.h"
#include "control/mpc_controller.h"
#include "control/mpc_problem.h"
#include "control/position_controller.h"
#include "control/speed_bounds.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

// the plant the mpc models, integrated numerically (classical Runge-Kutta, 100 steps
// per period, on omega' = (W - omega) / tau, theta' = c omega): independent of the
// closed form the problem uses; its error, (h / tau)^4 ~ 1e-7 relative, is far inside
// the 1e-9 rad the test allows on angles of order 0.1 rad
struct LaggedPlant {
  double tau, c, theta = 0.0, omega = 0.0;
  void Hold(double w, double period_s) {
    const int n = 100;
    const double h = period_s / n;
    auto f = [&](double om) { return (w - om) / tau; };
    for (int s = 0; s < n; ++s) {
      const double k1 = f(omega), k2 = f(omega + 0.5 * h * k1), k3 = f(omega + 0.5 * h * k2), k4 = f(omega + h * k3);
      const double l1 = c * omega, l2 = c * (omega + 0.5 * h * k1), l3 = c * (omega + 0.5 * h * k2),
                   l4 = c * (omega + h * k3);
      theta += h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
      omega += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
};

TEST(Mpc, PredictionIsTheLaggedPlantsRollout) {
  RandomStream rng = RandomStream::FromKey(51);
  MpcParams params;
  params.prediction_horizon = 25;
  params.control_horizon = 4;
  params.speed_loop_lag_s = 0.008;
  MpcProblem prob;
  prob.Setup(params, 0.01);
  QpData qp;
  qp.Resize(4, 3);
  ControlLimits free;
  free.speed_max_rad_s = free.increment_max_rad_s = 1e9;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> ref(26, 0.0);  // reference 0: e is the angle itself
    MpcStep st;
    st.projection = rng.Uniform(0.5, 1.0);
    st.motor_angle_rad = rng.Uniform(-0.1, 0.1);
    st.motor_speed_rad_s = rng.Uniform(-2, 2);
    st.previous_command_rad_s = rng.Uniform(-2, 2);
    st.previous_reference_step_rad = 0.0;
    st.reference_rad = ref.data();
    st.reference_count = 26;
    prob.Build(st, free, qp);
    Eigen::VectorXd dw(4);
    for (int l = 0; l < 4; ++l) dw(l) = rng.Uniform(-1, 1);
    const Eigen::VectorXd predicted = prob.free_response() + prob.phi() * dw;

    LaggedPlant plant{params.speed_loop_lag_s, st.projection, st.motor_angle_rad, st.motor_speed_rad_s};
    double w = st.previous_command_rad_s;
    for (int i = 0; i < 25; ++i) {
      if (i < 4) w += dw(i);
      plant.Hold(w, 0.01);
      EXPECT_NEAR(predicted(i), plant.theta, 1e-9) << "trial " << trial << " i " << i;
    }
  }
}

// the RMS tracking error over the last 4 s of a 1 rad, 0.83 rad/s sine on the lagged
// plant, preview exact, each controller with the tuning rule's weights and no limits
double TrackingError(ControllerKind kind, double lag_s, double mpc_r_weight = -1.0) {
  ControllerParams p = DefaultControllerParams(kind, 0.01, 125.66);
  if (mpc_r_weight >= 0.0) p.mpc.r_weight = mpc_r_weight;
  p.limits.speed_max_rad_s = p.limits.increment_max_rad_s = 1e9;
  p.mptp.form = MptpForm::kHoldSpeed;
  p.mpc.speed_loop_lag_s = lag_s;
  auto c = MakeController(p);
  LaggedPlant plant{0.008, 1.0};
  std::vector<double> ref(31);
  auto r = [](double t) { return std::sin(0.83 * t); };
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    for (int i = 0; i <= 30; ++i) ref[i] = r(0.01 * (k + i));
    PositionControlInput in;
    in.motor_angle_rad = plant.theta;
    in.motor_speed_rad_s = plant.omega;
    in.reference_rad = ref.data();
    in.reference_count = 31;
    const double w = c->Step(in).speed_command_rad_s;
    plant.Hold(w, 0.01);
    if (k >= 600) {
      const double e = plant.theta - r(0.01 * (k + 1));
      sum2 += e * e;
      ++n;
    }
  }
  return std::sqrt(sum2 / n);
}

TEST(Mpc, ModellingTheLagTracksBetterThanTheMptp) {
  // oracle: the MPTP on the same plant (Nc = 1, W taken as reached at once), which lags
  // the sine by 4.3e-3 rad RMS (measured); the mpc with the rule's weights, moving every
  // period with the lag in its model, must do at least 5x better (measured 1.1e-4, what
  // R leaves). Without a move penalty the model is all that limits it: with the lag it
  // tracks to rounding (7e-15), told tau = 0 it keeps 4e-5; at least 100x between them
  const double mptp = TrackingError(ControllerKind::kMptp, 0.0);
  const double mpc_rule = TrackingError(ControllerKind::kMpc, 0.008);
  EXPECT_LT(mpc_rule, mptp / 5.0) << "mptp " << mptp << " mpc " << mpc_rule;
  const double mpc = TrackingError(ControllerKind::kMpc, 0.008, 0.0);
  const double mpc_blind = TrackingError(ControllerKind::kMpc, 0.0, 0.0);
  RecordProperty("mptp_rms_rad", std::to_string(mptp));
  RecordProperty("mpc_rms_rad", std::to_string(mpc));
  EXPECT_GT(mptp, 1e-3);
  EXPECT_GT(mpc_blind, mpc * 100.0) << "blind " << mpc_blind << " mpc " << mpc;
}

TEST(Mpc, HotStartGivesTheColdStartsCommandsInFewerIterations) {
  // oracle: each period's QP, as the controller built it, solved again from the cold
  // start (the moves nearest 0, an empty working set): the QP is strictly convex, so
  // both starts must find its one minimiser (1e-9 rad/s on moves of order 0.01). The
  // sine needs 0.83 rad/s and the limits allow 0.5 rad/s and 0.02 rad/s per period, so
  // the speed rows and the increment box bind on most periods; there the hot start
  // (the last plan one move on) must take fewer than half the cold start's iterations
  // (measured: 3,106 against 31,017 over the 1000 periods).
  ControllerParams p = DefaultControllerParams(ControllerKind::kMpc, 0.01, 125.66);
  p.limits.speed_max_rad_s = 0.5;
  p.limits.increment_max_rad_s = 0.02;
  auto controller = MakeController(p);
  const auto* mpc = dynamic_cast<const MpcController*>(controller.get());
  ASSERT_NE(mpc, nullptr);
  const int nc = p.mpc.control_horizon;
  ActiveSetQp cold;
  cold.Setup(nc, nc - 1);
  Eigen::VectorXd start(nc), scratch(nc);
  LaggedPlant plant{0.008, 1.0};
  std::vector<double> ref(31);
  long hot_iterations = 0, cold_iterations = 0;
  int binding = 0;
  for (int k = 0; k < 1000; ++k) {
    for (int i = 0; i <= 30; ++i) ref[i] = std::sin(0.83 * 0.01 * (k + i));
    PositionControlInput in;
    in.motor_angle_rad = plant.theta;
    in.motor_speed_rad_s = plant.omega;
    in.reference_rad = ref.data();
    in.reference_count = 31;
    const double w = controller->Step(in).speed_command_rad_s;
    const ActiveSetQp& hot = mpc->solver();
    ASSERT_EQ(hot.info().status, kSolveSolved) << k;
    cold.data() = hot.data();
    FeasibleStart(cold.data(), start, scratch);
    ASSERT_EQ(cold.Solve(start).status, kSolveSolved) << k;
    ASSERT_NEAR(hot.x()(0), cold.x()(0), 1e-9) << "period " << k;
    hot_iterations += hot.info().iterations;
    cold_iterations += cold.info().iterations;
    binding += cold.active_count() > 0;
    plant.Hold(w, 0.01);
  }
  EXPECT_GT(binding, 500);
  EXPECT_LT(hot_iterations, cold_iterations / 2) << "hot " << hot_iterations << " cold " << cold_iterations;
  RecordProperty("hot_iterations", std::to_string(hot_iterations));
  RecordProperty("cold_iterations", std::to_string(cold_iterations));
}

}  // namespace
}  // namespace heavesim
