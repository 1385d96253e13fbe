// `heavesim campaign` as a user runs it: its cases are the single runs, a killed
// campaign resumes with every case counted once, and the exit codes say what happened.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "cli_util.h"

extern char** environ;

namespace heavesim::testing {
namespace {

nlohmann::json Json(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

fs::path WriteCampaign(const fs::path& dir, const std::string& body) {
  const fs::path path = dir / "campaign.yaml";
  std::ofstream(path) << "base: " << Scenario("scenarios/paper/case1.yaml") << "\n" << body;
  return path;
}

std::vector<std::vector<std::string>> Rows(const fs::path& csv) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(ReadFile(csv));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(CampaignCommand, ItsCasesAreTheSingleRuns) {
  const fs::path dir = TempDir("campaign_cases");
  const fs::path file = WriteCampaign(dir,
                                      "set: {duration_s: 6}\n"
                                      "axes:\n"
                                      "  control.controller: [none, mptp]\n"
                                      "  sea.period_s: [7, 9]\n"
                                      "criteria: {daf_max: 1.2}\n");
  const CommandResult c = Heavesim("campaign " + file.string() + " --out " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto rows = Rows(dir / "out" / "cells.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + 2 x 2
  const auto& h = rows[0];
  int k = 0;
  for (const char* controller : {"none", "mptp"})
    for (const char* period : {"7", "9"}) {
      const auto& row = rows[++k];
      EXPECT_EQ(row[Column(h, "control.controller")], controller);
      EXPECT_EQ(row[Column(h, "sea.period_s")], period);
      const fs::path single = dir / ("single_" + std::to_string(k));
      const CommandResult r = Heavesim("run " + Scenario("scenarios/paper/case1.yaml") +
                                       " --set duration_s=6 --set control.controller=" + controller +
                                       " --set sea.period_s=" + period + " --out " + single.string());
      ASSERT_EQ(r.exit_code, 0) << r.output;
      nlohmann::json a = Json(single / "summary.json");
      nlohmann::json b = Json(dir / "out" / "cases" / row[0] / "summary.json");
      a.erase("timing");
      b.erase("timing");
      EXPECT_EQ(a, b) << "case " << row[0];
      // the row's DAF is the run's peak tension over m g of the default 1 t payload
      // (written shortest-exact: the same double)
      EXPECT_EQ(std::stod(row[Column(h, "daf")]), a["rope_tension_N"]["max"].get<double>() / (1000.0 * 9.81));
      EXPECT_EQ(row[Column(h, "status")], "ok");
    }
  // nothing it did not ask for: the cases keep no time series
  EXPECT_FALSE(fs::exists(dir / "out" / "cases" / rows[1][0] / "timeseries.csv"));
}

pid_t StartInOwnGroup(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, args[0].c_str(), &actions, &attr, argv.data(), environ), 0);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int FinishedCases(const fs::path& out) {
  int n = 0;
  if (!fs::exists(out / "cases")) return 0;
  for (const auto& e : fs::directory_iterator(out / "cases")) n += fs::exists(e.path() / "metrics.json");
  return n;
}

TEST(CampaignCommand, AKilledCampaignResumesWithEveryCaseCountedOnce) {
  const fs::path dir = TempDir("campaign_kill");
  // cases of about half a second each, one at a time: the kill lands mid-case
  const fs::path file = WriteCampaign(dir,
                                      "set: {duration_s: 25, control.controller: mptp}\n"
                                      "axes:\n  sea.period_s: [6, 7, 8, 9, 10]\n"
                                      "criteria: {daf_max: 1.2}\n");
  const fs::path out = dir / "out";
  const pid_t pid = StartInOwnGroup({HEAVESIM_BINARY, "campaign", file.string(), "--out", out.string(), "--jobs", "1"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (FinishedCases(out) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(FinishedCases(out), 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // into the third case
  kill(-pid, SIGKILL);  // the campaign and the case it is running
  int status = 0;
  waitpid(pid, &status, 0);
  const int finished_before = FinishedCases(out);
  ASSERT_LT(finished_before, 5) << "the campaign ended before it was killed";
  EXPECT_FALSE(fs::exists(out / "cells.csv"));
  // the finished cases keep their results: the rerun must not run them again
  std::map<std::string, fs::file_time_type> stamps;
  for (const auto& e : fs::directory_iterator(out / "cases"))
    if (fs::exists(e.path() / "metrics.json")) stamps[e.path().filename()] = fs::last_write_time(e.path() / "metrics.json");
  const CommandResult again = Heavesim("campaign " + file.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (const auto& [id, stamp] : stamps) EXPECT_EQ(fs::last_write_time(out / "cases" / id / "metrics.json"), stamp) << id;
  const auto rows = Rows(out / "cells.csv");
  ASSERT_EQ(rows.size(), 6u);
  std::set<std::string> ids;
  for (std::size_t i = 1; i < rows.size(); ++i) ids.insert(rows[i][0]);
  EXPECT_EQ(ids.size(), 5u);
  EXPECT_EQ(FinishedCases(out), 5);
  // the same tables as a campaign never interrupted
  const CommandResult fresh = Heavesim("campaign " + file.string() + " --out " + (dir / "fresh").string());
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_EQ(ReadFile(out / "cells.csv"), ReadFile(dir / "fresh" / "cells.csv"));
}

TEST(CampaignCommand, ACaseThatBlowsUpIsAFailedCaseNotAFailedCampaign) {
  const fs::path dir = TempDir("campaign_fault");
  // a fault limit of 1.01 m g: the first wave's tension stops that run
  const fs::path file = WriteCampaign(dir,
                                      "set: {duration_s: 6, control.controller: none}\n"
                                      "axes:\n  physics.max_tension_factor: [1.01, 50]\n");
  const CommandResult c = Heavesim("campaign " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 3) << c.output;
  const nlohmann::json s = Json(dir / "out" / "summary.json");
  ASSERT_EQ(s["failed_cases"].size(), 1u);
  EXPECT_EQ(s["failed_cases"][0]["status"], "failed");
  EXPECT_NE(s["failed_cases"][0]["overrides"].dump().find("physics.max_tension_factor=1.01"), std::string::npos);
  EXPECT_EQ(s["cases"]["ran"], 1);
  const auto rows = Rows(dir / "out" / "cells.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][Column(rows[0], "status")], "failed");
  EXPECT_EQ(rows[2][Column(rows[0], "status")], "ok");
}

TEST(CampaignCommand, ARopeThatPartsIsAFailingCaseOfACampaignThatRan) {
  const fs::path dir = TempDir("campaign_parted");
  // 1 t on 9.81 kN of the 16 mm wire: a breaking load of 1.0e4 N parts at the first waves,
  // 0 checks nothing
  const fs::path file = WriteCampaign(dir,
                                      "set: {duration_s: 6, control.controller: none, rope.axial_stiffness_N: 1.2e7}\n"
                                      "axes:\n  rope.mbl_N: [1.0e4, 0]\n"
                                      "criteria: {daf_max: 1.3}\n");
  const CommandResult c = Heavesim("campaign " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 0) << c.output;  // a physical outcome, not a failed run
  const nlohmann::json s = Json(dir / "out" / "summary.json");
  EXPECT_EQ(s["failed_cases"].size(), 0u);
  ASSERT_EQ(s["rope_parted_cases"].size(), 1u);
  EXPECT_NE(s["rope_parted_cases"][0]["reason"].get<std::string>().find("rope parted"), std::string::npos);
  EXPECT_EQ(s["cases"]["ran"], 2);
  EXPECT_EQ(s["cases"]["rope_parted"], 1);
  const auto rows = Rows(dir / "out" / "cells.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][Column(rows[0], "status")], "rope_parted");
  EXPECT_EQ(rows[1][Column(rows[0], "pass")], "no");
  EXPECT_EQ(rows[1][Column(rows[0], "governing")], "rope_parted");
  EXPECT_EQ(rows[2][Column(rows[0], "status")], "ok");
}

TEST(CampaignCommand, ABadCampaignExitsTwoAndWritesNothing) {
  const fs::path dir = TempDir("campaign_bad");
  const fs::path file = WriteCampaign(dir, "axes:\n  sea.period_s: [7, -9]\n");
  const CommandResult c = Heavesim("campaign " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.output.find("campaign.yaml:3:21: sea.period_s: must be > 0, got -9"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace heavesim::testing
