#include "control/active_set_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace heavesim {

void ActiveSetQp::Setup(int n, int m, const QpSettings& settings) {
  settings_ = settings;
  n_ = n;
  m_ = m;
  data_.Resize(n, m);
  // the factor's storage, once: compute() on a matrix of the same size reuses it
  h_llt_.compute(Eigen::MatrixXd::Identity(n, n));
  V_.setZero(n, n);
  M_.setZero(n, n);
  x_.setZero(n);
  q_.setZero(n);
  p_.setZero(n);
  h_.setZero(n);
  mu_.setZero(n);
  dep_v_.setZero(n);
  dep_t_.setZero(n);
  basis_.setZero(n, n);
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
    h_llt_.matrixL().solveInPlace(h_);
    V_.col(t) = h_;
  }
  h_ = q_;
  h_llt_.matrixL().solveInPlace(h_);
  for (int a = 0; a < w; ++a) {
    for (int b = 0; b <= a; ++b) M_(a, b) = V_.col(a).dot(V_.col(b));
    mu_(a) = V_.col(a).dot(h_);
  }
  // the working set stays linearly independent (a blocking constraint has a'p != 0
  // while every working row has a'p = 0, and one in the span of the working set is
  // never added: DependsOnWorkingSet), so M is positive definite
  if (w > 0) {
    // factorised in place: an LLT over a Ref to the leading block allocates nothing
    Eigen::Ref<Eigen::MatrixXd> m_w = M_.topLeftCorner(w, w);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> m_llt(m_w);
    if (m_llt.info() != Eigen::Success) return false;
    auto mu_w = mu_.head(w);
    m_llt.solveInPlace(mu_w);
  }
  for (int j = 0; j < n_; ++j) {
    double s = -h_(j);
    for (int t = 0; t < w; ++t) s += V_(j, t) * mu_(t);
    p_(j) = s;
  }
  h_llt_.matrixU().solveInPlace(p_);
  return true;
}

bool ActiveSetQp::DependsOnWorkingSet(int c) {
  const int w = working_;
  if (w == 0) return false;
  if (w >= n_) return true;
  // v = L^-1 a_c; its part outside span(V_w) is v - V_w M^-1 V_w' v, M = V_w' V_w
  for (int j = 0; j < n_; ++j) dep_v_(j) = c < n_ ? (j == c ? 1.0 : 0.0) : data_.A(c - n_, j);
  h_llt_.matrixL().solveInPlace(dep_v_);
  auto t = dep_t_.head(w);
  t.noalias() = V_.leftCols(w).transpose() * dep_v_;
  const auto m_factor = M_.topLeftCorner(w, w).triangularView<Eigen::Lower>();
  m_factor.solveInPlace(t);
  m_factor.transpose().solveInPlace(t);
  const double size = dep_v_.norm();
  dep_v_.noalias() -= V_.leftCols(w) * t;
  return dep_v_.norm() <= 1e-9 * size;
}

void ActiveSetQp::StartFromActive() {
  // Gram-Schmidt on the normals taken so far (twice, for orthogonality to rounding): a
  // normal left with less than 1e-9 of its length outside their span depends on them
  const double inf = std::numeric_limits<double>::infinity();
  for (int c = 0; c < n_ + m_ && working_ < n_; ++c) {
    const double ax = Dot(c, x_);
    const double lo = c < n_ ? data_.x_lower(c) : data_.row_lower(c - n_);
    const double hi = c < n_ ? data_.x_upper(c) : data_.row_upper(c - n_);
    // a box bound holds exactly (the start was clipped onto it); a row to rounding
    const double tol = c < n_ ? 0.0 : 1e-12 * (1.0 + std::abs(ax));
    int side = 0;
    if (lo > -inf && ax - lo <= tol) side = +1;
    else if (hi < inf && hi - ax <= tol) side = -1;
    if (side == 0) continue;
    for (int j = 0; j < n_; ++j) dep_v_(j) = c < n_ ? (j == c ? 1.0 : 0.0) : data_.A(c - n_, j);
    const double size = dep_v_.norm();
    for (int pass = 0; pass < 2; ++pass) {
      for (int t = 0; t < working_; ++t) dep_v_ -= basis_.col(t).dot(dep_v_) * basis_.col(t);
    }
    const double rest = dep_v_.norm();
    if (rest <= 1e-9 * size) continue;
    basis_.col(working_) = dep_v_ / rest;
    active_[working_] = c;
    side_[working_] = side;
    in_set_[c] = 1;
    ++working_;
  }
}

const SolveInfo& ActiveSetQp::Solve(const Eigen::VectorXd& x_start, bool hot) {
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
  h_llt_.compute(data_.H);
  if (h_llt_.info() != Eigen::Success) return finish(kSolveNonConvex);
  if (hot) StartFromActive();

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
      if (t < alpha && !DependsOnWorkingSet(c)) {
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
