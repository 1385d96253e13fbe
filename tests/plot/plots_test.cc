// MakePlots on small synthetic run and compare directories written here; each PNG is
// checked for its signature, IHDR size, a complete chunk list and non-trivial content
// (a 1200x700 gnuplot frame with axes and no curves is ~10 KB; real figures are 30+ KB).
#include "plot/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plot/csv_table.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_plot_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// 6 s at 50 Hz of the columns `heavesim run` writes that the plots read
std::string Timeseries(double gain, bool full) {
  std::ostringstream s;
  s << "time_s,alpha_rad,beta_rad";
  if (full)
    s << ",winch_length_m,load_z_m,load_error_m,speed_command_mps,speed_increment_mps,hull_heave_m,"
         "boom_tip_heave_m,load_heave_m,rope_tension_N";
  s << "\n";
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 50.0, w = 2 * M_PI / 8.0;
    s << t << "," << 0.1 * std::sin(w * t) << "," << 0.05 * std::cos(1.3 * w * t);
    if (full)
      s << "," << 25 + gain * std::sin(w * t) << "," << 7 + 0.1 * std::sin(w * t) << ","
        << 0.05 * gain * std::cos(w * t) << "," << gain * w * std::cos(w * t) << "," << 0.02 * std::sin(3 * w * t)
        << "," << std::sin(w * t) << "," << 1.2 * std::sin(w * t + 0.3) << "," << 0.1 * std::sin(w * t) << ","
        << 9810.0 * (1.0 + 0.2 * std::sin(w * t));
    s << "\n";
  }
  return s.str();
}

std::string Pendulum() {
  std::ostringstream s;
  s << "time_s,alpha_engine_rad,alpha_analytic_rad,beta_engine_rad,beta_analytic_rad\n";
  for (int k = 0; k <= 300; ++k) {
    const double t = k / 50.0, w = std::sqrt(9.81 / 25.0);
    s << t << "," << 0.1 * std::cos(w * t) << "," << 0.1 * std::cos(w * t + 0.01) << "," << 0.05 * std::sin(w * t)
      << "," << 0.05 * std::sin(w * t + 0.01) << "\n";
  }
  return s.str();
}

uint32_t BigEndian(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// signature, IHDR of the expected size, chunks up to IEND, and more than a blank frame's bytes
void ExpectValidPng(const std::string& path, uint32_t width, uint32_t height) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 15000u) << path;
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  ASSERT_TRUE(std::equal(signature, signature + 8, b)) << path;
  ASSERT_EQ(bytes.substr(12, 4), "IHDR") << path;
  EXPECT_EQ(BigEndian(b + 16), width) << path;
  EXPECT_EQ(BigEndian(b + 20), height) << path;
  std::size_t at = 8, idat_bytes = 0;
  std::string last;
  while (at + 12 <= bytes.size()) {
    const uint32_t length = BigEndian(b + at);
    last = bytes.substr(at + 4, 4);
    if (last == "IDAT") idat_bytes += length;
    at += 12 + length;
  }
  EXPECT_EQ(last, "IEND") << path;
  EXPECT_GT(idat_bytes, 10000u) << path;
}

TEST(Plots, RunDirectoryGivesEveryFigure) {
  const fs::path run = FreshDir("run");
  Write(run / "timeseries.csv", Timeseries(1.0, true));
  Write(run / "pendulum.csv", Pendulum());
  Write(run / "summary.json", R"({"compensation": {"limits": {"W_limit_mps": 1.0, "dW_limit_mps": 0.5}},
                                  "lift": {"static_tension_N": 9810.0, "slack_threshold_N": 981.0}})");
  const fs::path out = run / "plots";
  const PlotResult r = MakePlots(run.string(), out.string());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.skipped.empty()) << r.skipped.front();
  const std::vector<std::string> expected = {"swing_angles.png", "compensation.png", "drive_limits.png", "heave.png",
                                             "tension.png", "pendulum.png"};
  ASSERT_EQ(r.written.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(fs::path(r.written[i]).filename(), expected[i]);
    ExpectValidPng(r.written[i], 1200, 700);
  }
}

TEST(Plots, MissingColumnsSkipFiguresAndSayWhich) {
  const fs::path run = FreshDir("partial");
  Write(run / "timeseries.csv", Timeseries(1.0, false));  // time and swing angles only
  std::vector<std::string> written;
  std::string error;
  ASSERT_EQ(MakePlots(run.string(), (run / "plots").string(), &written, &error), 0) << error;
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(fs::path(written[0]).filename(), "swing_angles.png");
  const PlotResult r = MakePlots(run.string(), (run / "plots").string());
  ASSERT_EQ(r.skipped.size(), 5u);
  EXPECT_NE(r.skipped[1].find("speed_command_mps"), std::string::npos) << r.skipped[1];
  EXPECT_NE(r.skipped[3].find("rope_tension_N"), std::string::npos) << r.skipped[3];
  EXPECT_NE(r.skipped[4].find("pendulum.csv"), std::string::npos) << r.skipped[4];
}

TEST(Plots, CompareDirectoryGivesEachControllerOnOneCase) {
  const fs::path cmp = FreshDir("compare");
  Write(cmp / "case1" / "pi" / "timeseries.csv", Timeseries(1.0, true));
  Write(cmp / "case1" / "mptp" / "timeseries.csv", Timeseries(0.9, true));
  Write(cmp / "table.json", R"([
    {"scenario": "case1", "controller": "pi", "status": "ok", "ce_percent": 93.1, "paper_ce_percent": 95.7},
    {"scenario": "case1", "controller": "mptp", "status": "ok", "ce_percent": 97.9, "paper_ce_percent": 99.3}])");
  const PlotResult r = MakePlots(cmp.string(), (cmp / "plots").string());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.written.size(), 3u);
  EXPECT_EQ(fs::path(r.written[0]).filename(), "case1_displacement.png");
  EXPECT_EQ(fs::path(r.written[1]).filename(), "case1_error.png");
  EXPECT_EQ(fs::path(r.written[2]).filename(), "ce.png");
  for (const auto& png : r.written) ExpectValidPng(png, 1200, 700);
}

TEST(Plots, ACompareRunThatDidNotFinishIsLeftOutAndSaidSo) {
  const fs::path cmp = FreshDir("compare_failed");
  Write(cmp / "case1" / "pi" / "timeseries.csv", Timeseries(1.0, true));
  Write(cmp / "case1" / "adrc" / "timeseries.csv", Timeseries(0.9, true));
  // a table of another version kept the failed run's partial CE: it is no result either
  Write(cmp / "table.json", R"json([
    {"scenario": "case1", "controller": "pi", "status": "ok", "ce_percent": 93.1},
    {"scenario": "case1", "controller": "adrc", "status": "failed", "ce_percent": 96.0, "stopped_at_s": 48.4,
     "reason": "rope tension 5.27e+05 N exceeds 4.905e+05 N at t = 48.4 s (step 48400)"}])json");
  const PlotResult r = MakePlots(cmp.string(), (cmp / "plots").string());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.written.size(), 3u);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("case1/adrc: left out, the run did not finish (failed: rope tension"),
            std::string::npos)
      << r.skipped[0];
  // a run directory with no table row and no summary.json is not known to have finished
  Write(cmp / "case2" / "pi" / "timeseries.csv", Timeseries(1.0, true));
  const PlotResult again = MakePlots(cmp.string(), (cmp / "plots").string());
  ASSERT_TRUE(again.ok) << again.error;
  EXPECT_EQ(again.written.size(), 3u);  // case1's two figures and ce.png, nothing of case2
  ASSERT_GE(again.skipped.size(), 2u);
  EXPECT_NE(again.skipped[1].find("case2/pi: left out, the run did not finish (no summary.json"), std::string::npos)
      << again.skipped[1];
}

TEST(Plots, CampaignDirectoryGivesAMapPerGroupAndTheLimits) {
  const fs::path dir = FreshDir("campaign");
  // 2 controllers x Tp 6, 8 x Hs 1, 2, 3, as `heavesim campaign` writes them (a quoted reason too)
  std::string cells = "id,origin,control.controller,sea.tp_s,sea.hs_m,hs_m,tp_s,steepness,status,pass,governing,"
                      "max_utilisation,daf,daf_utilisation,reason\n";
  int n = 0;
  for (const char* c : {"none", "mptp"})
    for (int tp : {6, 8})
      for (int hs : {1, 2, 3}) {
        const double u = hs * (c[0] == 'n' ? 0.6 : 0.4);
        const bool steep = tp == 6 && hs == 3;
        const int id = n++;
        cells += "c" + std::to_string(id) + ",grid," + c + "," + std::to_string(tp) + "," + std::to_string(hs) +
                 ",1,1,0.01," + (steep ? "too_steep,no,steepness,,,," : std::string("ok,") + (u <= 1 ? "yes" : "no") +
                                                                          ",daf," + std::to_string(u) + ",1,1,") +
                 (id == 2 ? "\"a, quoted \"\"reason\"\"\"" : "") + "\n";
      }
  Write(dir / "cells.csv", cells);
  Write(dir / "limits.csv",
        "control.controller,sea.tp_s,tp_s,limit,found,first_fail,governing,monotone,runs\n"
        "none,6,6,1.5,found,1.6,daf,yes,6\nnone,8,8,1.5,found,1.6,daf,yes,6\n"
        "mptp,6,6,2.4,found,2.5,daf,yes,6\nmptp,8,8,2.4,found,2.5,daf,yes,6\n");
  Write(dir / "summary.json", R"({"axes": ["control.controller", "sea.tp_s", "sea.hs_m"],
                                  "limit": {"hs": "sea.hs_m", "tp": "sea.tp_s"}})");
  const PlotResult r = MakePlots(dir.string(), (dir / "plots").string());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.written.size(), 3u);
  EXPECT_EQ(fs::path(r.written[0]).filename(), "operability_control.controller_none.png");
  EXPECT_EQ(fs::path(r.written[1]).filename(), "operability_control.controller_mptp.png");
  EXPECT_EQ(fs::path(r.written[2]).filename(), "limits.png");
  for (const auto& png : r.written) ExpectValidPng(png, 1200, 700);
}

TEST(Plots, ACampaignMapDrawsFailedAndPartedCasesApart) {
  // a case a fault stopped has no utilisation (hatched, no result); a parted rope is a
  // failing lift (coloured at the top of the scale, its own symbol): gnuplot takes both
  const fs::path dir = FreshDir("campaign_failed");
  std::string cells = "id,origin,sea.tp_s,sea.hs_m,hs_m,tp_s,steepness,status,pass,governing,max_utilisation,reason\n";
  int n = 0;
  for (int tp : {6, 8})
    for (int hs : {1, 2, 3}) {
      const std::string status = hs == 3 ? (tp == 6 ? "failed" : "rope_parted") : "ok";
      const std::string pass = status == "ok" ? (hs == 1 ? "yes" : "no") : "no";
      const std::string util = status == "ok" ? std::to_string(0.6 * hs) : "inf";
      cells += "c" + std::to_string(n++) + ",grid," + std::to_string(tp) + "," + std::to_string(hs) + ",1,1,0.01," +
               status + "," + pass + "," + (status == "ok" ? "daf" : status) + "," + util + ",\n";
    }
  Write(dir / "cells.csv", cells);
  Write(dir / "summary.json", R"({"axes": ["sea.tp_s", "sea.hs_m"], "limit": {"hs": "sea.hs_m", "tp": "sea.tp_s"}})");
  const PlotResult r = MakePlots(dir.string(), (dir / "plots").string());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(r.written.size(), 1u);
  EXPECT_EQ(fs::path(r.written[0]).filename(), "operability_all.png");
  ExpectValidPng(r.written[0], 1200, 700);
}

TEST(Plots, ClearErrors) {
  const fs::path empty = FreshDir("empty");
  PlotResult r = MakePlots(empty.string(), (empty / "plots").string());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("is not a run directory"), std::string::npos) << r.error;
  r = MakePlots((empty / "nope").string(), (empty / "plots").string());
  EXPECT_NE(r.error.find("is not a directory"), std::string::npos) << r.error;
  // no gnuplot: the message names PATH and the package
  const fs::path run = FreshDir("nognuplot");
  Write(run / "timeseries.csv", Timeseries(1.0, false));
  PlotOptions options;
  options.gnuplot = "heavesim-no-such-gnuplot";
  r = MakePlots(run.string(), (run / "plots").string(), options);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("not found on PATH"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("gnuplot-nox"), std::string::npos) << r.error;
}

TEST(Csv, ReadsColumnsAndReportsBadRows) {
  const fs::path dir = FreshDir("csv");
  Write(dir / "a.csv", "time_s,x_m\n0,1.5\n0.1,nan\n0.2,\n");
  CsvTable t;
  std::string error;
  ASSERT_TRUE(ReadCsv((dir / "a.csv").string(), &t, &error)) << error;
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.Column("x_m")[0], 1.5);
  EXPECT_TRUE(std::isnan(t.Column("x_m")[1]));
  EXPECT_TRUE(std::isnan(t.Column("x_m")[2]));
  EXPECT_THROW(t.Column("y_m"), std::out_of_range);
  Write(dir / "b.csv", "time_s,x_m\n0,1\n0.1\n");
  EXPECT_FALSE(ReadCsv((dir / "b.csv").string(), &t, &error));
  EXPECT_NE(error.find("b.csv:3"), std::string::npos) << error;
}

TEST(Gnuplot, QuotesAndScript) {
  EXPECT_EQ(Quote("it's"), "'it''s'");
  Figure f{"t", "time (s)", {{"angle (deg)", {{"a", {0, 1}, {2, 3}}}}}};
  const std::string s = FigureScript(f, "/tmp/x.png", PlotOptions{});
  EXPECT_NE(s.find("set output '/tmp/x.png'"), std::string::npos);
  EXPECT_NE(s.find("set ylabel 'angle (deg)'"), std::string::npos);
  EXPECT_NE(s.find("$s0 << EOD\n0 2\n1 3\nEOD"), std::string::npos) << s;
  EXPECT_NE(s.find("size 1200,700"), std::string::npos);
}

}  // namespace
}  // namespace heavesim::plot
