// The figures of one run: DIR/timeseries.csv, DIR/summary.json, DIR/pendulum.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plot/csv_table.h"
#include "plot/figures.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {

namespace fs = std::filesystem;

namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::vector<double> Scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

// the column minus its first finite value (the compensation displacement)
std::vector<double> FromFirst(const std::vector<double>& v) {
  double first = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      first = x;
      break;
    }
  std::vector<double> out(v);
  for (double& x : out) x -= first;
  return out;
}

// the columns of `names` the table lacks, as "a, b"; empty if none
std::string Missing(const CsvTable& t, const std::vector<std::string>& names) {
  std::string m;
  for (const auto& n : names)
    if (!t.Has(n)) m += (m.empty() ? "" : ", ") + n;
  return m;
}

// a horizontal line over the time span: limits of W and dW
Series Level(const std::vector<double>& time, double y, const std::string& title, const std::string& style) {
  return {title, {time.front(), time.back()}, {y, y}, style};
}

const char* kLimitStyle = "dt 2 lw 1.5 lc rgb '#c00000'";
const char* kReferenceStyle = "dt 2 lw 1.5 lc rgb '#505050'";

struct Maker {
  const std::string& out_dir;
  const std::string& gnuplot;
  const PlotOptions& options;
  PlotResult* result;
  std::string stopped;  // how a run that did not finish ended: on every figure's title

  bool Draw(const std::string& name, const Figure& figure) {
    const std::string png = (fs::path(out_dir) / name).string();
    Figure marked = figure;
    if (!stopped.empty()) marked.title = stopped + " - partial run, not a result: " + figure.title;
    if (!RunGnuplot(gnuplot, FigureScript(marked, png, options), png, &result->error)) return false;
    result->written.push_back(png);
    return true;
  }
  void Skip(const std::string& name, const std::string& why) { result->skipped.push_back(name + ": " + why); }
};

// W_limit_mps and dW_limit_mps of summary.json (compensation.limits), if there
bool DriveLimits(const fs::path& summary_path, double* w_limit, double* dw_limit) {
  std::ifstream in(summary_path);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("compensation") || !j["compensation"].contains("limits")) return false;
  const auto& d = j["compensation"]["limits"];
  if (!d.contains("W_limit_mps") || !d.contains("dW_limit_mps")) return false;
  *w_limit = d["W_limit_mps"].get<double>();
  *dw_limit = d["dW_limit_mps"].get<double>();
  return true;
}

// the static tension and the slack threshold of summary.json `lift`
bool LiftLevels(const fs::path& summary_path, double* static_N, double* slack_N) {
  std::ifstream in(summary_path);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("lift")) return false;
  const auto& l = j["lift"];
  if (!l.contains("static_tension_N") || !l.contains("slack_threshold_N")) return false;
  *static_N = l["static_tension_N"].get<double>();
  *slack_N = l["slack_threshold_N"].get<double>();
  return true;
}

// "FAILED at 48.4 s" or "ROPE PARTED at 51.2 s" when summary.json says the run stopped
// before its end; "" when it finished or there is no summary
std::string StoppedStamp(const fs::path& summary_path) {
  std::ifstream in(summary_path);
  if (!in) return "";
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("status", "ok") == "ok") return "";
  char at[48] = "";
  if (j.contains("stopped_at_s") && j["stopped_at_s"].is_number())
    std::snprintf(at, sizeof at, " at %.1f s", j["stopped_at_s"].get<double>());
  return std::string(j["status"] == "rope_parted" ? "ROPE PARTED" : "FAILED") + at;
}

}  // namespace

bool MakeRunFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                    const PlotOptions& options, PlotResult* result) {
  const fs::path dir(in_dir);
  Maker make{out_dir, gnuplot, options, result, StoppedStamp(dir / "summary.json")};
  CsvTable ts;
  const bool have_ts = fs::exists(dir / "timeseries.csv");
  if (have_ts && !ReadCsv((dir / "timeseries.csv").string(), &ts, &result->error)) return false;
  const bool timed = have_ts && ts.Has("time_s") && ts.rows() > 1;
  const std::string no_ts =
      have_ts ? "timeseries.csv has no time_s column or fewer than 2 rows" : "no timeseries.csv in " + in_dir;
  const std::vector<double> empty;
  const std::vector<double>& t = timed ? ts.Column("time_s") : empty;

  // Fig. 9a: the swing angles
  if (!timed) {
    make.Skip("swing_angles.png", no_ts);
  } else if (const std::string m = Missing(ts, {"alpha_rad", "beta_rad"}); !m.empty()) {
    make.Skip("swing_angles.png", "no " + m + " in timeseries.csv");
  } else {
    Figure f{"Swing angles of the load (paper Fig. 9a)", "time (s)", {}};
    f.panels.push_back({"swing angle (deg)",
                        {{"α, inner (about y)", t, Scaled(ts.Column("alpha_rad"), kRadToDeg)},
                         {"β, outer (about x)", t, Scaled(ts.Column("beta_rad"), kRadToDeg)}}});
    if (!make.Draw("swing_angles.png", f)) return false;
  }

  // Figs. 9b, 9c for this run: the winch's pay-out and the compensation error
  {
    Figure f{"Compensation displacement and error (paper Figs. 9b, 9c)", "time (s)", {}};
    if (timed && (ts.Has("winch_length_m") || ts.Has("load_z_m"))) {
      const bool winch = ts.Has("winch_length_m");
      Panel p{winch ? "winch pay-out (m)" : "load height change (m)", {}};
      p.series.push_back({winch ? "compensation displacement (winch length - first)" : "load z - first", t,
                          FromFirst(ts.Column(winch ? "winch_length_m" : "load_z_m"))});
      if (ts.Has("boom_tip_heave_m"))
        p.series.push_back({"boom tip heave (to compensate)", t, ts.Column("boom_tip_heave_m"), kReferenceStyle});
      f.panels.push_back(p);
    }
    if (timed && ts.Has("load_error_m"))
      f.panels.push_back({"compensation error d (m)", {{"load error d", t, ts.Column("load_error_m")}}});
    if (f.panels.empty())
      make.Skip("compensation.png", timed ? "no winch_length_m, load_z_m or load_error_m in timeseries.csv" : no_ts);
    else if (!make.Draw("compensation.png", f))
      return false;
  }

  // Fig. 12: the speed command W and its increment dW against their limits
  if (!timed) {
    make.Skip("drive_limits.png", no_ts);
  } else if (const std::string m = Missing(ts, {"speed_command_mps", "speed_increment_mps"}); !m.empty()) {
    make.Skip("drive_limits.png", "no " + m + " in timeseries.csv (a passive run)");
  } else {
    double w_limit = 0, dw_limit = 0;
    const bool limits = DriveLimits(dir / "summary.json", &w_limit, &dw_limit);
    Figure f{std::string("Winch speed command and increment against their limits (paper Fig. 12)") +
                 (limits ? "" : " - no limits in summary.json"),
             "time (s)",
             {}};
    Panel w{"W, rope speed (m/s)", {{"W", t, ts.Column("speed_command_mps")}}};
    Panel dw{"dW (m/s per control period)", {{"dW", t, ts.Column("speed_increment_mps")}}};
    if (limits) {
      char label[64];
      std::snprintf(label, sizeof label, "limit ±%.3g m/s", w_limit);
      w.series.push_back(Level(t, w_limit, label, kLimitStyle));
      w.series.push_back(Level(t, -w_limit, "", kLimitStyle));
      std::snprintf(label, sizeof label, "limit ±%.3g m/s", dw_limit);
      dw.series.push_back(Level(t, dw_limit, label, kLimitStyle));
      dw.series.push_back(Level(t, -dw_limit, "", kLimitStyle));
    }
    f.panels = {w, dw};
    if (!make.Draw("drive_limits.png", f)) return false;
  }

  // the heave of hull, boom tip and load
  if (!timed) {
    make.Skip("heave.png", no_ts);
  } else {
    Panel p{"heave (m)", {}};
    const std::pair<const char*, const char*> columns[] = {
        {"hull_heave_m", "hull"}, {"boom_tip_heave_m", "boom tip"}, {"load_heave_m", "load"}};
    for (const auto& [column, title] : columns)
      if (ts.Has(column)) p.series.push_back({title, t, ts.Column(column)});
    if (p.series.empty())
      make.Skip("heave.png", "no hull_heave_m, boom_tip_heave_m or load_heave_m in timeseries.csv");
    else if (!make.Draw("heave.png", Figure{"Heave of hull, boom tip and load", "time (s)", {p}}))
      return false;
  }

  // the rope tension against the static weight and the slack threshold (summary.json `lift`)
  if (!timed) {
    make.Skip("tension.png", no_ts);
  } else if (!ts.Has("rope_tension_N")) {
    make.Skip("tension.png", "no rope_tension_N in timeseries.csv");
  } else {
    Panel p{"rope tension (kN)", {{"tension T", t, Scaled(ts.Column("rope_tension_N"), 1e-3)}}};
    double static_N = 0, slack_N = 0;
    if (LiftLevels(dir / "summary.json", &static_N, &slack_N)) {
      p.series.push_back(Level(t, 1e-3 * static_N, "static weight m g", kReferenceStyle));
      p.series.push_back(Level(t, 1e-3 * slack_N, "slack threshold", kLimitStyle));
    }
    if (!make.Draw("tension.png", Figure{"Rope tension", "time (s)", {p}})) return false;
  }

  // the engine's pendulum against the analytic one (heavesim pendulum)
  if (!fs::exists(dir / "pendulum.csv")) {
    make.Skip("pendulum.png", "no pendulum.csv in " + in_dir);
  } else {
    CsvTable pd;
    if (!ReadCsv((dir / "pendulum.csv").string(), &pd, &result->error)) return false;
    const std::vector<std::string> need = {"time_s", "alpha_engine_rad", "alpha_analytic_rad", "beta_engine_rad",
                                           "beta_analytic_rad"};
    if (const std::string m = Missing(pd, need); !m.empty()) {
      make.Skip("pendulum.png", "no " + m + " in pendulum.csv");
    } else {
      const auto& pt = pd.Column("time_s");
      Figure f{"Swing angles: Bullet engine against the analytic pendulum", "time (s)", {}};
      f.panels.push_back({"α (deg)",
                          {{"engine", pt, Scaled(pd.Column("alpha_engine_rad"), kRadToDeg)},
                           {"analytic", pt, Scaled(pd.Column("alpha_analytic_rad"), kRadToDeg), "dt 2 lw 2"}}});
      f.panels.push_back({"β (deg)",
                          {{"engine", pt, Scaled(pd.Column("beta_engine_rad"), kRadToDeg)},
                           {"analytic", pt, Scaled(pd.Column("beta_analytic_rad"), kRadToDeg), "dt 2 lw 2"}}});
      if (!make.Draw("pendulum.png", f)) return false;
    }
  }
  return true;
}

}  // namespace heavesim::plot
