// The scenario files shipped under scenarios/: every one validates (and so does its
// winch configuration on its own), the paper's cases say what Section 5 of the seed
// paper says, and the README documents every key.
// Oracle: the paper's text (Section 5), the drive block's Case8MotorChange, and the
// schema's own list of keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/campaign_file.h"
#include "scenario/scenario_keys.h"
#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Joined;

const std::filesystem::path kScenarios = std::filesystem::path(HEAVESIM_SOURCE_DIR) / "scenarios";

Scenario LoadShipped(const std::string& relative) {
  const ScenarioLoad load = LoadScenario((kScenarios / relative).string());
  EXPECT_TRUE(load.ok()) << Joined(load);
  return load.scenario.value_or(Scenario{});
}

TEST(ShippedScenariosTest, EveryFileUnderScenariosValidates) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    if (entry.path().stem().extension() == ".campaign") {
      // a campaign validates as a campaign (its cases: tests/campaign/campaign_file_test.cc)
      const CampaignLoad campaign = LoadCampaign(entry.path().string());
      EXPECT_TRUE(campaign.ok()) << entry.path() << "\n" << (campaign.errors.empty() ? "" : campaign.errors[0].Format());
      continue;
    }
    const ScenarioLoad load = LoadScenario(entry.path().string());
    EXPECT_TRUE(load.ok()) << entry.path() << "\n" << Joined(load);
    EXPECT_TRUE(load.errors.empty());
    if (!load.ok()) continue;
    // what the winch plugin gets stands on its own and gives the same winch
    const ScenarioLoad winch = LoadScenarioFromString(WinchConfigYaml(load), "winch-config");
    ASSERT_TRUE(winch.ok()) << entry.path() << "\n" << Joined(winch);
    EXPECT_TRUE(winch.scenario->drive == load.scenario->drive);
    EXPECT_TRUE(winch.scenario->control == load.scenario->control);
  }
  // common + 8 cases + default + JONSWAP at least
  EXPECT_GE(files, 11);
}

TEST(ShippedScenariosTest, PaperCasesShareTheSeaStateAndRope) {
  for (int n = 1; n <= 8; ++n) {
    SCOPED_TRACE("case " + std::to_string(n));
    const Scenario s = LoadShipped("paper/case" + std::to_string(n) + ".yaml");
    EXPECT_EQ(s.name, "case" + std::to_string(n));
    EXPECT_EQ(s.duration_s, 60);
    EXPECT_EQ(s.sea.model, SeaModel::kRegular);
    EXPECT_EQ(s.sea.wind_speed_mps, 8);
    // Formula (1) sets the wave, not a direct amplitude or period
    EXPECT_FALSE(s.sea.amplitude_m.has_value());
    EXPECT_FALSE(s.sea.period_s.has_value());
    EXPECT_EQ(s.sea.heading_deg, 45);
    EXPECT_EQ(s.rope.length_m, 25);
    // what the paper leaves open: a load the drive can carry, the paper's method with
    // the future reference known, and the drive's defaults (the paper's R_s, L_d, L_q)
    EXPECT_EQ(s.payload.mass_kg, 1000);
    // the 1 t steel module that sinks (scenarios/README.md, "The paper cases' load")
    EXPECT_EQ(s.payload.size_m, Vec3(1, 1, 0.5));
    EXPECT_TRUE(s.payload.hydrodynamics);
    EXPECT_GT(s.payload.mass_kg, s.sea.water_density_kgpm3 * PayloadVolume(s.payload));
    // and the faithful reading keeps the paper's gravity-only load
    const Scenario faithful = LoadShipped("paper-faithful/case" + std::to_string(n) + ".yaml");
    EXPECT_EQ(faithful.payload.size_m, Vec3(1, 1, 1));
    EXPECT_FALSE(faithful.payload.hydrodynamics);
    EXPECT_EQ(s.control.mode, WinchMode::kBuiltin);
    EXPECT_EQ(s.control.controller.kind, ControllerKind::kMptp);
    EXPECT_EQ(s.predict.kind, PredictorKind::kOracle);
    EXPECT_EQ(s.drive.motor.electrical.R_s_ohm, 4);
    EXPECT_EQ(s.drive.motor.electrical.L_d_H, 0.07e-3);
    EXPECT_EQ(s.drive.motor.electrical.L_q_H, 0.07e-3);
  }
}

TEST(ShippedScenariosTest, PaperCasesDifferAsSection5Says) {
  const double speed_mps[] = {0, 0.2, -0.2, 0, 0.2, -0.2, 0.2, 0.2};
  for (int n = 1; n <= 8; ++n) {
    const Scenario s = LoadShipped("paper/case" + std::to_string(n) + ".yaml");
    EXPECT_EQ(s.rope.speed_mps, speed_mps[n - 1]) << "case " << n;
    EXPECT_EQ(s.sea.changes.empty(), n != 7) << "case " << n;
    EXPECT_EQ(s.drive.schedule.empty(), n != 8) << "case " << n;
    // cases 4-6: an MRU's 5 cm or 5 %; the others measure without noise
    const bool noisy = n >= 4 && n <= 6;
    EXPECT_EQ(s.sensors.noise_sigma_m, noisy ? 0.05 : 0.0) << "case " << n;
    EXPECT_EQ(s.sensors.noise_fraction, noisy ? 0.05 : 0.0) << "case " << n;
    // the module goes slack in the splash zone of the lowering cases: there it hangs on the
    // 16 mm wire and its breaking load (scenarios/README.md, "A snap on the inextensible
    // rope"); the faithful reading keeps the paper's inextensible rope throughout
    const bool wire = n == 2 || n == 5 || n == 7 || n == 8;
    EXPECT_EQ(s.rope.axial_stiffness_N, wire ? 1.2e7 : 0.0) << "case " << n;
    EXPECT_EQ(s.rope.mbl_N, wire ? 1.786e5 : 0.0) << "case " << n;
    const Scenario faithful = LoadShipped("paper-faithful/case" + std::to_string(n) + ".yaml");
    EXPECT_EQ(faithful.rope.axial_stiffness_N, 0.0) << "case " << n;
    EXPECT_EQ(faithful.rope.mbl_N, 0.0) << "case " << n;
  }
  const Scenario case7 = LoadShipped("paper/case7.yaml");
  ASSERT_EQ(case7.sea.changes.size(), 1u);
  EXPECT_EQ(case7.sea.changes[0].at_s, 30);
  EXPECT_EQ(case7.sea.changes[0].heading_deg, 60);
  // Case 8: R_s 4 -> 5 ohm, L_d = L_q 0.07 -> 0.08 mH at 30 s
  DriveParams case8_drive;
  case8_drive.schedule = {Case8MotorChange()};
  EXPECT_TRUE(LoadShipped("paper/case8.yaml").drive == case8_drive);
}

TEST(ShippedScenariosTest, DefaultRunIsCase1) {
  const ScenarioLoad def = LoadScenario((kScenarios / "default.yaml").string());
  const ScenarioLoad case1 = LoadScenario((kScenarios / "paper/case1.yaml").string());
  ASSERT_TRUE(def.ok() && case1.ok()) << Joined(def) << Joined(case1);
  EXPECT_EQ(def.resolved_yaml, case1.resolved_yaml);
  EXPECT_EQ(def.scenario->content_hash, case1.scenario->content_hash);
}

TEST(ShippedScenariosTest, SetOnCase1GivesCase2) {
  const ScenarioLoad set =
      LoadScenario((kScenarios / "paper/case1.yaml").string(),
                   {"rope.speed_mps=0.2", "rope.axial_stiffness_N=1.2e7", "rope.mbl_N=1.786e5"});
  const ScenarioLoad case2 = LoadScenario((kScenarios / "paper/case2.yaml").string());
  ASSERT_TRUE(set.ok() && case2.ok()) << Joined(set) << Joined(case2);
  EXPECT_EQ(set.scenario->content_hash, case2.scenario->content_hash);
}

TEST(ShippedScenariosTest, JonswapSea) {
  const Scenario s = LoadShipped("irregular/jonswap_hs2.yaml");
  EXPECT_EQ(s.sea.model, SeaModel::kJonswap);
  EXPECT_EQ(s.sea.hs_m, 2);
  EXPECT_EQ(s.sea.tp_s, 8);
  EXPECT_EQ(s.sea.gamma, 3.3);
  EXPECT_EQ(s.sea.components, 64);
  EXPECT_EQ(s.sea.spreading_s, 10);
  EXPECT_EQ(s.sea.directions, 8);
  EXPECT_EQ(s.duration_s, 300);
  // the rest of the sea that tests/sea/spectra_test.cc's JonswapHs2() copies (its point
  // record checks are of this sea): the heading, the default ramp, deep water
  EXPECT_EQ(s.sea.heading_deg, 45);
  EXPECT_EQ(s.sea.ramp_s, 10);
  EXPECT_FALSE(s.sea.depth_m.has_value());
}

TEST(ShippedScenariosTest, ReadmeDocumentsEveryKey) {
  std::ifstream in(kScenarios / "README.md");
  ASSERT_TRUE(in) << "scenarios/README.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<std::string> keys = scenario_detail::ScenarioKeyPaths();
  EXPECT_GT(keys.size(), 60u);
  for (const std::string& key : keys)
    EXPECT_NE(text.str().find("`" + key + "`"), std::string::npos) << key << " is not in the README";
}

}  // namespace
}  // namespace heavesim
