// Oracle predictor: the future of the reference read from a passive pre-run of the same
// seeded sea (the paper assumes the future is known), shifted to meet the measurement.
//   k = round(t / T),   e(k) = y(k) - r(k)
//   o(k) = o(k-1) + a (e(k) - o(k-1)),   a = dt / (tau + dt),   tau = 1 s
//   prediction(k + i) = r(min(k + i, n - 1)) + o(k),   i = 0..Np
// Why smooth the offset: the one offset moves every point of the preview together, so
// an unfiltered one would turn each sample of measurement noise into a jump of the
// whole horizon, which the controller answers with a command of the same size. What
// the offset must follow is slow (a different payout or set-point, slow drift between
// the pre-run and this run); a first-order filter of 1 s passes that within a few
// seconds and passes white noise only by sqrt(a / (2 - a)), about 0.07 at T = 10 ms.
// The first observation sets the offset directly: a known bias then costs no transient.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kOffsetTimeConstant_s = 1.0;

class OraclePredictor final : public ReferencePredictor {
 public:
  OraclePredictor(std::vector<double> recorded, double period_s)
      : recorded_(std::move(recorded)), period_s_(period_s) {}

  void Observe(double t_s, double measured_reference_m) override {
    // the index of the current control step in the record, clamped to the record
    const double k = std::round(t_s / period_s_);
    const long last = static_cast<long>(recorded_.size()) - 1;
    index_ = static_cast<long>(std::clamp(k, 0.0, static_cast<double>(last)));

    // first-order smoothing of the offset between measurement and record
    const double error = measured_reference_m - recorded_[index_];
    if (!observed_) {
      offset_ = error;
      observed_ = true;
    } else {
      const double dt = std::max(t_s - last_t_s_, 0.0);
      const double a = dt / (kOffsetTimeConstant_s + dt);
      offset_ += a * (error - offset_);
    }
    last_t_s_ = t_s;
  }

  void Predict(int horizon, double* out) const override {
    // the record from k on, its last value repeated past its end
    const long last = static_cast<long>(recorded_.size()) - 1;
    for (int i = 0; i <= horizon; ++i)
      out[i] = recorded_[std::min(index_ + i, last)] + offset_;
  }

  const char* name() const override { return "oracle"; }
  void SaveState(StateWriter& out) const override {
    out.Put(index_);
    out.Put(offset_);
    out.Put(last_t_s_);
    out.Put(observed_);
  }
  void LoadState(StateReader& in) override {
    in.Get(index_);
    in.Get(offset_);
    in.Get(last_t_s_);
    in.Get(observed_);
  }

 private:
  std::vector<double> recorded_;
  double period_s_;
  long index_ = 0;
  double offset_ = 0.0;
  double last_t_s_ = 0.0;
  bool observed_ = false;
};

}  // namespace

std::unique_ptr<ReferencePredictor> MakeOraclePredictor(std::vector<double> recorded,
                                                        double period_s) {
  if (recorded.empty())
    throw std::invalid_argument("oracle predictor: the recorded reference is empty");
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    std::ostringstream os;
    os << "oracle predictor: period_s must be finite and > 0, got " << period_s;
    throw std::invalid_argument(os.str());
  }
  return std::make_unique<OraclePredictor>(std::move(recorded), period_s);
}

}  // namespace heavesim
