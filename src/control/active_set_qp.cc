#include "control/active_set_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace heavesim {

bool CholeskyInPlace(Eigen::MatrixXd& a, int k) {
  for (int j = 0; j < k; ++j) {
    double d = a(j, j);
    for (int p = 0; p < j; ++p) d -= a(j, p) * a(j, p);
    if (!(d > 0.0)) return false;
    const double ljj = std::sqrt(d);
    a(j, j) = ljj;
    for (int i = j + 1; i < k; ++i) {
      double s = a(i, j);
      for (int p = 0; p < j; ++p) s -= a(i, p) * a(j, p);
      a(i, j) = s / ljj;
    }
  }
  return true;
}

void CholeskyForward(const Eigen::MatrixXd& l, int k, Eigen::VectorXd& z) {
  for (int i = 0; i < k; ++i) {
    double s = z(i);
    for (int p = 0; p < i; ++p) s -= l(i, p) * z(p);
    z(i) = s / l(i, i);
  }
}

void CholeskyBackward(const Eigen::MatrixXd& l, int k, Eigen::VectorXd& z) {
  for (int i = k - 1; i >= 0; --i) {
    double s = z(i);
    for (int p = i + 1; p < k; ++p) s -= l(p, i) * z(p);
    z(i) = s / l(i, i);
  }
}

void ActiveSetQp::Setup(int n, int m, const QpSettings& settings) {
  settings_ = settings;
  n_ = n;
  m_ = m;
  data_.Resize(n, m);
  L_.setZero(n, n);
  V_.setZero(n, n);
  M_.setZero(n, n);
  x_.setZero(n);
  q_.setZero(n);
  p_.setZero(n);
  h_.setZero(n);
  mu_.setZero(n);
  y_box_.setZero(n);
  y_rows_.setZero(m);
  active_.assign(n, 0);
  side_.assign(n, 0);
  in_set_.assign(n + m, 0);
  working_ = 0;
  info_ = SolveInfo{};
}

double ActiveSetQp::Dot(int c, const Eigen::VectorXd& v) const {
  if (c < n_) return v(c);
  const int r = c - n_;
  double s = 0.0;
  for (int j = 0; j < n_; ++j) s += data_.A(r, j) * v(j);
  return s;
}

bool ActiveSetQp::SolveEqualityStep() {
  // the step p minimises 1/2 p'Hp + q'p subject to a_i'p = 0 on the working set;
  // KKT: H p + q = sum_i mu_i s_i a_i, so mu = (A_w H^-1 A_w')^-1 A_w H^-1 q and
  // p = H^-1 (A_w' mu - q); mu are also the multipliers at x + p
  const int w = working_;
  for (int t = 0; t < w; ++t) {
    const int c = active_[t];
    for (int j = 0; j < n_; ++j) h_(j) = 0.0;
    if (c < n_) {
      h_(c) = side_[t];
    } else {
      for (int j = 0; j < n_; ++j) h_(j) = side_[t] * data_.A(c - n_, j);
    }
    CholeskyForward(L_, n_, h_);
    V_.col(t) = h_;
  }
  h_ = q_;
  CholeskyForward(L_, n_, h_);
  for (int a = 0; a < w; ++a) {
    for (int b = 0; b <= a; ++b) M_(a, b) = V_.col(a).dot(V_.col(b));
    mu_(a) = V_.col(a).dot(h_);
  }
  // the working set stays linearly independent (a blocking constraint has a'p != 0
  // while every working row has a'p = 0), so M is positive definite
  if (!CholeskyInPlace(M_, w)) return false;
  CholeskyForward(M_, w, mu_);
  CholeskyBackward(M_, w, mu_);
  for (int j = 0; j < n_; ++j) {
    double s = -h_(j);
    for (int t = 0; t < w; ++t) s += V_(j, t) * mu_(t);
    p_(j) = s;
  }
  CholeskyBackward(L_, n_, p_);
  return true;
}

const SolveInfo& ActiveSetQp::Solve(const Eigen::VectorXd& x_start) {
  const auto t0 = std::chrono::steady_clock::now();
  info_ = SolveInfo{};
  y_box_.setZero();
  y_rows_.setZero();
  working_ = 0;
  std::fill(in_set_.begin(), in_set_.end(), 0);
  auto finish = [&](int status) -> const SolveInfo& {
    info_.status = status;
    info_.cost = data_.Objective(x_.data());
    info_.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return info_;
  };

  // a feasible start: project onto the box, then check the rows
  for (int j = 0; j < n_; ++j) x_(j) = std::clamp(x_start(j), data_.x_lower(j), data_.x_upper(j));
  for (int r = 0; r < m_; ++r) {
    const double ax = Dot(n_ + r, x_);
    const double lo = data_.row_lower(r), hi = data_.row_upper(r);
    if (ax < lo - 1e-9 * (1.0 + std::abs(lo)) || ax > hi + 1e-9 * (1.0 + std::abs(hi))) {
      return finish(kSolveInfeasibleStart);
    }
  }
  L_ = data_.H;
  if (!CholeskyInPlace(L_, n_)) return finish(kSolveNonConvex);

  const int max_it = settings_.max_iterations > 0 ? settings_.max_iterations : 10 * (n_ + m_) + 10;
  const double inf = std::numeric_limits<double>::infinity();
  for (int it = 1; it <= max_it; ++it) {
    info_.iterations = it;
    q_.noalias() = data_.H * x_;
    q_ += data_.g;
    if (!SolveEqualityStep()) return finish(kSolveNonConvex);
    // n independent active constraints fix x: the step is zero (drop rounding noise)
    if (working_ == n_) p_.setZero();
    const double p_size = p_.cwiseAbs().maxCoeff();

    // the longest step along p that keeps every constraint outside the working set
    double alpha = 1.0;
    int block = -1, block_side = 0;
    for (int c = 0; c < n_ + m_; ++c) {
      if (in_set_[c]) continue;
      const double ap = Dot(c, p_);
      // a'p at rounding level: the step runs along the constraint, it cannot block
      const double a_size = c < n_ ? 1.0 : data_.A.row(c - n_).cwiseAbs().sum();
      if (std::abs(ap) <= 1e-14 * a_size * p_size) continue;
      const double ax = Dot(c, x_);
      const double lo = c < n_ ? data_.x_lower(c) : data_.row_lower(c - n_);
      const double hi = c < n_ ? data_.x_upper(c) : data_.row_upper(c - n_);
      const double t = ap < 0.0 ? (lo > -inf ? (lo - ax) / ap : inf) : (hi < inf ? (hi - ax) / ap : inf);
      if (t < alpha) {
        alpha = std::max(t, 0.0);
        block = c;
        block_side = ap < 0.0 ? +1 : -1;
      }
    }

    if (block < 0) {
      // full step: x + p minimises on the working set; optimal if every mu >= 0
      x_ += p_;
      const double scale = 1.0 + data_.g.cwiseAbs().maxCoeff() +
                           data_.H.cwiseAbs().maxCoeff() * x_.cwiseAbs().maxCoeff();
      int worst = -1;
      double worst_mu = -settings_.dual_tolerance * scale;
      for (int t = 0; t < working_; ++t) {
        if (mu_(t) < worst_mu) worst_mu = mu_(t), worst = t;
      }
      if (worst < 0) {
        // Hx + g = sum mu_i s_i a_i, so the OSQP multiplier of constraint i is -s_i mu_i
        for (int t = 0; t < working_; ++t) {
          const int c = active_[t];
          const double y = -side_[t] * mu_(t);
          if (c < n_) y_box_(c) = y; else y_rows_(c - n_) = y;
        }
        return finish(kSolveSolved);
      }
      // drop the constraint with the most negative multiplier
      in_set_[active_[worst]] = 0;
      active_[worst] = active_[working_ - 1];
      side_[worst] = side_[working_ - 1];
      --working_;
    } else {
      // blocked: move to the constraint and add it to the working set
      x_ += alpha * p_;
      if (block < n_) x_(block) = block_side > 0 ? data_.x_lower(block) : data_.x_upper(block);
      active_[working_] = block;
      side_[working_] = block_side;
      in_set_[block] = 1;
      ++working_;
    }
  }
  return finish(kSolveMaxIterations);
}

}  // namespace heavesim
