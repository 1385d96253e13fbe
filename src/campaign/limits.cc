#include "campaign/limits.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/parse_number.h"

namespace heavesim::campaign {

namespace {

// spaces around a cell are a spreadsheet's; "inf" and "nan" are not occurrences
bool ParseFiniteNumber(std::string cell, double* out) {
  const auto first = cell.find_first_not_of(" \t");
  if (first == std::string::npos) return false;
  cell = cell.substr(first, cell.find_last_not_of(" \t") - first + 1);
  return ParseDouble(cell, out) && std::isfinite(*out);
}

std::vector<HsPoint> Sorted(std::vector<HsPoint> p) {
  std::stable_sort(p.begin(), p.end(), [](const HsPoint& a, const HsPoint& b) { return a.hs < b.hs; });
  return p;
}

// the first case that is not a known pass: a failure, or a case without a result
std::size_t FirstFail(const std::vector<HsPoint>& p) {
  std::size_t i = 0;
  while (i < p.size() && p[i].result && p[i].pass) ++i;
  return i;
}

// Rows of numbers after one header row; each cell a finite number except the header.
bool ReadNumberRows(const std::string& path, std::vector<std::string>* header,
                    std::vector<std::vector<double>>* rows, std::vector<Diagnostic>* errors) {
  std::ifstream in(path);
  if (!in) {
    errors->push_back({path, 1, 1, "", "cannot read the file"});
    return false;
  }
  std::string line;
  int line_no = 0;
  bool ok = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::vector<int> columns;
    std::stringstream ss(line);
    int column = 1;
    for (std::string cell; std::getline(ss, cell, ',');) {
      columns.push_back(column);
      column += static_cast<int>(cell.size()) + 1;
      cells.push_back(cell);
    }
    if (header->empty()) {
      *header = cells;
      continue;
    }
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0.0;
      if (!ParseFiniteNumber(cells[i], &v)) {
        errors->push_back({path, line_no, columns[i], "", "expected a number, got \"" + cells[i] + "\""});
        ok = false;
      }
      row.push_back(v);
    }
    if (row.size() != header->size()) {
      errors->push_back({path, line_no, 1, "",
                         "expected " + std::to_string(header->size()) + " columns like the header, got " +
                             std::to_string(row.size())});
      ok = false;
    }
    rows->push_back(std::move(row));
  }
  if (ok && rows->empty()) {
    errors->push_back({path, 1, 1, "", "no rows of numbers below the header"});
    ok = false;
  }
  return ok;
}

bool Rising(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return false;
  return true;
}

}  // namespace

std::optional<double> NextProbe(const std::vector<HsPoint>& points, double tolerance) {
  const std::vector<HsPoint> p = Sorted(points);
  const std::size_t f = FirstFail(p);
  if (f == 0 || f == p.size() || !p[f].result) return std::nullopt;
  const double lo = p[f - 1].hs, hi = p[f].hs;
  if (hi - lo <= tolerance) return std::nullopt;
  const double mid = 0.5 * (lo + hi);
  // no double between the two: the bracket is as narrow as it can be
  if (!(lo < mid && mid < hi)) return std::nullopt;
  return mid;
}

LimitFound FindLimit(const std::vector<HsPoint>& points) {
  const std::vector<HsPoint> p = Sorted(points);
  LimitFound r;
  r.runs = static_cast<int>(p.size());
  const std::size_t f = FirstFail(p);
  bool failed_below = false;
  for (std::size_t i = f; i < p.size(); ++i) {
    if (p[i].result && p[i].pass && failed_below) r.monotone = false;
    if (p[i].result && !p[i].pass) failed_below = true;
  }
  if (f == p.size()) {
    r.kind = LimitFound::Kind::kAboveGrid;
    r.limit = p.empty() ? 0.0 : p.back().hs;
    return r;
  }
  if (!p[f].result) {
    r.kind = LimitFound::Kind::kUnfinished;
    r.limit = f > 0 ? p[f - 1].hs : 0.0;
    r.unresolved_hs = p[f].hs;
    r.unresolved_status = p[f].governing;
    for (std::size_t i = f; i < p.size(); ++i)
      if (p[i].result && !p[i].pass) {
        r.first_fail = p[i].hs;
        r.governing = p[i].governing;
        break;
      }
    return r;
  }
  r.first_fail = p[f].hs;
  r.governing = p[f].governing;
  if (f == 0) {
    r.kind = LimitFound::Kind::kBelowGrid;
    return r;
  }
  r.limit = p[f - 1].hs;
  return r;
}

double Curve::At(double v) const {
  if (x.empty()) return 0.0;
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double t = (v - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

bool ReadAlphaCsv(const std::string& path, Curve* alpha, std::vector<Diagnostic>* errors) {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  if (!ReadNumberRows(path, &header, &rows, errors)) return false;
  if (header.size() != 2) {
    errors->push_back({path, 1, 1, "", "expected two columns: hs_m, alpha"});
    return false;
  }
  Curve c;
  for (const auto& r : rows) {
    c.x.push_back(r[0]);
    c.y.push_back(r[1]);
  }
  if (!Rising(c.x)) {
    errors->push_back({path, 2, 1, "", "the hs_m column must rise from row to row"});
    return false;
  }
  for (double a : c.y)
    if (!(a > 0.0 && a <= 1.0)) {
      errors->push_back({path, 2, 1, "", "alpha is a reduction factor in (0, 1]"});
      return false;
    }
  *alpha = std::move(c);
  return true;
}

bool ReadScatterCsv(const std::string& path, ScatterTable* table, std::vector<Diagnostic>* errors) {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  if (!ReadNumberRows(path, &header, &rows, errors)) return false;
  ScatterTable t;
  for (std::size_t i = 1; i < header.size(); ++i) {
    double tp = 0.0;
    if (!ParseFiniteNumber(header[i], &tp) || tp <= 0) {
      errors->push_back({path, 1, 1, "", "the header is a label, then the Tp of each column in s; got \"" + header[i] + "\""});
      return false;
    }
    t.tp_s.push_back(tp);
  }
  for (const auto& r : rows) {
    t.hs_m.push_back(r[0]);
    t.count.emplace_back(r.begin() + 1, r.end());
    for (double c : t.count.back())
      if (c < 0) {
        errors->push_back({path, 2, 1, "", "occurrences cannot be negative"});
        return false;
      }
  }
  if (t.tp_s.empty()) {
    errors->push_back({path, 1, 1, "", "no Tp columns"});
    return false;
  }
  *table = std::move(t);
  return true;
}

double Workability(const ScatterTable& table, const Curve& limit_by_tp) {
  double total = 0.0, workable = 0.0;
  for (std::size_t i = 0; i < table.hs_m.size(); ++i)
    for (std::size_t j = 0; j < table.tp_s.size(); ++j) {
      const double n = table.count[i][j];
      total += n;
      const double tp = table.tp_s[j];
      const bool inside = !limit_by_tp.x.empty() && tp >= limit_by_tp.x.front() && tp <= limit_by_tp.x.back();
      if (inside && table.hs_m[i] <= limit_by_tp.At(tp)) workable += n;
    }
  return total > 0 ? 100.0 * workable / total : 0.0;
}

}  // namespace heavesim::campaign
