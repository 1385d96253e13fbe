// Formula (37) at every step, exactly, under references no controller can follow.
#include <gtest/gtest.h>

#include <cmath>

#include "control/position_controller.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::RunPlant;
using control_test::Trace;

struct Case {
  ControllerKind kind;
  int nc;
  MptpForm form;
};

const Case kCases[] = {
    {ControllerKind::kMptp, 1, MptpForm::kPaperDeviation},
    {ControllerKind::kMptp, 1, MptpForm::kHoldSpeed},
    {ControllerKind::kMptp, 4, MptpForm::kPaperDeviation},
    {ControllerKind::kMptp, 4, MptpForm::kHoldSpeed},
    {ControllerKind::kPsoMptp, 1, MptpForm::kPaperDeviation},
    {ControllerKind::kPsoMptp, 3, MptpForm::kHoldSpeed},
    {ControllerKind::kPi, 1, MptpForm::kPaperDeviation},
    {ControllerKind::kAdrc, 1, MptpForm::kPaperDeviation},
};

// oracle: the bounds themselves, compared in double with no tolerance, as a caller would
// compare them: |W(k)| <= Wmax and |W(k) - W(k-1)| <= dWmax, W(-1) = 0 (start at rest).
// The limits are odd numbers so that W(k-1) + dWmax rounds; each bound must also be
// reached (else the test would prove nothing).
void ExpectLimitsHold(const Trace& tr, const ControlLimits& lim) {
  double prev = 0.0;
  bool speed_reached = false, increment_reached = false;
  for (size_t k = 0; k < tr.command_rad_s.size(); ++k) {
    const double w = tr.command_rad_s[k];
    ASSERT_LE(std::abs(w), lim.speed_max_rad_s) << "step " << k;
    ASSERT_LE(std::abs(w - prev), lim.increment_max_rad_s) << "step " << k;
    ASSERT_EQ(tr.increment_rad_s[k], w - prev) << "step " << k;
    ASSERT_GT(tr.info[k].status, 0) << "step " << k;
    speed_reached |= std::abs(w) >= lim.speed_max_rad_s * (1 - 1e-12);
    increment_reached |= std::abs(w - prev) >= lim.increment_max_rad_s * (1 - 1e-12);
    prev = w;
  }
  EXPECT_TRUE(speed_reached);
  EXPECT_TRUE(increment_reached);
}

// a 5 m/s rope-speed ramp on the r / G = 1 m drum (5 rad/s at the motor) against
// Wmax = 1.0000000000000002 rad/s: the command saturates and stays there
TEST(Constraints, RampFiveTimesFasterThanWmax) {
  for (const Case& c : kCases) {
    ControllerParams p = DefaultControllerParams(c.kind, 0.01, 100.0);
    p.mptp.control_horizon = c.nc;
    p.mptp.form = c.form;
    p.limits = {std::nextafter(1.0, 2.0), 0.0123456789};
    auto ctl = MakeController(p);
    SCOPED_TRACE(std::string(ctl->name()) + " nc " + std::to_string(c.nc));
    const Trace tr = RunPlant(*ctl, [](double t) { return 5.0 * t; }, 0.01, 400);
    ExpectLimitsHold(tr, p.limits);
    // exact solutions sit on the bound; PSO with Nc > 1 (penalised rows) only near it
    if (c.kind != ControllerKind::kPsoMptp || c.nc == 1) {
      EXPECT_EQ(tr.command_rad_s.back(), p.limits.speed_max_rad_s);
    }
  }
}

// a large wave (5 rad at 2 rad/s: 10 rad/s and 20 rad/s^2 demanded) with random limits
// (Wmax 0.3..2 rad/s, dWmax 0.03..0.15 rad/s per step: Wmax is reachable within a
// quarter period): both bounds bind in both directions, over and over
TEST(Constraints, FastWaveWithRandomLimits) {
  RandomStream rng = RandomStream::FromKey(11);
  for (const Case& c : kCases) {
    for (int trial = 0; trial < 3; ++trial) {
      ControllerParams p = DefaultControllerParams(c.kind, 0.01, 100.0);
      p.mptp.control_horizon = c.nc;
      p.mptp.form = c.form;
      p.limits = {rng.Uniform(0.3, 2.0), rng.Uniform(0.03, 0.15)};
      auto ctl = MakeController(p);
      SCOPED_TRACE(std::string(ctl->name()) + " nc " + std::to_string(c.nc));
      const Trace tr = RunPlant(*ctl, [](double t) { return 5.0 * std::sin(2.0 * t); }, 0.01, 800);
      ExpectLimitsHold(tr, p.limits);
    }
  }
}

}  // namespace
}  // namespace heavesim
