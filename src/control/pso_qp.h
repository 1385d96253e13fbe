// Particle swarm solver of the same dense QP as active_set_qp.h (the "PSO" of PSO-MPTP,
// Formula 39 and Figure 6), so the two compare like with like (docs/design.md, OSQP-shaped
// solvers):
// PsoSettings -> Setup (allocates the swarm) -> fill data() -> Solve (allocates
// nothing) -> x(), info().
// Standard global-best PSO with inertia weight, per particle i and dimension d:
//   v = w v + c1 r1 (pbest_i - x) + c2 r2 (gbest - x),  |v_d| <= vclamp (hi_d - lo_d)
//   x = x + v, then a component past a wall is put on the wall and its velocity
//   reversed and scaled by a uniform factor (the "damping" boundary, Huang & Mohan 2005)
// r1, r2 uniform on [0, 1) from the seed's random stream "control.pso" (common/random.h); gbest is updated after each
// sweep of the swarm. Why damping and not an absorbing wall (v = 0): when the optimum
// lies just inside a wall, absorbed particles collapse on the wall point, where
// x = pbest = gbest makes the update zero for good; that left about 1 in 1000 random
// Nc = 1 problems 1e-5..1e-2 (relative) above the optimum, at any iteration count. The box carries Formula (37) and the first row of (36), so for
// Nc = 1 the feasible interval is searched exactly. The other rows of (36) (Nc > 1)
// enter as an exact L1 penalty, weight = penalty_factor x a bound of |grad J| over the
// box (larger than any multiplier of those rows, so the penalised minimiser is the
// constrained one); particles may end slightly outside those rows.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "common/random.h"
#include "control/qp_data.h"
#include "control/solve_info.h"
#include "common/state_archive.h"

namespace heavesim {

class PsoQp {
 public:
  /// n variables, m penalised rows; allocates the swarm. The generator is seeded here,
  /// with the stream "control.pso" of `seed` (the scenario seed).
  void Setup(int n, int m, const PsoSettings& settings, std::uint64_t seed);
  /// Restarts the random sequence (Reset of the controller).
  void Reseed(std::uint64_t seed) { rng_.Reseed(seed, streams::kControlPso); }
  /// The random stream's position (the swarm itself is drawn afresh every Solve).
  void SaveState(StateWriter& out) const { out.PutString(rng_.StateText()); }
  void LoadState(StateReader& in) { rng_.SetStateText(in.GetString()); }

  QpData& data() { return data_; }
  const QpData& data() const { return data_; }

  /// Runs settings.iterations sweeps from a random swarm. Allocates nothing.
  /// info.cost is the unpenalised objective at the returned point.
  const SolveInfo& Solve();

  const Eigen::VectorXd& x() const { return gbest_; }
  const SolveInfo& info() const { return info_; }
  /// Objective plus penalty at x().
  double penalised_objective() const { return gbest_f_; }

 private:
  double Fitness(const double* x) const;

  PsoSettings settings_;
  QpData data_;
  // splitmix64: a swarm step draws 2 n numbers per particle, and mt19937_64 cost 5.4 ns a
  // draw here against 0.9 (docs/benchmarks.md, "Issue 13: the swarm's random numbers")
  SplitMixStream rng_;
  int n_ = 0, m_ = 0;
  Eigen::MatrixXd pos_, vel_, pbest_;  // n x swarm: one column per particle
  Eigen::VectorXd pbest_f_;            // swarm
  Eigen::VectorXd gbest_, vmax_;       // n
  double gbest_f_ = 0.0;
  double penalty_weight_ = 0.0;
  SolveInfo info_;
};

}  // namespace heavesim
