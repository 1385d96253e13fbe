// Causal predictor `combined`: the AR and the harmonic predictor side by side; the
// preview is the one that has lately predicted better by more than chance, with a
// cross-fade between them.
//   score   e_i(k) = sum_{j=1..H} (y(k) - p_i(k - j)[j])^2, each of the last H previews
//           of predictor i scored at its own lead against what is measured now
//   loss differential  d(k) = e_ar(k) - e_harmonic(k)
//   memory  <u>(k) = sum_j a^(k-j) u(j) / sum_j a^(k-j),  a = exp(-T / tau),  tau = combined_memory_s
//           mean m = <d>, variance v = <d^2> - m^2
//   test    the mean's standard error  se = sqrt(v (sum w^2) / (sum w)^2 (2 H - 1)), w the
//           weights a^(k-j)
//   choice  harmonic until m < -z se (the AR better by more than its noise), then ar
//           until m > z se; z = 3
//   fade    w(k) = w(k-1) + (T / kFade_s) (1[s = ar] - w(k-1)), clipped to [0, 1]
//   preview p(k)[j] = w p_ar(k)[j] + (1 - w) p_harmonic(k)[j]
// The test is Diebold and Mariano's comparison of predictive accuracy (F. X. Diebold and
// R. S. Mariano, "Comparing predictive accuracy", J. Bus. Econ. Stat. 13(3), 1995) on an
// exponentially weighted sample: (sum w^2) / (sum w)^2 is the variance of a weighted mean
// of independent samples over theirs (Kish's effective sample size; (1 - a) / (1 + a)
// once the memory is full, larger at the start, so that the first few scores, made
// while the harmonic filter is still converging, cannot decide), and 2 H - 1 bounds the long-run
// variance of a sequence whose correlation ends after H - 1 ticks (the H leads of one
// score overlap the next H - 1), the bound Diebold and Mariano's h-step rule reaches
// when every lag's correlation is 1. The wave correlates the scores over its period too,
// beyond H, which that bound leaves out, so z is 3 rather than the 2 of a 95 % test:
// measured on the faithful Case 4's heave with 1 cm of noise, z = 2 let the AR in on a
// chance lead and the mpc got 96.7 % (z = 3: 99.3 %; the bank alone 99.3 %), and
// noise-free z = 3 keeps the bank (99.8 % against the AR's 99.9 %).
// Why a choice and not a mix, and why the test: neither alone is best on both kinds of
// signal. On a clean reference the AR model fits the lines exactly (faithful Case 1 with
// the mpc: 99.8 % against the harmonic bank's 99.3 %); on sensor noise it predicts the
// noise and the loop amplifies it (Case 4: CE below zero). Both costs carry the same
// measurement noise, so weights by the inverse costs (Bates and Granger's combination of
// forecasts) stay near 1/2 and the AR's half carries its noise into the loop; a choice
// does not average the noise back in. A choice by the lower cost alone (with a 10 %
// hysteresis) flipped to the AR whenever its cost dipped below by chance: at 2 cm of
// noise the mpc got 88 % where the bank alone gets 98.7 %. The harmonic bank starts,
// as the one that does not collapse on noise.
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

constexpr double kSignificance = 3.0;  // z: the mean difference in standard errors (see the top)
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
    if (scored > 0) {
      double e[2] = {0.0, 0.0};
      for (int i = 0; i < 2; ++i)
        for (long j = 1; j <= scored; ++j) {
          const double d = measured_reference_m - Preview(i, ticks_ - j)[j];
          e[i] += d * d;
        }
      const double d = e[0] - e[1];
      mean_d_ = memory_ * mean_d_ + (1.0 - memory_) * d;
      mean_d2_ = memory_ * mean_d2_ + (1.0 - memory_) * d * d;
      weight_ = memory_ * weight_ + (1.0 - memory_);
      weight2_ = memory_ * memory_ * weight2_ + (1.0 - memory_) * (1.0 - memory_);
      const double m = mean_d_ / weight_;
      const double v = std::max(0.0, mean_d2_ / weight_ - m * m);
      const double se = std::sqrt(v * weight2_ / (weight_ * weight_) * (2.0 * horizon_ - 1.0));
      if (ar_chosen_ ? m > kSignificance * se : m < -kSignificance * se) ar_chosen_ = !ar_chosen_;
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
    if (!std::isfinite(mean_d_) || !(mean_d2_ >= 0.0) || !std::isfinite(mean_d2_) || !(weight_ >= 0.0) || !(weight_ <= 1.0) ||
        !(weight2_ >= 0.0 && weight2_ <= 1.0) ||
        !(w_ar_ >= 0.0 && w_ar_ <= 1.0))
      throw StateError("checkpoint state: the combined predictor's scores are not finite or out of range");
    // the ring is indexed by tick: the last observation's is the one before ticks_
    if (ticks_ < 0 || ticks_ > (long{1} << 48) || current_ != std::max(ticks_ - 1, 0L))
      throw StateError("checkpoint state: the combined predictor's ticks " + std::to_string(ticks_) + " and " +
                       std::to_string(current_) + " do not fit together");
  }

 private:
  // the scalar state, in the checkpoint's order, for SaveState (const) and LoadState
  template <class Self, class F>
  static void Scalars(Self& self, F&& f) {
    f(self.mean_d_);
    f(self.mean_d2_);
    f(self.weight_);
    f(self.weight2_);
    f(self.ticks_);
    f(self.current_);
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
  double mean_d_ = 0.0, mean_d2_ = 0.0;  // the sums of <d>, <d^2>
  double weight_ = 0.0, weight2_ = 0.0;  // the sums of the weights and of their squares
  long ticks_ = 0;    // observations so far
  long current_ = 0;  // the tick of the last observation
  bool ar_chosen_ = false;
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
