// The factory, the tuning rule, the validation messages and the input edge.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bench/support/closed_loop.h"
#include "common/field_error.h"
#include "control/position_controller.h"

namespace heavesim {
namespace {

const ControllerKind kAll[] = {ControllerKind::kPi, ControllerKind::kAdrc, ControllerKind::kMptp,
                               ControllerKind::kPsoMptp};

TEST(Factory, NamesRoundTrip) {
  for (ControllerKind k : kAll) {
    ControllerKind parsed = ControllerKind::kPi;
    ASSERT_TRUE(ParseControllerKind(ControllerKindName(k), &parsed));
    EXPECT_EQ(parsed, k);
    ControllerParams p;
    p.kind = k;
    EXPECT_STREQ(MakeController(p)->name(), ControllerKindName(k));
  }
  ControllerKind untouched = ControllerKind::kAdrc;
  EXPECT_FALSE(ParseControllerKind("pid", &untouched));
  EXPECT_EQ(untouched, ControllerKind::kAdrc);
}

// oracle: the rule of README.md written out by hand for three (T, w_s) pairs
TEST(Factory, TuningRule) {
  // T = 10 ms, w_s = 100 rad/s: w_c = min(20, 20) = 20; the struct defaults are this
  const ControllerParams d = DefaultControllerParams(ControllerKind::kMptp, 0.01, 100.0);
  const ControllerParams s;
  EXPECT_EQ(d.pi.kp_1ps, s.pi.kp_1ps);
  EXPECT_EQ(d.pi.ki_1ps2, s.pi.ki_1ps2);
  EXPECT_EQ(d.adrc.controller_bandwidth_radps, s.adrc.controller_bandwidth_radps);
  EXPECT_EQ(d.adrc.observer_bandwidth_radps, s.adrc.observer_bandwidth_radps);
  EXPECT_EQ(d.adrc.b0, s.adrc.b0);
  EXPECT_NEAR(d.mptp.r_weight, s.mptp.r_weight, 1e-15);  // 0.1 * 1e-4 * 2870
  EXPECT_EQ(d.mptp.q_weight, s.mptp.q_weight);
  EXPECT_EQ(d.pso.iterations, s.pso.iterations);
  // a slow speed loop sets w_c: w_s = 50 -> 10 rad/s
  const ControllerParams slow = DefaultControllerParams(ControllerKind::kPi, 0.001, 50.0);
  EXPECT_DOUBLE_EQ(slow.pi.kp_1ps, 10.0);
  EXPECT_DOUBLE_EQ(slow.pi.ki_1ps2, 25.0);
  EXPECT_DOUBLE_EQ(slow.adrc.observer_bandwidth_radps, 40.0);
  EXPECT_NEAR(slow.mptp.r_weight, 0.1 * 1e-6 * 2870, 1e-18);
  // a slow sampling sets it: T = 50 ms -> 1 / (5 T) = 4 rad/s
  const ControllerParams coarse = DefaultControllerParams(ControllerKind::kAdrc, 0.05, 1000.0);
  EXPECT_DOUBLE_EQ(coarse.adrc.controller_bandwidth_radps, 4.0);
  EXPECT_THROW(DefaultControllerParams(ControllerKind::kPi, 0.0, 100.0), std::invalid_argument);
}

TEST(Factory, LimitsFromRope) {
  // Formula (37) on a 0.5 m drum behind a 10:1 gearbox: 20 rad/s and 10 rad/s per step
  const ControlLimits l = LimitsFromRope(1.0, 0.5, 0.5, 10.0);
  EXPECT_DOUBLE_EQ(l.speed_max_rad_s, 20.0);
  EXPECT_DOUBLE_EQ(l.increment_max_rad_s, 10.0);
}

TEST(Factory, ValidationThrowsAStructuredFieldError) {
  ControllerParams p;
  p.kind = ControllerKind::kAdrc;
  p.adrc.b0 = 0;
  try {
    MakeController(p);
    ADD_FAILURE() << "no error";
  } catch (const FieldErrorException& e) {
    EXPECT_EQ(e.error().field_path, "control.adrc.b0");
    EXPECT_EQ(e.error().message, "must be > 0, got 0");
  }
  try {
    LimitsFromRope(1.0, 0.5, 0.25, -40.0);
    ADD_FAILURE() << "no error";
  } catch (const FieldErrorException& e) {
    EXPECT_EQ(e.error().field_path, "control.gear_ratio");
  }
}

TEST(Factory, ValidationNamesTheFieldAndValue) {
  auto message = [](ControllerParams p) {
    try {
      MakeController(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ControllerParams p;
  p.kind = ControllerKind::kPi;
  p.pi.kp_1ps = -1;
  EXPECT_EQ(message(p), "control.pi.kp_1ps: must be >= 0, got -1");
  p = ControllerParams{};
  p.limits.increment_max_rad_s = 0;
  EXPECT_EQ(message(p), "control.limits.increment_max_rad_s: must be > 0, got 0");
  p = ControllerParams{};
  p.mptp.control_horizon = 21;
  EXPECT_EQ(message(p),
            "control.mptp.control_horizon: must be in [1, min(prediction_horizon, 100)], got 21");
  p = ControllerParams{};
  p.kind = ControllerKind::kPsoMptp;
  p.pso.swarm_size = 0;
  EXPECT_EQ(message(p), "control.pso.swarm_size: must be in [1, 100000], got 0");
}

// a bad input holds W(k-1) and says so; a good one after it carries on
TEST(Factory, InvalidInputHoldsTheCommand) {
  for (ControllerKind k : kAll) {
    ControllerParams p;
    p.kind = k;
    auto c = MakeController(p);
    const double ref[2] = {0.1, 0.1};
    PositionControlInput in;
    in.reference_rad = ref;
    in.reference_count = 2;
    const PositionControlOutput good = c->Step(in);
    EXPECT_EQ(good.info.status, kSolveSolved);
    EXPECT_GT(good.speed_command_rad_s, 0.0);
    for (double c_bad : {0.0, -0.5, 1.5, std::nan("")}) {
      PositionControlInput bad = in;
      bad.projection = c_bad;
      const PositionControlOutput out = c->Step(bad);
      EXPECT_EQ(out.info.status, kSolveInvalidInput) << ControllerKindName(k);
      EXPECT_EQ(out.speed_command_rad_s, good.speed_command_rad_s);
      EXPECT_EQ(out.increment_rad_s, 0.0);
    }
    PositionControlInput none = in;
    none.reference_count = 0;
    EXPECT_EQ(c->Step(none).info.status, kSolveInvalidInput);
    EXPECT_EQ(c->Step(in).info.status, kSolveSolved);
  }
}

// the first call starts from the measured speed (clipped to Wmax): no jump on switch-in
TEST(Factory, BumplessStart) {
  for (ControllerKind k : kAll) {
    ControllerParams p;
    p.kind = k;
    auto c = MakeController(p);
    const double ref[21] = {};
    PositionControlInput in;
    in.motor_speed_rad_s = 0.8;
    in.reference_rad = ref;
    in.reference_count = 21;
    const PositionControlOutput out = c->Step(in);
    EXPECT_LE(std::abs(out.speed_command_rad_s - 0.8), p.limits.increment_max_rad_s);
    EXPECT_EQ(out.increment_rad_s, out.speed_command_rad_s - 0.8) << ControllerKindName(k);
  }
}

// the benchmark workload runs and tracks (loose sanity bounds; the numbers are in the
// README): every controller within 5 % of the 0.5 rad wave amplitude, within the limits
TEST(Factory, ClosedLoopWorkload) {
  for (ControllerKind k : kAll) {
    ControllerParams p;
    p.kind = k;
    auto c = MakeController(p);
    const ClosedLoopResult r = RunClosedLoop(*c, ClosedLoopCase{}, 1500);
    EXPECT_EQ(r.steps, 1500);
    EXPECT_EQ(r.worst_status, kSolveSolved);
    EXPECT_LT(r.max_abs_error_rad, 0.025) << ControllerKindName(k);
    EXPECT_LE(r.max_abs_speed_rad_s, p.limits.speed_max_rad_s);
    EXPECT_LE(r.max_abs_increment_rad_s, p.limits.increment_max_rad_s);
  }
}

}  // namespace
}  // namespace heavesim
