// PSO-MPTP against the exact QP, and its determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "control/active_set_qp.h"
#include "control/mptp_problem.h"
#include "control/pso_qp.h"
#include "control_test_util.h"

namespace heavesim {
namespace {

using control_test::MakeRandomMptp;
using control_test::RandomMptp;
using control_test::RunPlant;
using control_test::Trace;

// oracle: the exact Nc = 1 solution (closed form, itself checked against brute force).
// tolerance: cost within 1e-6 relative with the default swarm (30 particles, 60
// iterations, w 0.7, c1 = c2 = 1.5). Why achievable: the cost is a parabola, so a 1e-6
// relative cost gap allows |x - x*| ~ sqrt(2e-6 J* / H), about 7e-5 of the interval for
// these problems (H w^2 / J* <= ~450); the swarm's mean dynamics contract by sqrt(w) =
// 0.84 per iteration, ~3e-5 after 60, and the damping wall keeps it from stagnating on
// a bound. Measured worst over 40000 problems: 8e-10 (40 iterations: 6e-7, no margin).
TEST(PsoMptp, ReachesTheExactOptimumForNc1) {
  RandomStream rng = RandomStream::FromKey(31);
  MptpParams m;
  MptpProblem prob;
  prob.Setup(m);
  PsoQp pso;
  pso.Setup(1, 0, PsoSettings{}, 77);
  double worst = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const RandomMptp p = MakeRandomMptp(rng, 20, trial % 2 == 0);
    prob.Build(p.step, p.limits, pso.data());
    const double x = SolveScalarQp(pso.data());
    const double exact = pso.data().Objective(&x);
    ASSERT_EQ(pso.Solve().status, kSolveSolved);
    const double gap = (pso.info().cost - exact) / exact;
    EXPECT_GE(gap, -1e-12);  // nothing beats the exact optimum
    EXPECT_LE(gap, 1e-6);
    worst = std::max(worst, gap);
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", worst);
  RecordProperty("worst_relative_gap", text);
}

// Nc = 3. oracle: the active-set solution (KKT-checked). With Wmax out of reach (box
// only) the swarm converges as for Nc = 1: 1e-6 relative (measured worst 1e-8). With
// the cumulative rows of (36) binding, entered as an L1 penalty, gbest PSO stalls on
// their slanted faces: stated tolerance 1e-2 relative (measured on these 300: median 0,
// p90 1.6e-5, worst 5.2e-3; 7.6e-3 on 300 with looser limits; 1000 iterations still
// leave 2e-3). The first move
// stays inside its exact interval either way, so the applied W obeys (36)/(37).
TEST(PsoMptp, NearTheExactOptimumForNc3) {
  for (bool rows_bind : {false, true}) {
    RandomStream rng = RandomStream::FromKey(32);
    MptpParams m;
    m.control_horizon = 3;
    MptpProblem prob;
    prob.Setup(m);
    PsoQp pso;
    pso.Setup(3, 2, PsoSettings{}, 78);
    ActiveSetQp exact;
    exact.Setup(3, 2);
    for (int trial = 0; trial < 300; ++trial) {
      RandomMptp p = MakeRandomMptp(rng, 20, true);
      if (!rows_bind) p.limits.speed_max_rad_s = 100.0;
      prob.Build(p.step, p.limits, pso.data());
      prob.Build(p.step, p.limits, exact.data());
      ASSERT_EQ(exact.Solve(Eigen::VectorXd::Zero(3)).status, kSolveSolved);
      pso.Solve();
      const double gap = (pso.penalised_objective() - exact.info().cost) / exact.info().cost;
      EXPECT_GE(gap, -1e-12);
      EXPECT_LE(gap, rows_bind ? 1e-2 : 1e-6) << "rows bind " << rows_bind;
      EXPECT_GE(pso.x()(0), pso.data().x_lower(0));
      EXPECT_LE(pso.x()(0), pso.data().x_upper(0));
    }
  }
}

Trace RunPso(std::uint64_t seed, int nc) {
  ControllerParams p = DefaultControllerParams(ControllerKind::kPsoMptp, 0.01, 100.0);
  p.seed = seed;
  p.mptp.control_horizon = nc;
  auto c = MakeController(p);
  return RunPlant(*c, [](double t) { return 0.5 * std::sin(0.83 * t) + 0.2 * (t > 1.0); }, 0.01, 300);
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// oracle: the run itself. Same seed: the same commands bit for bit (a fresh controller,
// and the same controller after Reset()); another seed: other draws, so the commands
// differ somewhere (at rounding level, as both are near the same optimum)
TEST(PsoMptp, SameSeedSameRun) {
  for (int nc : {1, 3}) {
    const Trace a = RunPso(5, nc), b = RunPso(5, nc), c = RunPso(6, nc);
    EXPECT_TRUE(SameBits(a.command_rad_s, b.command_rad_s));
    EXPECT_FALSE(SameBits(a.command_rad_s, c.command_rad_s));
  }
  ControllerParams p = DefaultControllerParams(ControllerKind::kPsoMptp, 0.01, 100.0);
  auto ctl = MakeController(p);
  auto ref = [](double t) { return 0.3 * std::sin(2.0 * t); };
  const Trace first = RunPlant(*ctl, ref, 0.01, 200);
  ctl->Reset();
  const Trace again = RunPlant(*ctl, ref, 0.01, 200);
  EXPECT_TRUE(SameBits(first.command_rad_s, again.command_rad_s));
}

// the swarm's generator is splitmix64, fixed by its definition (from the state 0 its first
// output is 0xe220a8397b1dcdaf, Steele, Lea and Flood's reference value), and Unit() is our
// exact 53-bit conversion; the controller's draws are those of SplitMixStream
TEST(PsoMptp, RandomSourceIsPortable) {
  std::uint64_t state = 0;
  EXPECT_EQ(SplitMix64Next(&state), 0xe220a8397b1dcdafULL);
  SplitMixStream rng = SplitMixStream::FromKey(5489);
  std::uint64_t raw = 5489;
  for (int i = 0; i < 100; ++i) {
    const double u = rng.Unit();
    EXPECT_EQ(u, static_cast<double>(SplitMix64Next(&raw) >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace heavesim
