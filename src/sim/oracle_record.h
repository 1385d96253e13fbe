// The oracle's closed-loop record (predict.oracle_record: closed_loop): the reference the
// compensated run itself meets, found by fixed-point iteration on whole pre-runs,
//   r_0 = the passive pre-run's record,
//   r_n = the true reference at every control tick of the closed loop whose oracle reads r_{n-1},
// and the run's oracle reads r_N, N = predict.oracle_iterations.
// Why: the passive record is the future of a run whose winch holds still. Compensating
// changes the rope's length with the heave, and a pendulum whose length changes is driven
// parametrically: the swing, and the swing's part of the reference (Formula 10's
// cos(alpha) cos(beta)), then departs from the passive one by centimetres within a
// wave period. An oracle that is to know the future, as the paper assumes, has to know
// that one. Where the loop compensates, the map r_{n-1} -> r_n is a contraction (the
// controller tracks what it is given to within millimetres): on the faithful Case 1 the
// record moves 3.8 cm rms in pass 1 and 2.3 mm in pass 2. Where the swing is resonant
// (the faithful Cases 3 and 6) it is not, and the record does not settle. The summary
// reports the change of every pass (compensation.oracle.record_change_rms_m), so that a
// reader sees which of the two a run was.
// Every pass is a deterministic run, so the record, and the run on it, are the same
// bytes every time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {

struct Model;

/// A finished record: r(min(i, n - 1)).
class RecordedVector final : public RecordedReference {
 public:
  explicit RecordedVector(std::vector<double> values);
  double At(long i) const override;
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> values_;
};

struct OracleRecordReport {
  int iterations = 0;
  // rms of r_n - r_{n-1} over the run's control ticks, n = 1..iterations
  std::vector<double> record_change_rms_m;
  // a pass that stopped on a fault: its record holds its last value from there
  std::vector<std::string> faults;
};

/// r_N of a compiled driven model whose passive pre-run is set (Model::passive); it
/// ignores Model::oracle_record. Throws what a pass's run throws.
std::shared_ptr<const RecordedVector> RecordClosedLoopOracle(const Model& model, int iterations,
                                                             OracleRecordReport* report);

}  // namespace heavesim
