// `heavesim tune`: one controller's gains searched on training seeds by one rule
// (docs/comparisons.md), written as a scenario fragment that extends the tuned scenario.
//   rule: the highest mean CE over the training seeds among the gains whose every run
//     ends with status ok and no W or dW violation (Formula 37 as the scenario's
//     control.limits reads it); a failed run or a violation makes gains infeasible,
//     never a CE.
//   search: a log grid around the scenario's own gains, then Brent's minimiser
//     (Boost.Math) on each gain's logarithm in turn. Debian 12's NLopt would bring
//     Nelder-Mead, but Brent on one gain at a time is what Boost (already a dependency,
//     header-only) gives, and with at most two gains per controller it is enough.
// Every evaluation runs its seeds on the job pool (sim/parallel_for.h); the sequence of
// evaluations does not depend on the pool, so neither do the fragment's bytes.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/output.h"
#include "sim/seed_statistics.h"

namespace heavesim {

/// A gain the search changes: its scenario key and the scenario's own value.
struct TunedGain {
  std::string key;  // e.g. "control.pi.kp_1ps"
  double base = 0.0;
};

/// The gains searched for a controller kind (pi: kp, ki; adrc: the controller and observer
/// bandwidths; mptp and pso-mptp: control.mptp.r_weight; mpc: control.mpc.r_weight, Q
/// being a normalisation), at the values `scenario` gives them.
std::vector<TunedGain> GainsOf(const Scenario& scenario);

inline constexpr int kTuneGridPoints = 5;         // per gain: base x 4^{-2..2}
inline constexpr double kTuneGridFactor = 4.0;
inline constexpr int kTuneBrentEvaluations = 8;   // per gain, over a grid step either side
inline constexpr int kTuneBracketMoves = 3;       // a best at the bracket's edge moves it on

struct TuneRequest {
  std::string scenario_path;
  std::vector<std::string> sets;  // the user's --set, applied to every run
  std::string controller;         // a ControllerKind name
  SeedRange seeds{1, 5};
  int jobs = 1;
  std::string fragment_path;      // where the fragment will be written (its extends is relative to
                                  // it); empty: standard output, relative to the current directory
  ProgressFn progress;            // (evaluations done, evaluations planned)
};

/// One evaluation: the gains, each training seed's outcome, the score.
struct TuneEvaluation {
  std::vector<double> gains;
  bool feasible = false;
  double mean_ce_percent = 0.0;       // feasible only
  std::vector<double> ce_percent;     // per seed, feasible only
  std::string infeasible_because;     // the first seeds that broke the rule
};

struct TuneResult {
  int exit_code = 0;       // 0; 2 the scenario did not load; 3 no gains met the rule
  std::string error;       // what went wrong (exit_code != 0)
  std::vector<TunedGain> gains;
  std::vector<TuneEvaluation> evaluations;  // in the order run
  std::size_t best = 0;                     // index into evaluations
  std::string fragment;                     // the YAML text (exit_code 0)
};

/// Runs the search; writes nothing (the caller writes `fragment`).
TuneResult Tune(const TuneRequest& request);

}  // namespace heavesim
