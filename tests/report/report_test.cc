// The report's data of a run (src/report): base64, decimation and lift events against
// values worked by hand, and a real short run written into a stand-in template, read back
// and compared with the run's own files. The page itself is tested in a browser
// (report/test/browser, ctest label `browser`).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "plot/csv_table.h"
#include "report/report.h"
#include "report/report_data.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

std::vector<float> DecodeBase64Floats(const std::string& text) {
  // the inverse of Base64Floats, written from RFC 4648's table
  auto value = [](char c) -> unsigned {
    if (c >= 'A' && c <= 'Z') return unsigned(c - 'A');
    if (c >= 'a' && c <= 'z') return unsigned(c - 'a' + 26);
    if (c >= '0' && c <= '9') return unsigned(c - '0' + 52);
    return c == '+' ? 62u : 63u;
  };
  std::vector<unsigned char> bytes;
  for (std::size_t i = 0; i + 3 < text.size(); i += 4) {
    const unsigned v = value(text[i]) << 18 | value(text[i + 1]) << 12 |
                       (text[i + 2] == '=' ? 0 : value(text[i + 2]) << 6) | (text[i + 3] == '=' ? 0 : value(text[i + 3]));
    bytes.push_back(static_cast<unsigned char>(v >> 16));
    if (text[i + 2] != '=') bytes.push_back(static_cast<unsigned char>(v >> 8 & 255));
    if (text[i + 3] != '=') bytes.push_back(static_cast<unsigned char>(v & 255));
  }
  std::vector<float> out(bytes.size() / 4);
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * 4);
  return out;
}

TEST(ReportBase64, KnownFloatsAndPadding) {
  // 1.0f is 00 00 80 3f; 3 bytes make 4 characters, the fourth float's last byte pads
  EXPECT_EQ(Base64Floats({1.0f}), "AACAPw==");
  EXPECT_EQ(Base64Floats({}), "");
  const std::vector<float> values = {0.0f, -2.5f, 3.14159265f, 1e-30f, 6.02e23f};
  EXPECT_EQ(DecodeBase64Floats(Base64Floats(values)), values);
  EXPECT_EQ(Base64Floats(values).size(), (values.size() * 4 + 2) / 3 * 4);
}

TEST(ReportDecimation, KeepsAtLeastTheRateAndTheLastRow) {
  std::vector<double> time;
  for (int i = 0; i <= 501; ++i) time.push_back(i * 0.02);  // 50 Hz, 10.02 s
  EXPECT_EQ(DecimationStride(time, 20.0), 2u);               // 25 Hz >= 20 Hz
  EXPECT_EQ(DecimationStride(time, 100.0), 1u);              // fewer rows than asked: all
  const auto rows = DecimatedRows(time.size(), 2);
  ASSERT_EQ(rows.size(), 252u);
  EXPECT_EQ(rows[1], 2u);
  EXPECT_EQ(rows.back(), 501u);                              // the end is kept
  EXPECT_EQ(DecimatedRows(1, 2), std::vector<std::size_t>{0});
}

TEST(ReportEvents, SlackThenTheSnapThatEndsIt) {
  // threshold 10 N: slack from t = 2 to 4; the snap at 4 s peaks at 50 N within 1.5 s
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> T = {20, 20, 5, 5, 20, 50, 90, 20, 4};
  const auto events = FindLiftEvents(t, T, 10.0, 1.5);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, LiftEvent::kSlack);
  EXPECT_DOUBLE_EQ(events[0].time_s, 2.0);
  EXPECT_DOUBLE_EQ(events[0].duration_s, 2.0);
  EXPECT_EQ(events[1].kind, LiftEvent::kSnap);
  EXPECT_DOUBLE_EQ(events[1].time_s, 4.0);
  EXPECT_DOUBLE_EQ(events[1].tension_N, 50.0);  // 90 N at 6 s is past the window
  EXPECT_EQ(events[2].kind, LiftEvent::kSlack);  // slack at the end: lasts to the end
  EXPECT_DOUBLE_EQ(events[2].duration_s, 0.0);
}

class ReportOfRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one folder per test program: ctest runs each test in a process of its own, two at a time
    dir_ = new fs::path(fs::temp_directory_path() / ("heavesim_report_test_" + std::to_string(getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    // a short irregular lift on an elastic rope: two sets of components (a heading change)
    const char* yaml = R"(
name: report_test
duration_s: 4
sea: {model: jonswap, hs_m: 2, tp_s: 8, components: 12, directions: 1, spreading_s: 0,
      changes: [{at_s: 2, heading_deg: 60}], change_ramp_s: 1}
rope: {length_m: 20, axial_stiffness_N: 1.2e7, mbl_N: 2e5}
)";
    ScenarioLoad load = LoadScenarioFromString(yaml, "report_test.yaml");
    for (const auto& d : load.errors) ADD_FAILURE() << d.Format();
    ASSERT_TRUE(load.ok());
    RunOptions options;
    options.out_dir = (*dir_ / "run").string();
    ASSERT_EQ(RunScenario(*load.scenario, options).exit_code, 0);
    std::ofstream(*dir_ / "template.html") << "<html><script type=\"application/json\">\"@HEAVESIM_REPORT_DATA@\"</script></html>";
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static ReportOptions Options(const std::string& out) {
    ReportOptions o;
    o.out_path = (*dir_ / out).string();
    o.template_path = (*dir_ / "template.html").string();
    return o;
  }
  static nlohmann::json ReadBack(const std::string& out) {
    std::ifstream in(*dir_ / out);
    std::stringstream text;
    text << in.rdbuf();
    const std::string html = text.str();
    const std::size_t from = html.find("\">") + 2, to = html.rfind("</script>");
    return nlohmann::json::parse(html.substr(from, to - from));
  }
  static fs::path* dir_;
};
fs::path* ReportOfRun::dir_ = nullptr;

TEST_F(ReportOfRun, EmbedsTheRunsRowsWavesAndLimits) {
  const ReportOutcome r = WriteRunReport((*dir_ / "run").string(), Options("report.html"));
  ASSERT_EQ(r.exit_code, 0) << r.message;
  EXPECT_FALSE(fs::exists(*dir_ / "report.html.partial"));
  const nlohmann::json j = ReadBack("report.html");
  EXPECT_EQ(j["scenario"]["name"], "report_test");
  EXPECT_EQ(j["status"], "ok");

  plot::CsvTable csv;
  std::string error;
  ASSERT_TRUE(plot::ReadCsv((*dir_ / "run" / "timeseries.csv").string(), &csv, &error)) << error;
  const std::size_t rows = j["rows"];
  EXPECT_EQ(j["csv_rows"], csv.rows());
  EXPECT_GE(double(j["rate_hz"]), kReportRateHz);
  EXPECT_LT(rows, csv.rows());
  // every column, at every kept row, is the CSV's value as a float
  const std::vector<float> series = DecodeBase64Floats(j["series"]);
  const std::vector<std::string> names = j["columns"];
  ASSERT_EQ(series.size(), rows * names.size());
  const std::vector<std::size_t> index = j["row_index"];
  for (std::size_t c = 0; c < names.size(); ++c)
    for (std::size_t r = 0; r < rows; ++r)
      ASSERT_EQ(series[c * rows + r], static_cast<float>(csv.Column(names[c])[index[r]])) << names[c] << " row " << r;
  EXPECT_EQ(index.back(), csv.rows() - 1);

  // two sets of 12 components; the weights fade from the first to the second over 2..3 s
  ASSERT_EQ(j["waves"]["epochs"].size(), 2u);
  EXPECT_EQ(DecodeBase64Floats(j["waves"]["epochs"][0]["components"]).size(), 12u * 5);
  const std::vector<float> w = DecodeBase64Floats(j["waves"]["weights"]);
  ASSERT_EQ(w.size(), rows * 2);
  const std::vector<double>& time = csv.Column("time_s");
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = time[index[r]];
    if (t > 0.5 && t < 1.9) {
      EXPECT_GT(w[2 * r], 0.0f) << t;  // the first sea (after its ramp-up)
    }
    if (t < 1.99) {
      EXPECT_EQ(w[2 * r + 1], 0.0f) << t;
    }
    if (t > 3.01) {
      EXPECT_EQ(w[2 * r], 0.0f) << t;
    }
  }
  // the default box hull: 12 triangles or more, 9 floats each
  EXPECT_EQ(DecodeBase64Floats(j["hull"]["vertices_m"]).size(), std::size_t(j["hull"]["triangles"]) * 9);
  EXPECT_DOUBLE_EQ(double(j["limits"]["mbl_N"]), 2e5);
  EXPECT_GT(double(j["limits"]["slack_threshold_N"]), 0.0);
}

TEST_F(ReportOfRun, NotARunDirectoryIsExitTwoAndWritesNothing) {
  fs::create_directories(*dir_ / "empty");
  const ReportOutcome r = WriteRunReport((*dir_ / "empty").string(), Options("none.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.message.find("not a run directory"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(*dir_ / "none.html"));
  EXPECT_FALSE(fs::exists(*dir_ / "none.html.partial"));
}

TEST_F(ReportOfRun, ATimeSeriesWithoutTheSceneColumnsNamesTheColumn) {
  const fs::path bad = *dir_ / "bad";
  fs::create_directories(bad);
  fs::copy_file(*dir_ / "run" / "scenario.yaml", bad / "scenario.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(*dir_ / "run" / "summary.json", bad / "summary.json", fs::copy_options::overwrite_existing);
  std::ofstream(bad / "timeseries.csv") << "time_s,hull_x_m\n0,0\n";
  const ReportOutcome r = WriteRunReport(bad.string(), Options("bad.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.message.find("no column hull_y_m"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(*dir_ / "bad.html"));
}

TEST_F(ReportOfRun, ATemplateWithoutTheDataSlotIsRefused) {
  std::ofstream(*dir_ / "plain.html") << "<html></html>";
  ReportOptions o = Options("slotless.html");
  o.template_path = (*dir_ / "plain.html").string();
  const ReportOutcome r = WriteRunReport((*dir_ / "run").string(), o);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.message.find("not a HeaveSim report template"), std::string::npos) << r.message;
  EXPECT_FALSE(fs::exists(*dir_ / "slotless.html"));
}

TEST_F(ReportOfRun, AStoppedRunCarriesItsStatusAndReason) {
  // the page shows a banner and no statistics for a run whose status is not ok
  const fs::path stopped = *dir_ / "stopped";
  fs::copy(*dir_ / "run", stopped, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ifstream in(stopped / "summary.json");
  nlohmann::json summary = nlohmann::json::parse(in);
  in.close();
  summary["status"] = "failed";
  summary["scenario"]["name"] = 42;  // a summary edited by hand: a wrong type is not a crash
  summary["reason"] = "numerical fault: NaN in the hull pose at t = 3.2 s";
  std::ofstream(stopped / "summary.json") << summary.dump();
  ASSERT_EQ(WriteRunReport(stopped.string(), Options("stopped.html")).exit_code, 0);
  const nlohmann::json j = ReadBack("stopped.html");
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["reason"], "numerical fault: NaN in the hull pose at t = 3.2 s");
  EXPECT_EQ(j["scenario"]["name"], "report_test");  // then the scenario.yaml copy's own name
  // a coarser page on request: rows at 5 Hz or more
  ReportOptions coarse = Options("coarse.html");
  coarse.rate_hz = 5.0;
  ASSERT_EQ(WriteRunReport(stopped.string(), coarse).exit_code, 0);
  const nlohmann::json c = ReadBack("coarse.html");
  EXPECT_GE(double(c["rate_hz"]), 5.0);
  EXPECT_LT(double(c["rate_hz"]), 10.0);
  EXPECT_LT(c["rows"], j["rows"]);
}

TEST_F(ReportOfRun, ACompareDirectoryGivesItsTableAndTheRunsThatAreThere) {
  // a compare directory as sim/compare.cc lays it out: DIR/<scenario>/<controller>; the
  // second row's run failed before it wrote a directory
  const fs::path compare = *dir_ / "compare";
  fs::create_directories(compare / "report_test");
  fs::copy(*dir_ / "run", compare / "report_test" / "mptp", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ofstream(compare / "table.json")
      << R"([{"scenario": "report_test", "controller": "mptp", "status": "ok", "ce_percent": 80.5},
            {"scenario": "report_test", "controller": "pi", "status": "failed", "reason": "numerical fault"}])";
  const ReportOutcome r = WriteRunReport(compare.string(), Options("compare.html"));
  ASSERT_EQ(r.exit_code, 0) << r.message;
  const nlohmann::json j = ReadBack("compare.html");
  EXPECT_EQ(j["kind"], "compare");
  ASSERT_EQ(j["table"].size(), 2u);
  EXPECT_EQ(j["table"][1]["status"], "failed");
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["controller"], "mptp");
  EXPECT_EQ(j["runs"][0]["data"]["kind"], "run");
  ASSERT_EQ(WriteRunReport((*dir_ / "run").string(), Options("alone.html")).exit_code, 0);
  EXPECT_EQ(j["runs"][0]["data"]["series"], ReadBack("alone.html")["series"]);

  std::ofstream(compare / "table.json") << R"({"not": "an array"})";
  const ReportOutcome bad = WriteRunReport(compare.string(), Options("compare_bad.html"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.message.find("table.json: not a JSON array"), std::string::npos) << bad.message;
  EXPECT_FALSE(fs::exists(*dir_ / "compare_bad.html"));
}

}  // namespace
}  // namespace heavesim
