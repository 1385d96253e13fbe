#include "control/pso_qp.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace heavesim {

void PsoQp::Setup(int n, int m, const PsoSettings& settings, std::uint64_t seed) {
  settings_ = settings;
  n_ = n;
  m_ = m;
  data_.Resize(n, m);
  rng_.Reseed(seed, streams::kControlPso);
  const int s = settings.swarm_size;
  pos_.setZero(n, s);
  vel_.setZero(n, s);
  pbest_.setZero(n, s);
  pbest_f_.setZero(s);
  gbest_.setZero(n);
  vmax_.setZero(n);
  info_ = SolveInfo{};
}

double PsoQp::Fitness(const double* x) const {
  double f = data_.Objective(x);
  if (m_ == 0) return f;
  // exact L1 penalty on the rows of Formula (36) beyond the first
  double violation = 0.0;
  for (int r = 0; r < m_; ++r) {
    double ax = 0.0;
    for (int j = 0; j < n_; ++j) ax += data_.A(r, j) * x[j];
    violation += std::max(0.0, data_.row_lower(r) - ax) + std::max(0.0, ax - data_.row_upper(r));
  }
  return f + penalty_weight_ * violation;
}

const SolveInfo& PsoQp::Solve() {
  const auto t0 = std::chrono::steady_clock::now();
  const int s = settings_.swarm_size;
  const Eigen::VectorXd& lo = data_.x_lower;
  const Eigen::VectorXd& hi = data_.x_upper;
  for (int d = 0; d < n_; ++d) vmax_(d) = settings_.velocity_clamp * (hi(d) - lo(d));

  // |grad J| <= |g|_inf + |H|_inf max|x| on the box: the penalty weight's scale
  if (m_ > 0) {
    double hnorm = 0.0, xmax = 0.0;
    for (int i = 0; i < n_; ++i) {
      hnorm = std::max(hnorm, data_.H.row(i).cwiseAbs().sum());
      xmax = std::max({xmax, std::abs(lo(i)), std::abs(hi(i))});
    }
    penalty_weight_ = settings_.penalty_factor * (data_.g.cwiseAbs().maxCoeff() + hnorm * xmax);
  }

  // a random swarm in the box; the best particle is the first gbest
  int best = 0;
  for (int p = 0; p < s; ++p) {
    for (int d = 0; d < n_; ++d) {
      pos_(d, p) = rng_.Uniform(lo(d), hi(d));
      vel_(d, p) = rng_.Uniform(-vmax_(d), vmax_(d));
    }
    pbest_.col(p) = pos_.col(p);
    pbest_f_(p) = Fitness(&pos_(0, p));
    if (pbest_f_(p) < pbest_f_(best)) best = p;
  }
  gbest_ = pbest_.col(best);
  gbest_f_ = pbest_f_(best);

  const double w = settings_.inertia, c1 = settings_.cognitive, c2 = settings_.social;
  for (int it = 0; it < settings_.iterations; ++it) {
    for (int p = 0; p < s; ++p) {
      // velocity and position update, clamped to vmax and projected onto the box
      for (int d = 0; d < n_; ++d) {
        const double r1 = rng_.Unit(), r2 = rng_.Unit();
        double v = w * vel_(d, p) + c1 * r1 * (pbest_(d, p) - pos_(d, p)) +
                   c2 * r2 * (gbest_(d) - pos_(d, p));
        v = std::clamp(v, -vmax_(d), vmax_(d));
        double x = pos_(d, p) + v;
        // damping wall: clip, reverse the velocity and shrink it by a random factor
        if (x < lo(d)) x = lo(d), v = -v * rng_.Unit();
        if (x > hi(d)) x = hi(d), v = -v * rng_.Unit();
        pos_(d, p) = x;
        vel_(d, p) = v;
      }
      // whether a particle improves is a coin toss, which a branch here mispredicted
      // about half the time: the personal best is taken by masks instead (the same values)
      const double f = Fitness(&pos_(0, p));
      const std::uint64_t take = 0 - static_cast<std::uint64_t>(f < pbest_f_(p));
      pbest_f_(p) = std::min(pbest_f_(p), f);  // f < best ? f : best
      for (int d = 0; d < n_; ++d) {
        const std::uint64_t x = std::bit_cast<std::uint64_t>(pos_(d, p));
        const std::uint64_t best = std::bit_cast<std::uint64_t>(pbest_(d, p));
        pbest_(d, p) = std::bit_cast<double>((x & take) | (best & ~take));
      }
    }
    // synchronous global best: after the whole sweep
    for (int p = 0; p < s; ++p) {
      if (pbest_f_(p) < gbest_f_) gbest_f_ = pbest_f_(p), best = p;
    }
    gbest_ = pbest_.col(best);
  }

  info_.status = kSolveSolved;
  info_.iterations = settings_.iterations;
  info_.cost = data_.Objective(gbest_.data());
  info_.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return info_;
}

}  // namespace heavesim
