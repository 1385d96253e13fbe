// Causal predictor: an AR(p) model of the measured reference, fitted online by
// recursive least squares with forgetting, iterated over the horizon.
//   decimate: y_n = y(k = n D), one sample every D control steps
//   remove the mean: m_n = lambda m_{n-1} + (1 - lambda) y_n,   z_n = y_n - m_n
//   model:   z_n = theta' phi_n,   phi_n = [z_{n-1} .. z_{n-p}]
//   RLS:     K = P phi / (lambda + phi' P phi),   theta += K (z_n - theta' phi)
//            P = (P - K phi' P) / lambda,   P_0 = 1e3 I,   theta_0 = 0
//   predict: iterate z and m forward (m_{n+1} = m_n + (1 - lambda) / lambda z_{n+1},
//            the mean filter solved for the predicted sample), y = z + m, then linear
//            interpolation back to the control period from the latest measurement.
// Why the mean-removed series and not differences: the reference is a rope length, a
// level of tens of metres under a heave of a metre. The raw series makes every
// regressor nearly the same number (ill conditioned); differences remove the level
// but scale a wave of 7.6 s at 20 Hz down by 2 sin(w T_d / 2) = 0.04 while scaling
// white measurement noise up by sqrt(2), so least squares sees mostly noise. The
// mean-removed series keeps the measurement's signal-to-noise ratio. Measured, 7.57 s
// wave, 0.2 s ahead, RMS error / amplitude for noise 0 / 1 / 2 / 5 % of it (p = 8,
// D = 5): mean-removed 0.05 / 1.4 / 2.8 / 6.8 %, differences 0.02 / 3.0 / 4.1 / 7.0 %.
// Why the order is chosen online (ar_order: 0, the default): the mean filter is linear
// with pole lambda, so z of a level plus L sinusoids is exactly an AR process of order
// 2 L + 1, and how many lines a reference has depends on the sea, the hull and the
// swing (the faithful Case 1's has seven above 1e-5 of its variance: the wave, 2w, 3w,
// w - w_p, w + w_p, 2 w_p and a drift). Fits of orders 4, 8, 16 and 32 run side by side
// on the same regressors, and the preview iterates the one whose one-step a-priori
// errors, z_n - theta_p' phi_n (before theta_p sees z_n), have the smallest sum weighted
// by the same forgetting lambda: Rissanen's predictive least squares (J. Rissanen, "Order
// estimation by accumulated prediction errors", J. Appl. Prob. 23A, 1986; with
// forgetting, M. Wax, "Order selection for AR models by predictive least squares", IEEE
// Trans. ASSP 36(4), 1988). A priori errors need no penalty term as AIC and BIC do: an
// order too high pays for the noise its extra coefficients fit before it sees the sample.
// Ties go to the lower order. A given ar_order > 0 fits that order alone.
// Why D = 2: at 100 Hz one wave period is 760 samples and the p samples would see only
// p / 760 of it (poles crowd at z = 1, badly conditioned). D is the smallest decimation
// whose p samples span the preview: p D T >= Np T, 16 x 2 x 10 ms = 0.32 s against the
// mpc's 0.3 s (order 16; 32 spans 0.64 s). No anti-alias filter: the wave band is below 1 Hz, far from 25 Hz.
// Departure from textbook RLS: forgetting is applied only while trace(P) stays below
// its initial value. A sinusoid excites 3 of the p directions (2, and 1 for the mean
// filter's transient); in the other p - 3 the plain update divides P by lambda every
// sample: over an hour (72000 samples at 0.999) P grows by e^72 and it overflows near
// 10 h (covariance wind-up; the 12-hour test fails without the guard).
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kInitialCovariance = 1e3;
constexpr std::array<int, 4> kOnlineOrders = {4, 8, 16, 32};

// one RLS fit of order p on the p newest of the shared regressors
struct ArFit {
  explicit ArFit(int order)
      : p(order),
        theta(Eigen::VectorXd::Zero(order)),
        P(kInitialCovariance * Eigen::MatrixXd::Identity(order, order)),
        Pphi(order),
        K(order),
        trace_max(kInitialCovariance * order) {}

  // one RLS step with regressor phi (the p latest z) and target z; returns the a-priori error
  double Update(const Eigen::Ref<const Eigen::VectorXd>& phi, double z, double lambda) {
    Pphi.noalias() = P * phi;
    const double denom = lambda + phi.dot(Pphi);
    K = Pphi / denom;
    const double error = z - theta.dot(phi);
    theta += K * error;
    P.noalias() -= K * Pphi.transpose();
    // keep P symmetric against round-off (the update is symmetric only in exact math)
    for (int r = 0; r < p; ++r)
      for (int c = r + 1; c < p; ++c) P(r, c) = P(c, r) = 0.5 * (P(r, c) + P(c, r));
    // forgetting, but not past the initial trace (wind-up guard, see the top)
    if (P.trace() < lambda * trace_max) P /= lambda;
    return error;
  }

  int p;
  Eigen::VectorXd theta;  // p AR coefficients
  Eigen::MatrixXd P;      // p x p RLS covariance
  Eigen::VectorXd Pphi;   // p, scratch
  Eigen::VectorXd K;      // p, scratch
  double trace_max;
  double cost = 0.0;  // the forgetting-weighted sum of squared a-priori errors
};

class ArPredictor final : public ReferencePredictor {
 public:
  ArPredictor(const PredictorParams& params, double period_s)
      : decimation_(params.ar_decimation), lambda_(params.ar_forgetting), period_s_(period_s) {
    if (params.ar_order > 0) {
      fits_.emplace_back(params.ar_order);
    } else {
      for (const int p : kOnlineOrders) fits_.emplace_back(p);
    }
    p_max_ = fits_.back().p;
    recent_ = Eigen::VectorXd::Zero(p_max_);
    work_ = Eigen::VectorXd::Zero(p_max_);
    // the model runs on step indices; the period only maps t to k
    grid_.resize(160);  // room for a 300-step horizon at D = 2; grows once if needed
  }

  void Observe(double t_s, double measured_reference_m) override {
    const long k = std::lround(t_s / period_s_);
    k_now_ = k;
    y_now_ = measured_reference_m;
    if (count_ > 0 && k - last_decimated_k_ < decimation_) return;
    last_decimated_k_ = k;
    AddDecimated(measured_reference_m);
  }

  void SaveState(StateWriter& out) const override {
    for (const ArFit& f : fits_) {
      out.PutMatrix(f.theta);
      out.PutMatrix(f.P);
      out.Put(f.cost);
    }
    out.PutMatrix(recent_);
    out.Put(mean_);
    out.Put(y_now_);
    out.Put(k_now_);
    out.Put(last_decimated_k_);
    out.Put(count_);
  }
  void LoadState(StateReader& in) override {
    for (ArFit& f : fits_) {
      in.GetMatrix(f.theta);
      in.GetMatrix(f.P);
      in.Get(f.cost);
      if (f.theta.size() != f.p || f.P.rows() != f.p || f.P.cols() != f.p)
        throw StateError("checkpoint state: the AR predictor's fit of order " + std::to_string(f.p) + " has another size");
      if (!f.theta.allFinite() || !f.P.allFinite() || !(f.cost >= 0.0) || !std::isfinite(f.cost))
        throw StateError("checkpoint state: the AR predictor's model is not finite");
    }
    in.GetMatrix(recent_);
    in.Get(mean_);
    in.Get(y_now_);
    if (recent_.size() != p_max_) throw StateError("checkpoint state: the AR predictor's regressors have another size");
    if (!recent_.allFinite() || !std::isfinite(mean_) || !std::isfinite(y_now_))
      throw StateError("checkpoint state: the AR predictor's model is not finite");
    const long big = long{1} << 48;  // k + horizon never overflows
    const long k_now = in.GetIndex<long>(0, big, "the AR predictor's tick");
    const long last = in.GetIndex<long>(0, k_now, "the AR predictor's last decimated tick");
    count_ = in.GetIndex<long>(0, big, "the AR predictor's sample count");
    // the model's iteration spans k_now - last: Observe keeps it under one decimation step
    if (count_ > 0 && k_now - last >= decimation_)
      throw StateError("checkpoint state: the AR predictor's ticks " + std::to_string(last) + " and " + std::to_string(k_now) +
                       " are more than a decimation step apart");
    k_now_ = k_now;
    last_decimated_k_ = last;
    Choose();
  }

  void Predict(int horizon, double* out) const override {
    // hold the latest measurement until the longest model has seen p + 1 samples
    if (count_ < p_max_ + 1) {
      for (int i = 0; i <= horizon; ++i) out[i] = y_now_;
      return;
    }
    const ArFit& fit = fits_[chosen_];
    const int p = fit.p;
    // iterate the model over the decimated steps that cover k .. k + horizon
    const long span = k_now_ + horizon - last_decimated_k_;
    const long steps = (span + decimation_ - 1) / decimation_;
    if (static_cast<long>(grid_.size()) < steps + 1) grid_.resize(steps + 1);
    work_ = recent_;
    double mean = mean_;
    for (long j = 1; j <= steps; ++j) {
      const double z = fit.theta.dot(work_.head(p));
      for (int i = p - 1; i > 0; --i) work_[i] = work_[i - 1];
      work_[0] = z;
      mean += (1.0 - lambda_) / lambda_ * z;
      grid_[j] = z + mean;
    }
    // back to the control period: straight lines through (k, y(k)) and the grid
    // points last_decimated_k + j D
    out[0] = y_now_;
    for (int i = 1; i <= horizon; ++i) {
      const long q = k_now_ + i;
      const long j = (q - last_decimated_k_ + decimation_ - 1) / decimation_;
      const long right_k = last_decimated_k_ + j * decimation_;
      const long left_k = j == 1 ? k_now_ : right_k - decimation_;
      const double left = j == 1 ? y_now_ : grid_[j - 1];
      const double w = static_cast<double>(q - left_k) / static_cast<double>(right_k - left_k);
      out[i] = left + w * (grid_[j] - left);
    }
  }

  const char* name() const override { return "ar"; }

 private:
  void AddDecimated(double y) {
    // the running mean over the model's memory, and the mean-removed sample
    mean_ = count_ == 0 ? y : lambda_ * mean_ + (1.0 - lambda_) * y;
    const double z = y - mean_;
    // every fit starts once it has its p regressors; its cost counts from then
    for (ArFit& f : fits_) {
      if (count_ < f.p) continue;
      const double e = f.Update(recent_.head(f.p), z, lambda_);
      f.cost = lambda_ * f.cost + e * e;
    }
    for (int i = p_max_ - 1; i > 0; --i) recent_[i] = recent_[i - 1];
    recent_[0] = z;
    ++count_;
    Choose();
  }

  // the order of least predictive cost once every fit has run over the same samples
  // (before: the lowest, whose cost then has the longest record); ties to the lower
  void Choose() {
    chosen_ = 0;
    if (count_ <= p_max_) return;
    for (std::size_t i = 1; i < fits_.size(); ++i)
      if (fits_[i].cost < fits_[chosen_].cost) chosen_ = i;
  }

  int decimation_;
  double lambda_;
  double period_s_;
  std::vector<ArFit> fits_;  // ascending orders
  int p_max_ = 0;
  std::size_t chosen_ = 0;
  Eigen::VectorXd recent_;            // p_max latest z, newest first
  mutable Eigen::VectorXd work_;      // p_max, Predict's running regressor
  mutable std::vector<double> grid_;  // predicted decimated values, [0] unused
  double mean_ = 0.0;
  double y_now_ = 0.0;
  long k_now_ = 0;
  long last_decimated_k_ = 0;
  long count_ = 0;  // decimated samples seen
};

[[noreturn]] void Fail(const char* what, double got) {
  std::ostringstream os;
  os << "ar predictor: " << what << ", got " << got;
  throw std::invalid_argument(os.str());
}

}  // namespace

std::unique_ptr<ReferencePredictor> MakeArPredictor(const PredictorParams& params,
                                                    double period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    Fail("period_s must be finite and > 0", period_s);
  if (params.ar_order < 0 || params.ar_order > 64)
    Fail("ar_order must be in 0..64 (0: chosen online)", params.ar_order);
  if (!(params.ar_forgetting > 0.0 && params.ar_forgetting <= 1.0))
    Fail("ar_forgetting must be in (0, 1]", params.ar_forgetting);
  if (params.ar_decimation < 1) Fail("ar_decimation must be >= 1", params.ar_decimation);
  return std::make_unique<ArPredictor>(params, period_s);
}

}  // namespace heavesim
