// The operational limit of a campaign: for each combination of the axes other than
// Hs, the largest Hs that passes every criterion (OP_LIM), found on the grid and then
// by bisection between the last passing and the first failing grid Hs; the forecast
// limit OP_WF = alpha OP_LIM with a user's alpha table; and, with an Hs x Tp scatter
// table, the workability (the share of the sea states under the limit), DNV-ST-N001.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"

namespace heavesim::campaign {

/// One run along Hs: the value of the limit axis and whether the case passed.
struct HsPoint {
  double hs = 0.0;
  bool pass = false;
  std::string governing;  // of a failing case; of one without a result, its status
  bool result = true;     // false: no result to judge (not run, stopped by a fault, an error)
};

/// The next Hs to run for one group, or nothing when the bracket [last pass, first
/// fail] is narrower than `tolerance` or than two neighbouring doubles, when there is
/// none (all pass, or the first fails), or when a case without a result stands where
/// the bracket would be (the search cannot go on past it: the limit is unfinished).
std::optional<double> NextProbe(const std::vector<HsPoint>& points, double tolerance);

struct LimitFound {
  enum class Kind { kFound, kBelowGrid, kAboveGrid, kUnfinished };
  Kind kind = Kind::kFound;
  double limit = 0.0;       // the largest passing Hs (kAboveGrid: the largest run; kBelowGrid: 0;
                            // kUnfinished: the largest known to pass, a lower bound)
  std::optional<double> first_fail;  // the smallest failing Hs above it (none: kAboveGrid, or
                                     // kUnfinished with no failure known)
  std::string governing;    // what failed at first_fail
  bool monotone = true;     // false: a case passes above a failing one (the limit is then the first)
  int runs = 0;
  // kUnfinished: the first case along Hs without a result, where the search stopped
  double unresolved_hs = 0.0;
  std::string unresolved_status;  // not_run, failed, error
};

LimitFound FindLimit(const std::vector<HsPoint>& points);

/// A two-column table (x, y), rising in x, read from CSV with a header row.
struct Curve {
  std::vector<double> x, y;
  double At(double v) const;  // linear between points, the end values beyond them
};
bool ReadAlphaCsv(const std::string& path, Curve* alpha, std::vector<Diagnostic>* errors);

/// Occurrences of sea states: rows of Hs, columns of Tp (header: a label, then Tp values).
struct ScatterTable {
  std::vector<double> hs_m, tp_s;
  std::vector<std::vector<double>> count;  // [hs][tp]
};
bool ReadScatterCsv(const std::string& path, ScatterTable* table, std::vector<Diagnostic>* errors);

/// Percent of the scatter's occurrences with Hs <= limit(Tp), limit linear in Tp
/// between the campaign's Tp values; sea states outside them count as not workable.
double Workability(const ScatterTable& table, const Curve& limit_by_tp);

}  // namespace heavesim::campaign
