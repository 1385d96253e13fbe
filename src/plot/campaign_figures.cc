// The figures of a campaign directory (DIR/cells.csv, DIR/limits.csv, DIR/summary.json
// as `heavesim campaign` writes them):
//   operability_<group>.png  the utilisation of every grid case over Hs x Tp, one per
//                            combination of the other axes (heading, controller, ...),
//                            pass and fail marked, the limiting Hs drawn over it
//   limits.png               the limiting Hs against Tp of every combination: with and
//                            without compensation side by side
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/parse_number.h"
#include "plot/figures.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {

namespace fs = std::filesystem;

namespace {

// cells.csv holds words (controller names, statuses) beside numbers, and quoted
// reasons: a table of strings, RFC 4180 quoting
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

bool ReadText(const fs::path& path, TextTable* t) {
  std::ifstream in(path);
  if (!in) return false;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  for (char c; in.get(c);) {
    any = true;
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') cell += static_cast<char>(in.get());
        else quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n') {
      row.push_back(std::move(cell));
      cell.clear();
      (t->header.empty() ? t->header : t->rows.emplace_back()) = std::move(row);
      row.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  return any && !t->header.empty();
}

double Number(const std::string& s) {
  double v = NAN;
  if (s == "inf") return INFINITY;
  return ParseDouble(s, &v) ? v : NAN;
}

// a cell reaches halfway to each neighbouring grid value (at the ends, as far as on its
// other side): the boxes tile the plane however unevenly the grid is spaced
std::map<double, std::pair<double, double>> Edges(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::map<double, std::pair<double, double>> e;
  for (std::size_t i = 0; i < v.size(); ++i) {
    double left = i > 0 ? 0.5 * (v[i] - v[i - 1]) : NAN, right = i + 1 < v.size() ? 0.5 * (v[i + 1] - v[i]) : NAN;
    if (std::isnan(left)) left = std::isnan(right) ? 0.5 : right;
    if (std::isnan(right)) right = left;
    e[v[i]] = {v[i] - left, v[i] + right};
  }
  return e;
}

std::string FileName(const std::string& group) {
  std::string s;
  for (char c : group) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return s.empty() ? "all" : s;
}

std::string Block(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::ostringstream s;
  s.precision(10);
  s << "$" << name << " << EOD\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) s << (i ? " " : "") << r[i];
    s << "\n";
  }
  if (rows.empty()) s << "NaN NaN NaN NaN NaN NaN NaN\n";  // gnuplot wants a row to plot
  s << "EOD\n";
  return s.str();
}

}  // namespace

bool IsCampaignDir(const std::string& dir) {
  return fs::exists(fs::path(dir) / "cells.csv") && fs::exists(fs::path(dir) / "summary.json");
}

bool MakeCampaignFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                         const PlotOptions& options, PlotResult* result) {
  std::ifstream sin(fs::path(in_dir) / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(sin, nullptr, false);
  TextTable cells, limits;
  if (summary.is_discarded() || !summary.contains("axes") || !ReadText(fs::path(in_dir) / "cells.csv", &cells)) {
    result->error = in_dir + ": summary.json or cells.csv is not a campaign's";
    return false;
  }
  const std::string hs_key = summary.value("/limit/hs"_json_pointer, std::string("sea.hs_m"));
  const std::string tp_key = summary.value("/limit/tp"_json_pointer, std::string("sea.tp_s"));
  const std::vector<std::string> axes = summary["axes"].get<std::vector<std::string>>();
  const int hs = cells.Column(hs_key), tp = cells.Column(tp_key);
  if (hs < 0 || tp < 0) {
    result->skipped.push_back("operability maps: the campaign has no " + (hs < 0 ? hs_key : tp_key) + " axis");
    return true;
  }
  std::vector<int> others;
  for (const std::string& a : axes)
    if (a != hs_key && a != tp_key) others.push_back(cells.Column(a));
  auto group_of = [&](const std::vector<std::string>& row, const TextTable& t) {
    std::string g;
    for (std::size_t k = 0; k < others.size(); ++k) {
      const int c = t.Column(cells.header[others[k]]);
      g += (g.empty() ? "" : ", ") + cells.header[others[k]] + "=" + (c >= 0 ? row[c] : "?");
    }
    return g;
  };
  const bool have_limits = ReadText(fs::path(in_dir) / "limits.csv", &limits);
  std::vector<std::string> order;
  std::map<std::string, std::vector<const std::vector<std::string>*>> groups;
  for (const auto& row : cells.rows) {
    if (row.size() != cells.header.size() || row[cells.Column("origin")] != "grid") continue;
    const std::string g = group_of(row, cells);
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(&row);
  }
  std::map<std::string, std::vector<std::vector<double>>> limit_rows;
  if (have_limits) {
    const int lt = limits.Column("tp_s"), ll = limits.Column("limit");
    for (const auto& row : limits.rows)
      if (lt >= 0 && ll >= 0 && row.size() == limits.header.size())
        limit_rows[group_of(row, limits)].push_back({Number(row[lt]), Number(row[ll])});
    for (auto& [g, rows] : limit_rows) std::sort(rows.begin(), rows.end());
  }
  const int util = cells.Column("max_utilisation"), pass = cells.Column("pass"), status = cells.Column("status");
  for (const std::string& g : order) {
    std::vector<double> tps, hss;
    for (const auto* r : groups[g]) {
      tps.push_back(Number((*r)[tp]));
      hss.push_back(Number((*r)[hs]));
    }
    const auto ex = Edges(tps), ey = Edges(hss);
    std::vector<std::vector<double>> rated, steep, stopped, passed, failed, parted;
    for (std::size_t i = 0; i < groups[g].size(); ++i) {
      const auto& r = *groups[g][i];
      const double x = tps[i], y = hss[i];
      if (r[status] == "too_steep") {
        steep.push_back({x, y, ex.at(x).first, ex.at(x).second, ey.at(y).first, ey.at(y).second});
        continue;
      }
      // a case that a fault stopped (or that did not run) has no utilisation to colour:
      // its cell says so instead of counting as a lift that failed its criteria
      if (r[status] != "ok" && r[status] != "rope_parted") {
        stopped.push_back({x, y, ex.at(x).first, ex.at(x).second, ey.at(y).first, ey.at(y).second});
        continue;
      }
      const double u = Number(r[util]);
      rated.push_back({x, y, ex.at(x).first, ex.at(x).second, ey.at(y).first, ey.at(y).second,
                       std::isfinite(u) ? std::min(u, 2.0) : 2.0});
      (r[status] == "rope_parted" ? parted : r[pass] == "yes" ? passed : failed).push_back({x, y});
    }
    const std::string png = (fs::path(out_dir) / ("operability_" + FileName(g) + ".png")).string();
    std::string s = Preamble(png, options);
    s += "set title " + Quote("Operability: " + (g.empty() ? std::string("all cases") : g)) + "\n";
    s += "set xlabel " + Quote(tp_key + " (s)") + "\nset ylabel " + Quote(hs_key + " (m)") + "\n";
    s += "set cbrange [0:2]\nset cblabel 'utilisation (largest over the criteria; >= 2 clipped)'\n";
    s += "set palette defined (0 '#1a9850', 0.7 '#a6d96a', 1 '#fee08b', 1.0001 '#fdae61', 2 '#d73027')\n";
    s += "set style fill solid 1.0 noborder\n";
    s += Block("rated", rated) + Block("steep", steep) + Block("stopped", stopped) + Block("passed", passed) +
         Block("failed", failed) + Block("parted", parted) + Block("limit", limit_rows[g]);
    s += "plot $rated using 1:2:3:4:5:6:7 with boxxyerror lc palette notitle, \\\n"
         "     $steep using 1:2:3:4:5:6 with boxxyerror fs pattern 4 lc rgb '#777777' title 'too steep (not run)', \\\n"
         "     $stopped using 1:2:3:4:5:6 with boxxyerror fs pattern 2 lc rgb '#202020' "
         "title 'run failed (numerical fault): no result', \\\n"
         "     $passed using 1:2 with points pt 7 ps 1.2 lc rgb 'black' title 'pass', \\\n"
         "     $failed using 1:2 with points pt 2 ps 1.2 lw 2 lc rgb 'black' title 'fail', \\\n"
         "     $parted using 1:2 with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'fail: rope parted (circled)', \\\n"
         "     $limit using 1:2 with linespoints lw 3 pt 9 lc rgb '#2040a0' title 'limiting Hs (bisection)'\n";
    if (!RunGnuplot(gnuplot, s, png, &result->error)) return false;
    result->written.push_back(png);
  }
  if (have_limits && !limit_rows.empty()) {
    Figure f;
    f.title = "Limiting " + hs_key + " against " + tp_key;
    f.xlabel = tp_key + " (s)";
    Panel p;
    p.ylabel = hs_key + " limit (m)";
    for (const std::string& g : order) {
      Series series;
      series.title = g.empty() ? "limit" : g;
      for (const auto& r : limit_rows[g]) {
        series.x.push_back(r[0]);
        series.y.push_back(r[1]);
      }
      series.style = "lw 2 pt 7";
      p.series.push_back(std::move(series));
    }
    f.panels.push_back(std::move(p));
    const std::string png = (fs::path(out_dir) / "limits.png").string();
    if (!RunGnuplot(gnuplot, FigureScript(f, png, options), png, &result->error)) return false;
    result->written.push_back(png);
  }
  return true;
}

}  // namespace heavesim::plot
