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

#include "sim/pre_run.h"

namespace heavesim {

struct Model;

struct OracleRecordReport {
  int iterations = 0;
  // rms of r_n - r_{n-1} over the run's control ticks, n = 1..iterations
  std::vector<double> record_change_rms_m;
  // a pass that stopped before its end: "pass n: why" (its record holds its last value
  // from there)
  std::vector<std::string> faults;
};

/// The passes r_1 .. r_N of a compiled driven model whose passive pre-run is set
/// (Model::passive): pass n runs a copy of `model` whose oracle reads r_{n-1}. With
/// `concurrent`, each pass runs on a thread of its own beside the one before it, one
/// horizon behind it (each reads what the one before has published), and beside the
/// driven run that reads r_N: on two cores the N + 2 runs take about (N + 2) / 2 runs'
/// time instead of N + 2. The records are the same numbers either way.
std::vector<std::shared_ptr<const PreRunRecord>> RecordOraclePasses(const Model& model, int iterations,
                                                                    bool concurrent);

/// What the passes of `model` found (waits for their ends).
OracleRecordReport ReportOraclePasses(const Model& model);

}  // namespace heavesim
