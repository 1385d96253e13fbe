// What a campaign reads from each case's run (summary.json) and how a case is judged:
// every criterion's value, its utilisation (1 = at the limit), pass or fail, and the
// governing criterion (the highest utilisation).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/campaign_file.h"

namespace heavesim::campaign {

/// The figures of one run that the criteria read; a driven run has them all, a
/// passive one (controller none) no drive figures and CE 0 (nothing compensates).
struct CaseMetrics {
  // ok; rope_parted (the tension passed rope.mbl_N: the run stopped there, and the case
  // fails its lift); failed (a numerical fault stopped the run); error (it did not run)
  std::string status = "ok";
  std::string reason;
  double static_weight_N = 0.0;  // m g of the payload: what DAF and slack are relative to
  double tension_max_N = 0.0, tension_min_N = 0.0;
  long snaps = 0;                // slack events: each ends in a snap as the rope re-tautens
  double residual_heave_m = 0.0; // max |payload heave| about its start
  std::optional<double> ce_percent, winch_speed_mps, torque_Nm, current_A, power_kW;
};

/// From a run's summary.json (sim/run.h) and the payload's static weight.
CaseMetrics MetricsFromSummary(const nlohmann::json& summary, double static_weight_N);

nlohmann::ordered_json MetricsJson(const CaseMetrics& m);
CaseMetrics MetricsFromJson(const nlohmann::json& j);

/// A criterion's value in a case, or nothing when the case has no such figure (the
/// drive's figures of a passive run): such a criterion does not apply and passes.
std::optional<double> CriterionValue(CriterionKind kind, const CaseMetrics& m);

struct Judgement {
  std::vector<std::optional<double>> values;        // per criterion, in the campaign's order
  std::vector<std::optional<double>> utilisations;  // value / limit (max), limit / value (min)
  bool ran = true;                 // the run finished (status ok)
  bool pass = false;               // ran, and every utilisation <= 1
  double max_utilisation = 0.0;    // infinity when a run did not finish
  std::string governing;           // the criterion with the highest utilisation, or the status
};

Judgement Judge(const std::vector<Criterion>& criteria, const CaseMetrics& m);

}  // namespace heavesim::campaign
