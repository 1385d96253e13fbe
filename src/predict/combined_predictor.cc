// Causal predictor `combined`: the AR and the harmonic predictor side by side; the
// preview is the one that has lately predicted better, with a cross-fade between them.
//   score   e_i(k) = sum_{j=1..H} (y(k) - p_i(k - j)[j])^2, each of the last H previews
//           of predictor i scored at its own lead against what is measured now
//   memory  c_i(k) = a c_i(k-1) + (1 - a) e_i(k),   a = exp(-T / tau),   tau = combined_memory_s
//   choice  s = ar while c_ar < c_harmonic, harmonic while c_harmonic < c_ar, each
//           kept until the other's cost is below (1 - kHysteresis) of its own
//   fade    w(k) = w(k-1) + (T / kFade_s) (1[s = ar] - w(k-1)), clipped to [0, 1]
//   preview p(k)[j] = w p_ar(k)[j] + (1 - w) p_harmonic(k)[j]
// Why: neither alone is best on both kinds of signal. On a clean reference the AR model
// fits the lines exactly (faithful Case 1 with the mpc: 99.82 % against the harmonic
// bank's 99.27 %); on 5 cm of sensor noise it predicts the noise and the loop amplifies it
// (Case 4: -727 % against 96.9 %). Their own prediction errors tell which signal this
// is, but both carry the same measurement noise: on the noisy Case 4 the costs are
// 0.15 and 0.12 m^2, so weights by the inverse costs (Bates and Granger's combination
// of forecasts) stay near 0.45 / 0.55, and the AR's half of the preview still carries
// its noise into the loop (measured: -2.8 %). A choice does not average the noise back in.
// Why the fade: a switch would jump the preview by the two predictors' difference, which
// the controller answers at once; faded over kFade_s the preview moves by a
// hundredth of that difference per period. Before the first score both weigh 1/2.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kHysteresis = 0.1;  // a choice is kept until the other is 10 % better
constexpr double kFade_s = 1.0;      // the cross-fade's time: a wave period's eighth

class CombinedPredictor final : public ReferencePredictor {
 public:
  CombinedPredictor(const PredictorParams& params, double period_s, int horizon)
      : horizon_(horizon),
        memory_(std::exp(-period_s / params.combined_memory_s)),
        fade_(std::min(1.0, period_s / kFade_s)) {
    parts_[0] = MakeArPredictor(params, period_s);
    parts_[1] = MakeHarmonicPredictor(params, period_s);
    for (auto& ring : previews_) ring.assign(static_cast<std::size_t>((horizon_ + 1) * (horizon_ + 1)), 0.0);
  }

  void Observe(double t_s, double measured_reference_m) override {
    // score the last H previews against what is measured now, each at its own lead
    const long scored = std::min<long>(ticks_, horizon_);
    for (int i = 0; i < 2; ++i) {
      double e = 0.0;
      for (long j = 1; j <= scored; ++j) {
        const double d = measured_reference_m - Preview(i, ticks_ - j)[j];
        e += d * d;
      }
      if (scored > 0) cost_[i] = scored_once_ ? memory_ * cost_[i] + (1.0 - memory_) * e : e;
    }
    if (scored > 0) {
      if (!scored_once_) {
        ar_chosen_ = cost_[0] <= cost_[1];
      } else if (ar_chosen_ ? cost_[1] < (1.0 - kHysteresis) * cost_[0] : cost_[0] < (1.0 - kHysteresis) * cost_[1]) {
        ar_chosen_ = !ar_chosen_;
      }
      scored_once_ = true;
      w_ar_ = std::clamp(w_ar_ + fade_ * ((ar_chosen_ ? 1.0 : 0.0) - w_ar_), 0.0, 1.0);
    }
    for (int i = 0; i < 2; ++i) {
      parts_[i]->Observe(t_s, measured_reference_m);
      parts_[i]->Predict(horizon_, Preview(i, ticks_));
    }
    current_ = ticks_++;
  }

  void Predict(int horizon, double* out) const override {
    const double w_ar = ArWeight();
    if (horizon <= horizon_) {
      const double* ar = Preview(0, current_);
      const double* harmonic = Preview(1, current_);
      for (int j = 0; j <= horizon; ++j) out[j] = w_ar * ar[j] + (1.0 - w_ar) * harmonic[j];
      return;
    }
    // a longer horizon than the one scored: both previews made afresh
    std::vector<double> harmonic(static_cast<std::size_t>(horizon) + 1);
    parts_[0]->Predict(horizon, out);
    parts_[1]->Predict(horizon, harmonic.data());
    for (int j = 0; j <= horizon; ++j) out[j] = w_ar * out[j] + (1.0 - w_ar) * harmonic[static_cast<std::size_t>(j)];
  }

  const char* name() const override { return "combined"; }

  /// The AR model's weight w (the harmonic bank's is 1 - w).
  double ArWeight() const { return w_ar_; }

  void SaveState(StateWriter& out) const override {
    for (const auto& p : parts_) p->SaveState(out);
    for (const auto& ring : previews_) out.PutVector(ring);
    Scalars(*this, [&](const auto& v) { out.Put(v); });
  }
  void LoadState(StateReader& in) override {
    for (auto& p : parts_) p->LoadState(in);
    for (auto& ring : previews_) in.GetVectorOfSize(ring, "the combined predictor's previews");
    Scalars(*this, [&](auto& v) { in.Get(v); });
    // the ring is indexed by tick: the last observation's is the one before ticks_
    if (ticks_ < 0 || ticks_ > (long{1} << 48) || current_ != std::max(ticks_ - 1, 0L))
      throw StateError("checkpoint state: the combined predictor's ticks " + std::to_string(ticks_) + " and " +
                       std::to_string(current_) + " do not fit together");
  }

 private:
  // the scalar state, in the checkpoint's order, for SaveState (const) and LoadState
  template <class Self, class F>
  static void Scalars(Self& self, F&& f) {
    f(self.cost_[0]);
    f(self.cost_[1]);
    f(self.ticks_);
    f(self.current_);
    f(self.scored_once_);
    f(self.ar_chosen_);
    f(self.w_ar_);
  }
  // predictor i's preview made at tick k, H + 1 values (a ring of the last H + 1 ticks)
  double* Preview(int i, long k) {
    return previews_[i].data() + static_cast<std::size_t>(k % (horizon_ + 1)) * (horizon_ + 1);
  }
  const double* Preview(int i, long k) const {
    return previews_[i].data() + static_cast<std::size_t>(k % (horizon_ + 1)) * (horizon_ + 1);
  }

  int horizon_;
  double memory_;
  double fade_;
  std::unique_ptr<ReferencePredictor> parts_[2];  // AR, harmonic
  std::vector<double> previews_[2];
  double cost_[2] = {0.0, 0.0};
  long ticks_ = 0;    // observations so far
  long current_ = 0;  // the tick of the last observation
  bool scored_once_ = false;
  bool ar_chosen_ = true;
  double w_ar_ = 0.5;
};

}  // namespace

std::unique_ptr<ReferencePredictor> MakeCombinedPredictor(const PredictorParams& params, double period_s,
                                                          int horizon) {
  if (!(params.combined_memory_s > 0.0) || !std::isfinite(params.combined_memory_s)) {
    std::ostringstream os;
    os << "combined predictor: combined_memory_s must be finite and > 0, got " << params.combined_memory_s;
    throw std::invalid_argument(os.str());
  }
  if (horizon < 1) {
    std::ostringstream os;
    os << "combined predictor: the horizon must be >= 1 period, got " << horizon;
    throw std::invalid_argument(os.str());
  }
  return std::make_unique<CombinedPredictor>(params, period_s, horizon);
}

}  // namespace heavesim
