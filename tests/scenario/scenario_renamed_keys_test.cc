// Keys renamed by the unit-suffix rule of scenarios/README.md: the new spelling loads,
// the old one is an unknown key whose message names the new one.
// Oracle: the renamed-keys table of scenarios/README.md, written out here.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenario/scenario_keys.h"
#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::MustLoad;
using testing_util::OnlyError;

struct Renamed {
  const char* old_path;
  const char* new_path;
  const char* value;  // valid for the new key
};

const Renamed kRenamed[] = {
    {"physics.rate_hz", "physics.rate_Hz", "1000"},
    {"physics.output_rate_hz", "physics.output_rate_Hz", "50"},
    {"hull.hydro_rate_hz", "hull.hydro_rate_Hz", "50"},
    {"sensors.rate_hz", "sensors.rate_Hz", "100"},
    {"drive.motor.rotor_inertia_kg_m2", "drive.motor.rotor_inertia_kgm2", "0.04"},
    {"drive.winch.drum_inertia_kg_m2", "drive.winch.drum_inertia_kgm2", "20"},
    {"drive.winch.viscous_friction_Nm_s_rad", "drive.winch.viscous_friction_Nmsprad", "0.004"},
    {"drive.current_loop.bandwidth_rad_s", "drive.current_loop.bandwidth_radps", "6000"},
    {"drive.speed_loop.natural_frequency_rad_s", "drive.speed_loop.natural_frequency_radps", "120"},
    {"control.pi.kp_1_s", "control.pi.kp_1ps", "20"},
    {"control.pi.ki_1_s2", "control.pi.ki_1ps2", "100"},
    {"control.adrc.controller_bandwidth_rad_s", "control.adrc.controller_bandwidth_radps", "20"},
    {"control.adrc.observer_bandwidth_rad_s", "control.adrc.observer_bandwidth_radps", "80"},
};

// "a.b.c" with a value -> "a:\n  b:\n    c: value\n"
std::string Nested(const std::string& path, const std::string& value) {
  std::string yaml, indent;
  size_t start = 0;
  for (size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start)) {
    yaml += indent + path.substr(start, dot - start) + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  return yaml + indent + path.substr(start) + ": " + value + "\n";
}

int Depth(const std::string& path) { return 1 + std::count(path.begin(), path.end(), '.'); }

TEST(ScenarioRenamedKeysTest, OldSpellingNamesTheNewKeyAtItsPosition) {
  for (const Renamed& r : kRenamed) {
    const int depth = Depth(r.old_path);
    const std::string where =
        "case.yaml:" + std::to_string(depth) + ":" + std::to_string(2 * (depth - 1) + 1) + ": ";
    EXPECT_EQ(OnlyError(Nested(r.old_path, r.value)),
              where + r.old_path + ": unknown key (renamed); did you mean \"" + r.new_path + "\"?");
  }
}

TEST(ScenarioRenamedKeysTest, OldSpellingInASetNamesTheNewKey) {
  EXPECT_EQ(OnlyError("seed: 1\n", {"physics.rate_hz=500"}),
            "--set:1:17: physics.rate_hz: unknown key (renamed); did you mean \"physics.rate_Hz\"?");
}

TEST(ScenarioRenamedKeysTest, NewSpellingLoads) {
  for (const Renamed& r : kRenamed) {
    const ScenarioLoad load = LoadScenarioFromString(Nested(r.new_path, r.value), "case.yaml");
    EXPECT_TRUE(load.ok()) << r.new_path << ": " << testing_util::Joined(load);
  }
}

TEST(ScenarioRenamedKeysTest, TheLoaderTableIsTheDocumentedOne) {
  const std::vector<std::string> known = scenario_detail::ScenarioKeyPaths();
  const auto is_known = [&](const std::string& k) {
    return std::find(known.begin(), known.end(), k) != known.end();
  };
  const auto& table = scenario_detail::RenamedKeys();
  ASSERT_EQ(table.size(), std::size(kRenamed));
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i].first, kRenamed[i].old_path);
    EXPECT_EQ(table[i].second, kRenamed[i].new_path);
    EXPECT_TRUE(is_known(kRenamed[i].new_path)) << kRenamed[i].new_path;
    EXPECT_FALSE(is_known(kRenamed[i].old_path)) << kRenamed[i].old_path;
  }
}

}  // namespace
}  // namespace heavesim
