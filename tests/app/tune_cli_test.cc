// `heavesim tune` as a user runs it: the same fragment whatever --jobs, gains that beat a
// deliberately bad PI on the training seeds when the fragment is run, and exit 2 with a
// message for a bad controller, seed range or output path.
// Oracle: the runs of the fragment and of the bad gains themselves, by `heavesim run`.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace {

using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
namespace fs = std::filesystem;

// 1 s of the irregular sea (the seed draws its phases) under a PI far too soft to follow it
fs::path WriteBadPi(const fs::path& dir) {
  const fs::path p = dir / "bad_pi.yaml";
  std::ofstream(p) << "extends: " << Scenario("scenarios/irregular/jonswap_hs2.yaml") << R"(
duration_s: 1
control:
  controller: pi
  pi: {kp_1ps: 0.5, ki_1ps2: 0.2}
)";
  return p;
}

double RunCe(const fs::path& scenario, int seed, const fs::path& out) {
  const auto r = Heavesim("run " + scenario.string() + " --set seed=" + std::to_string(seed) + " --out " +
                          out.string() + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["compensation"]["limits"]["W_violations"], 0);
  EXPECT_EQ(s["compensation"]["limits"]["dW_violations"], 0);
  return s["compensation"]["ce_percent"].get<double>();
}

TEST(TuneCli, SameFragmentOnOneOrTwoJobsAndItBeatsTheBadPi) {
  const fs::path dir = heavesim::testing::TempDir("tune_pi");
  const fs::path bad = WriteBadPi(dir);
  const auto one = Heavesim("tune " + bad.string() + " --controller pi --seeds 1..2 --jobs 1 --out " +
                            (dir / "one.yaml").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = Heavesim("tune " + bad.string() + " --controller pi --seeds 1..2 --jobs 2 --out " +
                            (dir / "two.yaml").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string fragment = ReadFile(dir / "one.yaml");
  EXPECT_EQ(fragment, ReadFile(dir / "two.yaml"));

  // the fragment records its seeds and rule, extends the tuned file and sets the gains
  EXPECT_NE(fragment.find("# training seeds: 1..2"), std::string::npos) << fragment;
  EXPECT_NE(fragment.find("0 W and 0 dW violations"), std::string::npos) << fragment;
  EXPECT_NE(fragment.find("\nextends: bad_pi.yaml\n"), std::string::npos) << fragment;
  std::smatch kp;
  ASSERT_TRUE(std::regex_search(fragment, kp, std::regex("\n    kp_1ps: ([0-9.e+-]+)\n"))) << fragment;
  EXPECT_NE(std::stod(kp[1].str()), 0.5);

  // run as a user applies it, the fragment beats the bad gains on each training seed
  double tuned_sum = 0, bad_sum = 0;
  for (int seed = 1; seed <= 2; ++seed) {
    const double tuned = RunCe(dir / "one.yaml", seed, dir / ("tuned" + std::to_string(seed)));
    const double worse = RunCe(bad, seed, dir / ("bad" + std::to_string(seed)));
    EXPECT_GT(tuned, worse + 10.0) << "seed " << seed;
    tuned_sum += tuned;
    bad_sum += worse;
  }
  // the fragment's own account of its choice is the mean of those runs
  std::smatch chosen;
  ASSERT_TRUE(std::regex_search(fragment, chosen, std::regex("mean CE ([0-9.]+) %"))) << fragment;
  EXPECT_NEAR(std::stod(chosen[1].str()), tuned_sum / 2, 1e-4);
  EXPECT_GT(tuned_sum, bad_sum);
}

TEST(TuneCli, WithoutOutTheFragmentGoesToStandardOutput) {
  const fs::path dir = heavesim::testing::TempDir("tune_stdout");
  const fs::path bad = WriteBadPi(dir);
  const auto r = Heavesim("tune " + bad.string() + " --controller mptp --seeds 1 --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("# training seeds: 1..1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\ncontrol:\n  controller: mptp\n  mptp:\n    r_weight: "), std::string::npos) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // bad_pi.yaml alone
}

TEST(TuneCli, BadArgumentsAreExitTwoWithAMessage) {
  const fs::path dir = heavesim::testing::TempDir("tune_bad");
  const fs::path bad = WriteBadPi(dir);
  const struct {
    std::string args, message;
  } kCases[] = {
      {"--controller pid", "--controller: unknown controller 'pid'"},
      {"--controller pi --seeds 5..2", "--seeds: the range 5..2 is empty"},
      {"--controller pi --seeds 0", "--seeds: expected a count N >= 1"},
      {"--controller pi --seeds a..b", "--seeds: expected a range a..b"},
      {"--controller pi --out " + dir.string(), "--out: "},
      {"--controller pi --set rope.length_m=-5", "rope.length_m"},
  };
  for (const auto& c : kCases) {
    const auto r = Heavesim("tune " + bad.string() + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
  }
  // nothing written for a refused request
  EXPECT_FALSE(fs::exists(dir / "fragment.yaml"));
  const auto none = Heavesim("tune " + bad.string() + " --controller pid --out " + (dir / "fragment.yaml").string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "fragment.yaml"));
}

}  // namespace
