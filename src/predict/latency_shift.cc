// Delay compensation: a predictor whose measurements arrive `latency_s` late.
//   y(k) = l_ref(t_k - L)                      what the sensors hand over at t_k
//   inner observes y(k) at t_k - L             so its preview starts at t_k - L
//   preview(k)[i] = inner(k)[i + L / T]        i = 0..Np, linear between periods
// so the controller's preview starts now (t_k), not L ago, whatever predictor is
// inside: the oracle reads its record at the measurement's own time and anchors there,
// the causal ones predict L / T periods further. A fractional L / T is interpolated
// between the inner preview's periods; the inner predictor's own grid (k = round(t / T))
// then places the measurement within half a period.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {

void ShiftPreview(const double* unshifted, int horizon, double shift_periods, double* out) {
  const int whole = static_cast<int>(std::floor(shift_periods));
  const double frac = shift_periods - whole;
  for (int i = 0; i <= horizon; ++i) {
    const double a = unshifted[i + whole];
    // an exact whole shift reads no value past the end
    out[i] = frac > 0.0 ? a + frac * (unshifted[i + whole + 1] - a) : a;
  }
}

int ShiftedPreviewLength(int horizon, double shift_periods) {
  return horizon + static_cast<int>(std::ceil(shift_periods)) + 1;
}

namespace {

class LatencyCompensated final : public ReferencePredictor {
 public:
  LatencyCompensated(std::unique_ptr<ReferencePredictor> inner, double latency_s, double period_s, int max_horizon)
      : inner_(std::move(inner)),
        latency_s_(latency_s),
        shift_periods_(latency_s / period_s),
        max_horizon_(max_horizon),
        // Predict is const and allocates nothing: the inner preview's room is made here
        unshifted_(static_cast<std::size_t>(ShiftedPreviewLength(max_horizon, latency_s / period_s))) {}

  void Observe(double t_s, double measured_reference_m) override {
    inner_->Observe(t_s - latency_s_, measured_reference_m);
  }

  void Predict(int horizon, double* out) const override {
    if (horizon > max_horizon_)
      throw std::logic_error("latency-compensated predictor: horizon " + std::to_string(horizon) + " > " +
                             std::to_string(max_horizon_));
    const int inner_horizon = ShiftedPreviewLength(horizon, shift_periods_) - 1;
    inner_->Predict(inner_horizon, unshifted_.data());
    ShiftPreview(unshifted_.data(), horizon, shift_periods_, out);
  }

  const char* name() const override { return inner_->name(); }
  void SaveState(StateWriter& out) const override { inner_->SaveState(out); }
  void LoadState(StateReader& in) override { inner_->LoadState(in); }

 private:
  std::unique_ptr<ReferencePredictor> inner_;
  double latency_s_;
  double shift_periods_;
  int max_horizon_;
  mutable std::vector<double> unshifted_;
};

}  // namespace

std::unique_ptr<ReferencePredictor> MakeLatencyCompensated(std::unique_ptr<ReferencePredictor> inner,
                                                           double latency_s, double period_s, int max_horizon) {
  std::ostringstream os;
  os.precision(17);
  if (!inner) throw std::invalid_argument("latency-compensated predictor: no predictor");
  if (!(latency_s >= 0.0) || !std::isfinite(latency_s)) {
    os << "latency-compensated predictor: latency_s must be finite and >= 0, got " << latency_s;
    throw std::invalid_argument(os.str());
  }
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    os << "latency-compensated predictor: period_s must be finite and > 0, got " << period_s;
    throw std::invalid_argument(os.str());
  }
  if (max_horizon < 0) throw std::invalid_argument("latency-compensated predictor: max_horizon < 0");
  return std::make_unique<LatencyCompensated>(std::move(inner), latency_s, period_s, max_horizon);
}

}  // namespace heavesim
