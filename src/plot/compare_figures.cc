// The figures of a compare directory: DIR/<scenario>/<controller>/timeseries.csv and
// DIR/table.json (as `heavesim compare` writes them).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "plot/csv_table.h"
#include "plot/figures.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {

namespace fs = std::filesystem;

namespace {

struct Pair {
  std::string scenario, controller;
};

// the pairs in table.json's order, then any other <scenario>/<controller>/ on disk, sorted
std::vector<Pair> FindPairs(const fs::path& dir, const nlohmann::json& table) {
  std::vector<Pair> pairs;
  auto known = [&](const std::string& s, const std::string& c) {
    return std::any_of(pairs.begin(), pairs.end(), [&](const Pair& p) { return p.scenario == s && p.controller == c; });
  };
  if (table.is_array())
    for (const auto& row : table)
      if (row.contains("scenario") && row.contains("controller")) {
        const std::string s = row["scenario"].get<std::string>(), c = row["controller"].get<std::string>();
        if (!known(s, c)) pairs.push_back({s, c});
      }
  std::vector<Pair> found;
  for (const auto& s : fs::directory_iterator(dir))
    if (s.is_directory())
      for (const auto& c : fs::directory_iterator(s.path()))
        if (c.is_directory() && fs::exists(c.path() / "timeseries.csv"))
          found.push_back({s.path().filename().string(), c.path().filename().string()});
  std::sort(found.begin(), found.end(), [](const Pair& a, const Pair& b) {
    return std::tie(a.scenario, a.controller) < std::tie(b.scenario, b.controller);
  });
  for (const Pair& p : found)
    if (!known(p.scenario, p.controller)) pairs.push_back(p);
  return pairs;
}

nlohmann::json ReadTable(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

// What stopped the run of a pair before its end ("" when it finished): its row of
// table.json, else its own summary.json; a run with neither is not known to have finished
std::string StoppedBy(const fs::path& dir, const Pair& p, const nlohmann::json& table) {
  auto of = [](const nlohmann::json& j) -> std::string {
    const std::string status = j.value("status", std::string("unknown"));
    if (status == "ok") return "";
    return status + (j.contains("reason") ? ": " + j["reason"].get<std::string>() : std::string());
  };
  if (table.is_array())
    for (const auto& row : table)
      if (row.value("scenario", "") == p.scenario && row.value("controller", "") == p.controller) return of(row);
  const nlohmann::json summary = ReadTable(dir / p.scenario / p.controller / "summary.json");
  if (!summary.is_object()) return "no summary.json: not known to have finished";
  return of(summary);
}

std::vector<double> FromFirst(std::vector<double> v) {
  const auto first = std::find_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  const double f = first == v.end() ? 0.0 : *first;
  for (double& x : v) x -= f;
  return v;
}

// a row of table.json with a CE of a run that finished (a table of another version may
// hold the partial CE of a failed run)
bool Finished(const nlohmann::json& row) {
  return row.contains("ce_percent") && row["ce_percent"].is_number() && row.value("status", "") == "ok";
}

// the CE bars: HeaveSim's as boxes, the paper's as black marks on them
std::string CeScript(const nlohmann::json& table, const std::string& png, const PlotOptions& options, int* bars) {
  std::vector<std::string> scenarios, controllers;
  for (const auto& row : table) {
    if (!Finished(row)) continue;
    const std::string s = row["scenario"].get<std::string>(), c = row["controller"].get<std::string>();
    if (std::find(scenarios.begin(), scenarios.end(), s) == scenarios.end()) scenarios.push_back(s);
    if (std::find(controllers.begin(), controllers.end(), c) == controllers.end()) controllers.push_back(c);
  }
  const double n = static_cast<double>(controllers.size()), width = 0.8 / std::max(1.0, n);
  std::string data, paper = "$paper << EOD\n";
  double low = 100;
  *bars = 0;
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    data += "$c" + std::to_string(k) + " << EOD\n";
    for (const auto& row : table) {
      if (!Finished(row) || row["controller"] != controllers[k]) continue;
      const auto i =
          std::find(scenarios.begin(), scenarios.end(), row["scenario"].get<std::string>()) - scenarios.begin();
      const double x = double(i) + (double(k) - (n - 1) / 2) * width;
      const double ce = row["ce_percent"].get<double>();
      data += std::to_string(x) + " " + std::to_string(ce) + "\n";
      low = std::min(low, ce);
      ++*bars;
      if (row.contains("paper_ce_percent")) {
        paper += std::to_string(x) + " " + std::to_string(row["paper_ce_percent"].get<double>()) + "\n";
        low = std::min(low, row["paper_ce_percent"].get<double>());
      }
    }
    data += "EOD\n";
  }
  paper += "EOD\n";
  std::string s = Preamble(png, options) + data + paper;
  s += "set multiplot layout 1,1 title 'Compensation efficiency CE per scenario and controller: HeaveSim (bars), "
       "the paper (marks)'\n";
  s += "set ylabel 'CE (%)'\nset xlabel 'scenario'\n";
  s += "set style fill solid 0.85 border -1\nset boxwidth " + std::to_string(width * 0.95) + " absolute\n";
  const double bottom = std::max(0.0, std::floor((low - 5.0) / 5.0) * 5.0);
  s += "set yrange [" + std::to_string(bottom) + ":101]\n";
  s += "set xrange [-0.6:" + std::to_string(double(scenarios.size()) - 0.4) + "]\nset xtics (";
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    s += (i ? ", " : "") + Quote(scenarios[i]) + " " + std::to_string(i);
  s += ")\nplot ";
  for (std::size_t k = 0; k < controllers.size(); ++k)
    s += "$c" + std::to_string(k) + " using 1:2 with boxes title " + Quote(controllers[k]) + ", \\\n     ";
  s += "$paper using 1:2 with points pt 5 ps 1.1 lc rgb 'black' title 'paper'\nunset multiplot\nset output\n";
  return s;
}

}  // namespace

bool IsCompareDir(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "table.json")) return true;
  std::error_code ec;
  for (const auto& s : fs::directory_iterator(dir, ec))
    if (s.is_directory())
      for (const auto& c : fs::directory_iterator(s.path(), ec))
        if (c.is_directory() && fs::exists(c.path() / "timeseries.csv")) return true;
  return false;
}

bool MakeCompareFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                        const PlotOptions& options, PlotResult* result) {
  const fs::path dir(in_dir);
  const nlohmann::json table = ReadTable(dir / "table.json");
  const std::vector<Pair> pairs = FindPairs(dir, table);

  // group the runs by scenario, keeping the order
  std::vector<std::string> scenarios;
  std::map<std::string, std::vector<std::string>> controllers;
  for (const Pair& p : pairs) {
    if (!controllers.count(p.scenario)) scenarios.push_back(p.scenario);
    controllers[p.scenario].push_back(p.controller);
  }

  // Figs. 9b and 9c: every controller on one case
  for (const std::string& s : scenarios) {
    Figure displacement{
        "Compensation displacement on " + s + " (paper Fig. 9b)", "time (s)", {{"winch pay-out (m)", {}}}};
    Figure error{"Compensation error on " + s + " (paper Fig. 9c)", "time (s)", {{"compensation error d (m)", {}}}};
    Series reference;
    for (const std::string& c : controllers[s]) {
      // a partial run is no result: left out of the figures, and said so
      if (const std::string why = StoppedBy(dir, {s, c}, table); !why.empty()) {
        result->skipped.push_back(s + "/" + c + ": left out, the run did not finish (" + why + ")");
        continue;
      }
      const fs::path csv = dir / s / c / "timeseries.csv";
      CsvTable ts;
      std::string why;
      if (!fs::exists(csv) || !ReadCsv(csv.string(), &ts, &why) || !ts.Has("time_s")) {
        result->skipped.push_back(s + "/" + c + ": " + (why.empty() ? "no timeseries.csv with time_s" : why));
        continue;
      }
      const auto& t = ts.Column("time_s");
      if (ts.Has("winch_length_m"))
        displacement.panels[0].series.push_back({c, t, FromFirst(ts.Column("winch_length_m"))});
      else if (ts.Has("load_z_m"))
        displacement.panels[0].series.push_back({c + " (load z - first)", t, FromFirst(ts.Column("load_z_m"))});
      if (ts.Has("load_error_m")) error.panels[0].series.push_back({c, t, ts.Column("load_error_m")});
      if (reference.x.empty() && ts.Has("boom_tip_heave_m"))
        reference = {"boom tip heave (to compensate)", t, ts.Column("boom_tip_heave_m"),
                     "dt 2 lw 1.5 lc rgb '#505050'"};
    }
    if (!displacement.panels[0].series.empty() && !reference.x.empty())
      displacement.panels[0].series.push_back(reference);
    auto draw = [&](const Figure& figure, const std::string& name) {
      if (figure.panels[0].series.empty()) {
        result->skipped.push_back(name + ": no run of " + s + " has the columns");
        return true;
      }
      const std::string png = (fs::path(out_dir) / name).string();
      if (!RunGnuplot(gnuplot, FigureScript(figure, png, options), png, &result->error)) return false;
      result->written.push_back(png);
      return true;
    };
    if (!draw(displacement, s + "_displacement.png") || !draw(error, s + "_error.png")) return false;
  }

  // the CE table as bars beside the paper's values
  if (!table.is_array()) {
    result->skipped.push_back("ce.png: no readable table.json in " + in_dir);
  } else {
    const std::string png = (fs::path(out_dir) / "ce.png").string();
    int bars = 0;
    const std::string script = CeScript(table, png, options, &bars);
    if (bars == 0) {
      result->skipped.push_back("ce.png: no row of table.json has ce_percent");
    } else {
      if (!RunGnuplot(gnuplot, script, png, &result->error)) return false;
      result->written.push_back(png);
    }
  }
  return true;
}

}  // namespace heavesim::plot
