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
// Why p = 16: the mean filter is linear with pole lambda, so z of a level plus
// sinusoids is exactly an AR process of order 2 per sinusoid + 1. The reference of a
// compensated crane in a regular sea is not one sinusoid: the spectrum of the faithful
// Case 1's reference (mpc, 240 s) has seven lines above 1e-5 of its variance, the wave
// w = 0.84 rad/s, its harmonics 2w and 3w from the hull's response and the projection,
// and the swing's w - w_p, w + w_p, 2 w_p (w_p = 0.63 rad/s) and a slow drift. 2 x 7 + 1
// = 15 needs p = 16. (p = 8 covered three lines: Case 1 then gave 99.69 % with the mpc,
// p = 16 gives 99.83 %.)
// Why D = 2: at 100 Hz one wave period is 760 samples and the p samples would see only
// p / 760 of it (poles crowd at z = 1, badly conditioned). D is the smallest decimation
// whose p samples span the preview: p D T >= Np T, 16 x 2 x 10 ms = 0.32 s against the
// mpc's 0.3 s. No anti-alias filter: the wave band is below 1 Hz, far from 25 Hz.
// Departure from textbook RLS: forgetting is applied only while trace(P) stays below
// its initial value. A sinusoid excites 3 of the p directions (2, and 1 for the mean
// filter's transient); in the other p - 3 the plain update divides P by lambda every
// sample: over an hour (72000 samples at 0.999) P grows by e^72 and it overflows near
// 10 h (covariance wind-up; the 12-hour test fails without the guard).
#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kInitialCovariance = 1e3;

class ArPredictor final : public ReferencePredictor {
 public:
  ArPredictor(const PredictorParams& params, double period_s)
      : p_(params.ar_order),
        decimation_(params.ar_decimation),
        lambda_(params.ar_forgetting),
        period_s_(period_s),
        theta_(Eigen::VectorXd::Zero(p_)),
        P_(kInitialCovariance * Eigen::MatrixXd::Identity(p_, p_)),
        recent_(Eigen::VectorXd::Zero(p_)),
        Pphi_(p_),
        K_(p_),
        work_(p_),
        trace_max_(kInitialCovariance * p_) {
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
    out.PutMatrix(theta_);
    out.PutMatrix(P_);
    out.PutMatrix(recent_);
    out.Put(mean_);
    out.Put(y_now_);
    out.Put(k_now_);
    out.Put(last_decimated_k_);
    out.Put(count_);
  }
  void LoadState(StateReader& in) override {
    in.GetMatrix(theta_);
    in.GetMatrix(P_);
    in.GetMatrix(recent_);
    in.Get(mean_);
    in.Get(y_now_);
    if (!theta_.allFinite() || !P_.allFinite() || !recent_.allFinite() || !std::isfinite(mean_) || !std::isfinite(y_now_))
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
  }

  void Predict(int horizon, double* out) const override {
    // hold the latest measurement until the model has seen p + 1 samples
    if (count_ < p_ + 1) {
      for (int i = 0; i <= horizon; ++i) out[i] = y_now_;
      return;
    }
    // iterate the model over the decimated steps that cover k .. k + horizon
    const long span = k_now_ + horizon - last_decimated_k_;
    const long steps = (span + decimation_ - 1) / decimation_;
    if (static_cast<long>(grid_.size()) < steps + 1) grid_.resize(steps + 1);
    work_ = recent_;
    double mean = mean_;
    for (long j = 1; j <= steps; ++j) {
      const double z = theta_.dot(work_);
      for (int i = p_ - 1; i > 0; --i) work_[i] = work_[i - 1];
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
    if (count_ >= p_) Update(z);
    for (int i = p_ - 1; i > 0; --i) recent_[i] = recent_[i - 1];
    recent_[0] = z;
    ++count_;
  }

  // one RLS step with regressor recent_ (the p latest z) and target z
  void Update(double z) {
    Pphi_.noalias() = P_ * recent_;
    const double denom = lambda_ + recent_.dot(Pphi_);
    K_ = Pphi_ / denom;
    theta_ += K_ * (z - theta_.dot(recent_));
    P_.noalias() -= K_ * Pphi_.transpose();
    // keep P symmetric against round-off (the update is symmetric only in exact math)
    for (int r = 0; r < p_; ++r)
      for (int c = r + 1; c < p_; ++c) P_(r, c) = P_(c, r) = 0.5 * (P_(r, c) + P_(c, r));
    // forgetting, but not past the initial trace (wind-up guard, see the top)
    if (P_.trace() < lambda_ * trace_max_) P_ /= lambda_;
  }

  int p_;
  int decimation_;
  double lambda_;
  double period_s_;
  Eigen::VectorXd theta_;   // p AR coefficients
  Eigen::MatrixXd P_;       // p x p RLS covariance
  Eigen::VectorXd recent_;  // p latest z, newest first
  Eigen::VectorXd Pphi_;    // p, scratch
  Eigen::VectorXd K_;       // p, scratch
  mutable Eigen::VectorXd work_;      // p, Predict's running regressor
  mutable std::vector<double> grid_;  // predicted decimated values, [0] unused
  double trace_max_;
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
  if (params.ar_order < 1 || params.ar_order > 64)
    Fail("ar_order must be in 1..64", params.ar_order);
  if (!(params.ar_forgetting > 0.0 && params.ar_forgetting <= 1.0))
    Fail("ar_forgetting must be in (0, 1]", params.ar_forgetting);
  if (params.ar_decimation < 1) Fail("ar_decimation must be >= 1", params.ar_decimation);
  return std::make_unique<ArPredictor>(params, period_s);
}

}  // namespace heavesim
