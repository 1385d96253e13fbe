// Every shipped scenario with every built-in controller, as a user would try them: 20 s
// each (HEAVESIM_MATRIX_DURATION_S sets another: the sanitizer build, five times slower,
// runs 5 s of each), and the run must complete (exit 0, status ok) without breaking Formula (37)'s
// limits as the host measures them on the rope paid out. A scenario added under
// scenarios/ is picked up by itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace {

using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::TempDir;
namespace fs = std::filesystem;

std::vector<fs::path> ShippedScenarios() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(HEAVESIM_SOURCE_DIR) / "scenarios"))
    // a campaign file (*.campaign.yaml) is not a scenario: tests/campaign plans it
    if (e.is_regular_file() && e.path().extension() == ".yaml" && e.path().filename() != "common.yaml" &&
        e.path().stem().extension() != ".campaign")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string MatrixDuration() {
  const char* env = std::getenv("HEAVESIM_MATRIX_DURATION_S");
  return env && *env ? env : "20";
}

// one test per controller, so that ctest runs them side by side
class ControllerMatrixTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ControllerMatrixTest, EveryShippedScenarioRunsWithTheController) {
  const std::string controller = GetParam();
  const auto scenarios = ShippedScenarios();
  // the 8 paper cases, read strictly and faithfully, default, mesh, irregular, the campaign's base
  ASSERT_GE(scenarios.size(), 20u);
  const fs::path dir = TempDir("matrix_" + controller);
  for (const auto& scenario : scenarios) {
    const std::string name =
        scenario.parent_path().filename().string() + "_" + scenario.stem().string() + "_" + controller;
    const fs::path out = dir / name;
    const auto r = Heavesim("run " + scenario.string() + " --set control.controller=" + controller +
                            " --set duration_s=" + MatrixDuration() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    if (r.exit_code != 0) continue;
    const auto j = nlohmann::json::parse(ReadFile(out / "summary.json"));
    EXPECT_EQ(j["status"], "ok") << name;
    EXPECT_EQ(j["compensation"]["controller"], controller) << name;
    // what each controller promises: the drive's caps always; Formula (37)'s limits on W,
    // or on W~ where only the predictive controllers bound it (PI and ADRC have no W_r)
    const auto& limits = j["compensation"]["limits"];
    EXPECT_EQ(limits["W_cap_violations"].get<long>(), 0) << name << ": peak " << limits["speed_peak_mps"];
    EXPECT_EQ(limits["dW_cap_violations"].get<long>(), 0) << name << ": peak " << limits["increment_peak_mps"];
    const bool bounds_deviation = controller == "mptp" || controller == "pso-mptp" || controller == "mpc";
    // A slack rope unloads the drum, and the speed loop then overshoots the command it was
    // given (ADRC's steps of ~g in a period slacken the rope in the irregular sea of
    // campaigns/lift25): there the promise is the command's (W_reported_violations)
    const bool slack = j["rope"]["slack_events"].get<long>() > 0;
    if (limits["on"] == "absolute" || bounds_deviation) {
      if (!slack) {
        EXPECT_EQ(limits["W_violations"].get<long>(), 0) << name << ": peak " << limits["W_peak_mps"];
        EXPECT_EQ(limits["dW_violations"].get<long>(), 0) << name << ": peak " << limits["dW_peak_mps"];
      }
      const auto& drive = j["compensation"]["drive"];
      if (limits["on"] == "absolute" && drive.contains("W_reported_violations")) {
        EXPECT_EQ(drive["W_reported_violations"].get<long>(), 0) << name;
      }
      if (limits["on"] == "absolute" && drive.contains("dW_reported_violations")) {
        EXPECT_EQ(drive["dW_reported_violations"].get<long>(), 0) << name;
      }
    }
    fs::remove_all(out);
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, ControllerMatrixTest, ::testing::Values("pi", "adrc", "mptp", "pso-mptp", "mpc"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
