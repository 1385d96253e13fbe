// Oracle predictor: the future of the reference read from a passive pre-run of the same
// seeded sea (the paper assumes the future is known), anchored on the measurement.
//   k = round(t / T),   e(k) = y(k) - r(k)
//   o(k) = o(k-1) + a (e(k) - o(k-1)),   a = dt / (tau + dt),   tau = predict.oracle_offset_s
//   prediction(k + i) = r(min(k + i, n - 1)) + o(k) + (e(k) - o(k)) lambda^i,
//   lambda = e^{-T / tau},   i = 0..Np
// so prediction(k) = y(k): the preview starts at what the sensors measure now (under
// compensation the true reference departs from the passive record, and a preview that
// starts on the record would have every controller track the record instead), and
// further ahead the record's shape carries the prediction, shifted by the smoothed
// offset o as the anchor's part decays with the same time constant.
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

// the record of a vector (tests, and a pre-run made beforehand)
class VectorReference final : public RecordedReference {
 public:
  explicit VectorReference(std::vector<double> values) : values_(std::move(values)) {}
  double At(long i) const override { return values_[std::min<std::size_t>(i, values_.size() - 1)]; }

 private:
  std::vector<double> values_;
};

class OraclePredictor final : public ReferencePredictor {
 public:
  OraclePredictor(const RecordedReference* recorded, std::unique_ptr<RecordedReference> owned, double period_s,
                  double offset_time_s)
      : owned_(std::move(owned)),
        recorded_(owned_ ? owned_.get() : recorded),
        period_s_(period_s),
        offset_time_s_(offset_time_s),
        anchor_decay_(std::exp(-period_s / offset_time_s)) {}

  void Observe(double t_s, double measured_reference_m) override {
    // the index of the current control step in the record (At clamps it to the record)
    index_ = static_cast<long>(std::max(std::round(t_s / period_s_), 0.0));

    // first-order smoothing of the offset between measurement and record
    const double error = measured_reference_m - recorded_->At(index_);
    error_ = error;
    if (!observed_) {
      offset_ = error;
      observed_ = true;
    } else {
      const double dt = std::max(t_s - last_t_s_, 0.0);
      const double a = dt / (offset_time_s_ + dt);
      offset_ += a * (error - offset_);
    }
    last_t_s_ = t_s;
  }

  void Predict(int horizon, double* out) const override {
    // the record from k on, its last value repeated past its end
    double anchor = error_ - offset_;
    for (int i = 0; i <= horizon; ++i) {
      out[i] = recorded_->At(index_ + i) + offset_ + anchor;
      anchor *= anchor_decay_;
    }
  }

  const char* name() const override { return "oracle"; }
  void SaveState(StateWriter& out) const override {
    out.Put(index_);
    out.Put(offset_);
    out.Put(error_);
    out.Put(last_t_s_);
    out.Put(observed_);
  }
  void LoadState(StateReader& in) override {
    index_ = in.GetIndex<long>(0, kMaxIndex, "the oracle's index");
    in.Get(offset_);
    in.Get(error_);
    in.Get(last_t_s_);
    in.Get(observed_);
    if (!std::isfinite(offset_) || !std::isfinite(error_) || !std::isfinite(last_t_s_))
      throw StateError("checkpoint state: the oracle's offset or error is not finite");
  }

 private:
  std::unique_ptr<RecordedReference> owned_;
  const RecordedReference* recorded_;
  double period_s_;
  double offset_time_s_;
  double anchor_decay_;
  static constexpr long kMaxIndex = long{1} << 48;  // index_ + horizon never overflows
  long index_ = 0;
  double offset_ = 0.0;
  double error_ = 0.0;  // y(k) - r(k) of the last observation
  double last_t_s_ = 0.0;
  bool observed_ = false;
};

void CheckOracleTimes(double period_s, double offset_time_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    std::ostringstream os;
    os << "oracle predictor: period_s must be finite and > 0, got " << period_s;
    throw std::invalid_argument(os.str());
  }
  if (!(offset_time_s > 0.0) || !std::isfinite(offset_time_s)) {
    std::ostringstream os;
    os << "oracle predictor: offset_time_s must be finite and > 0, got " << offset_time_s;
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

std::unique_ptr<ReferencePredictor> MakeOraclePredictor(const RecordedReference* recorded, double period_s,
                                                        double offset_time_s) {
  if (!recorded) throw std::invalid_argument("oracle predictor: no recorded reference");
  CheckOracleTimes(period_s, offset_time_s);
  return std::make_unique<OraclePredictor>(recorded, nullptr, period_s, offset_time_s);
}

std::unique_ptr<ReferencePredictor> MakeOraclePredictor(std::vector<double> recorded,
                                                        double period_s, double offset_time_s) {
  if (recorded.empty())
    throw std::invalid_argument("oracle predictor: the recorded reference is empty");
  CheckOracleTimes(period_s, offset_time_s);
  return std::make_unique<OraclePredictor>(nullptr, std::make_unique<VectorReference>(std::move(recorded)), period_s,
                                           offset_time_s);
}

}  // namespace heavesim
