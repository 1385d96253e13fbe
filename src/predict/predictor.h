// Prediction of the reference over the horizon: the winch's reference is the rope
// length that keeps the load at its set-point, l_ref(t) (metres). The controller
// needs l_ref(k), l_ref(k+1), ..., l_ref(k+Np) at the control period T.
//   oracle: the future known exactly, as the paper assumes: recorded from a passive
//           pre-run of the same seeded sea, shifted so that it meets today's measurement
//   ar:     causal; an autoregressive model of the measured reference fitted online by
//           recursive least squares with forgetting, iterated Np steps ahead
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/state_archive.h"

namespace heavesim {

enum class PredictorKind { kOracle, kAutoregressive };

struct PredictorParams {
  PredictorKind kind = PredictorKind::kOracle;
  int ar_order = 8;              // AR model order (past samples used)
  double ar_forgetting = 0.999;  // RLS forgetting factor per sample
  int ar_decimation = 5;         // fit the AR model on every n-th control sample

  bool operator==(const PredictorParams&) const = default;
};

class ReferencePredictor {
 public:
  virtual ~ReferencePredictor() = default;
  /// The measured reference at control step k (time t_s).
  virtual void Observe(double t_s, double measured_reference_m) = 0;
  /// Writes horizon + 1 values: the reference at k, k+1, ..., k+horizon (period T).
  virtual void Predict(int horizon, double* out) const = 0;
  virtual const char* name() const = 0;
  /// What Observe changes, for a checkpoint; LoadState restores it into a predictor
  /// made with the same parameters (and, for the oracle, the same record).
  virtual void SaveState(StateWriter& out) const = 0;
  virtual void LoadState(StateReader& in) = 0;
};

/// `recorded` holds the passive run's reference at t = i * period_s.
std::unique_ptr<ReferencePredictor> MakeOraclePredictor(std::vector<double> recorded, double period_s);
std::unique_ptr<ReferencePredictor> MakeArPredictor(const PredictorParams& params, double period_s);

}  // namespace heavesim
