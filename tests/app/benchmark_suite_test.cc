// The irregular-sea benchmark suite (scenarios/benchmark/README.md): its cases cover the axes
// issue 31 names (JONSWAP, Hs 1-3 m, Tp 6-12 s, two headings, with and without spreading, the
// MRU, delays 0, 20 and 50 ms, the default barge), its tuned fragments load and were tuned on
// seeds the table does not evaluate on, and every built-in controller at its tuned gains runs
// a short seed of the hardest case to its end. The controller matrix
// (tests/app/controller_matrix_test.cc) runs every case full length at the shipped gains.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "scenario/scenario_loader.h"

namespace {

using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
using heavesim::testing::TempDir;
namespace fs = std::filesystem;

const fs::path kSuite = fs::path(HEAVESIM_SOURCE_DIR) / "scenarios" / "benchmark";

// the cases the table runs: scripts/benchmark_table.sh takes *_d*.yaml
std::vector<fs::path> Cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kSuite))
    if (e.is_regular_file() && e.path().extension() == ".yaml" &&
        e.path().filename().string().find("_d") != std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// "--set a=b" words of a tuned fragment's "# use:" line
std::vector<std::string> UseSets(const fs::path& fragment) {
  std::vector<std::string> sets;
  std::istringstream in(ReadFile(fragment));
  std::string line;
  const std::regex set_word("--set ([^ ]+)");
  while (std::getline(in, line)) {
    if (line.rfind("# use:", 0) != 0) continue;
    for (std::sregex_iterator it(line.begin(), line.end(), set_word), end; it != end; ++it)
      sets.push_back((*it)[1].str());
  }
  return sets;
}

TEST(BenchmarkSuite, EveryFileLoads) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kSuite)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    ++files;
    const heavesim::ScenarioLoad load = heavesim::LoadScenario(e.path().string());
    EXPECT_TRUE(load.ok()) << e.path() << ": " << (load.errors.empty() ? "" : load.errors.front().Format());
  }
  EXPECT_GE(files, 13);  // common.yaml and the 12 cases, then the fragments
}

TEST(BenchmarkSuite, CasesCoverTheIssuesAxes) {
  std::set<double> headings, delays;
  std::set<bool> spreading;
  double hs_min = 1e9, hs_max = 0, tp_min = 1e9, tp_max = 0;
  // each sea state at each delay: the delays of a sea state, by (Hs, Tp, heading, spreading)
  std::map<std::string, std::set<double>> delays_of_sea;
  const std::vector<fs::path> cases = Cases();
  ASSERT_GE(cases.size(), 12u);
  for (const fs::path& c : cases) {
    const heavesim::ScenarioLoad load = heavesim::LoadScenario(c.string());
    ASSERT_TRUE(load.ok()) << c;
    const heavesim::Scenario& s = *load.scenario;
    EXPECT_EQ(s.sea.model, heavesim::SeaModel::kJonswap) << c;
    EXPECT_EQ(s.sensors.heave_model, heavesim::HeaveModel::kMru) << c;
    EXPECT_TRUE(s.hull.mesh_path.empty()) << c << ": the default barge is a box";
    EXPECT_NE(s.predict.kind, heavesim::PredictorKind::kOracle) << c << ": causal predictor";
    hs_min = std::min(hs_min, s.sea.hs_m), hs_max = std::max(hs_max, s.sea.hs_m);
    tp_min = std::min(tp_min, s.sea.tp_s), tp_max = std::max(tp_max, s.sea.tp_s);
    headings.insert(s.sea.heading_deg);
    spreading.insert(s.sea.spreading_s > 0);
    delays.insert(s.sensors.delay_s);
    std::ostringstream sea;
    sea << s.sea.hs_m << "/" << s.sea.tp_s << "/" << s.sea.heading_deg << "/" << s.sea.spreading_s;
    delays_of_sea[sea.str()].insert(s.sensors.delay_s);
  }
  EXPECT_EQ(hs_min, 1.0);
  EXPECT_EQ(hs_max, 3.0);
  EXPECT_EQ(tp_min, 6.0);
  EXPECT_EQ(tp_max, 12.0);
  EXPECT_GE(headings.size(), 2u);
  EXPECT_EQ(spreading.size(), 2u) << "with and without spreading";
  EXPECT_EQ(delays, (std::set<double>{0.0, 0.02, 0.05}));
  for (const auto& [sea, d] : delays_of_sea) EXPECT_EQ(d.size(), 3u) << sea << ": every delay";
}

TEST(BenchmarkSuite, FragmentsAreTunedOnSeedsTheTableDoesNotEvaluate) {
  // the table's seeds (scripts/benchmark_table.sh's default)
  const std::string script = ReadFile(fs::path(HEAVESIM_SOURCE_DIR) / "scripts" / "benchmark_table.sh");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(script, m, std::regex("\nseeds=([0-9]+)\\.\\.([0-9]+)\n")));
  const int eval_first = std::stoi(m[1].str()), eval_last = std::stoi(m[2].str());
  EXPECT_GE(eval_last - eval_first + 1, 10) << "at least 10 held-out seeds";
  for (const char* c : {"pi", "adrc", "mptp", "mpc"}) {
    const fs::path fragment = kSuite / "tuned" / (std::string(c) + ".yaml");
    const std::string text = ReadFile(fragment);
    ASSERT_FALSE(text.empty()) << fragment;
    EXPECT_FALSE(UseSets(fragment).empty()) << fragment << ": a '# use:' line";
    std::smatch t;
    ASSERT_TRUE(std::regex_search(text, t, std::regex("training seeds:? ([0-9]+)\\.\\.([0-9]+)"))) << fragment;
    const int train_first = std::stoi(t[1].str()), train_last = std::stoi(t[2].str());
    EXPECT_TRUE(train_last < eval_first || train_first > eval_last)
        << fragment << ": trained on " << train_first << ".." << train_last;
  }
}

TEST(BenchmarkSuite, EveryControllerAtItsTunedGainsRunsAShortSeedToItsEnd) {
  // sea state C at 50 ms: the largest heave and the longest delay
  const std::string scenario = Scenario("scenarios/benchmark/hs3_tp10_h45_spread_d50.yaml");
  std::string sets = " --set duration_s=15";
  for (const char* c : {"pi", "adrc", "mptp", "mpc"})
    for (const std::string& s : UseSets(kSuite / "tuned" / (std::string(c) + ".yaml"))) sets += " --set " + s;
  const fs::path dir = TempDir("benchmark_suite_short");
  const auto r = Heavesim("compare " + scenario + " --controllers pi,adrc,mptp,pso-mptp,mpc --seeds 1 --jobs 2" +
                          sets + " --out " + (dir / "cmp").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto table = nlohmann::json::parse(ReadFile(dir / "cmp" / "table.json"));
  ASSERT_EQ(table.size(), 5u);
  for (const auto& cell : table) {
    const std::string name = cell["controller"].get<std::string>();
    EXPECT_EQ(cell["status"], "ok") << name;
    EXPECT_EQ(cell["n_ok"], 1) << name;
    EXPECT_EQ(cell["W_violations"], 0) << name;
    EXPECT_EQ(cell["dW_violations"], 0) << name;
    const auto& row = cell["per_seed"][0];
    EXPECT_GT(row["ce_percent"].get<double>(), 0.0) << name << ": it compensates";
  }
  // the passive run, no drive
  const auto passive = Heavesim("run " + scenario + " --set duration_s=15 --set control.controller=none --out " +
                                (dir / "none").string());
  ASSERT_EQ(passive.exit_code, 0) << passive.output;
  const auto summary = nlohmann::json::parse(ReadFile(dir / "none" / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  fs::remove_all(dir);
}

}  // namespace
