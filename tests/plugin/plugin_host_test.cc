// The plugin ABI from the host's side: the example user plugin loads and runs; a
// missing file, a missing entry point, a wrong ABI version and a failing init each
// give a PluginError that says which.
#include "plugin/plugin_host.h"

#include "plugin/builtin/builtin_winch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace heavesim {
namespace {

std::string Built(const std::string& name) { return std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/" + name; }

std::string ErrorOf(const std::string& path) {
  try {
    auto p = WinchPlugin::Load(path);
    p->Init("", 1, 25.0, 1000.0);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "";
}

TEST(PluginHostTest, ExampleUserPluginFollowsTheReference) {
  auto plugin = WinchPlugin::Load(Built("libideal_winch.so"));
  EXPECT_EQ(plugin->name(), "ideal-winch");
  plugin->Init("", 1, 25.0, 9810.0);
  ASSERT_EQ(plugin->telemetry_names().size(), 1u);
  // oracle: the plugin's first-order lag l' = (l_ref - l) / 0.05 s, exact step
  const double reference[2] = {26.0, 26.0};
  hs_winch_measurements m{};
  m.dt_s = 1e-3;
  m.reference_length_m = reference;
  m.reference_count = 2;
  hs_winch_command cmd{};
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(plugin->Step(m, cmd));
  EXPECT_NEAR(cmd.winch_length_m, 26.0 - std::exp(-0.1 / 0.05), 1e-12);
  EXPECT_NEAR(plugin->Telemetry()[0], cmd.winch_rate_mps, 1e-15);
}

TEST(PluginHostTest, BuiltinPluginIsTheSameTableAndRefusesText) {
  auto plugin = WinchPlugin::FromTable(BuiltinWinchTable());
  EXPECT_EQ(plugin->name(), "heavesim-builtin");
  EXPECT_EQ(plugin->abi_version(), HEAVESIM_WINCH_ABI_VERSION);
  EXPECT_GT(plugin->telemetry_names().size(), 5u);
  EXPECT_TRUE(plugin->can_checkpoint());
  // configured by typed parameters only: the text init says so
  try {
    plugin->Init("drive: {}", 1, 25.0, 9810.0);
    ADD_FAILURE() << "text init accepted";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("typed parameters"), std::string::npos);
  }
}

TEST(PluginHostTest, BuiltinStateRoundTripsExactly) {
  // oracle: a differential test; two plugins from one config, one restored from the
  // other's saved state half-way, give bit-identical commands afterwards
  BuiltinWinchConfig config;
  config.controller.kind = ControllerKind::kPsoMptp;  // a random stream in the state too
  auto make = [&] {
    auto p = WinchPlugin::FromTable(BuiltinWinchTable());
    p->InitWith([&](void* s, char* e, std::size_t n) { return InitBuiltinWinch(s, config, 25.0, 9810.0, e, n); });
    return p;
  };
  auto a = make(), b = make();
  std::vector<double> reference(21);
  hs_winch_measurements m{};
  m.dt_s = 1e-3;
  m.control_period_s = 0.01;
  m.rope_tension_N = 9810.0;
  m.reference_length_m = reference.data();
  m.reference_count = 21;
  hs_winch_command ca{}, cb{};
  auto drive = [&](WinchPlugin& p, int k, hs_winch_command& out) {
    m.time_s = k * 1e-3;
    m.control_due = k % 10 == 0;
    for (int i = 0; i < 21; ++i) reference[i] = 25.0 + 0.5 * std::sin(0.8 * (m.time_s + 0.01 * i));
    ASSERT_TRUE(p.Step(m, out));
  };
  for (int k = 0; k < 500; ++k) drive(*a, k, ca);
  b->RestoreState(a->SaveState());
  for (int k = 500; k < 1000; ++k) {
    drive(*a, k, ca);
    drive(*b, k, cb);
    ASSERT_EQ(ca.winch_length_m, cb.winch_length_m) << "step " << k;
    ASSERT_EQ(ca.winch_rate_mps, cb.winch_rate_mps) << "step " << k;
  }
  // a state of another size is refused, not half-applied
  std::vector<std::uint8_t> bytes = a->SaveState();
  bytes.pop_back();
  EXPECT_THROW(b->RestoreState(bytes), PluginError);
}

TEST(PluginHostTest, VersionOnePluginLoadsButCannotCheckpoint) {
  auto plugin = WinchPlugin::Load(Built("tests/libreckless_v1_plugin.so"));
  EXPECT_EQ(plugin->abi_version(), 1u);
  EXPECT_FALSE(plugin->can_checkpoint());
  plugin->Init("", 1, 25.0, 9810.0);
  try {
    plugin->SaveState();
    ADD_FAILURE() << "a version 1 plugin saved its state";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be checkpointed"), std::string::npos) << e.what();
  }
}

TEST(PluginHostTest, MissingFile) {
  EXPECT_NE(ErrorOf("/nonexistent/libnothing.so").find("plugin file not found"), std::string::npos);
}

TEST(PluginHostTest, MissingEntryPoint) {
  EXPECT_NE(ErrorOf(Built("tests/libno_entry_plugin.so")).find("missing entry point heavesim_winch_plugin"),
            std::string::npos);
}

TEST(PluginHostTest, AbiVersionMismatch) {
  EXPECT_NE(ErrorOf(Built("tests/libbad_abi_plugin.so")).find("plugin ABI version 4, this heavesim speaks versions 1 to 3"),
            std::string::npos);
}

TEST(PluginHostTest, FailingInitCarriesThePluginsMessage) {
  EXPECT_NE(ErrorOf(Built("tests/libfailing_init_plugin.so")).find("init failed: gain must be > 0, got -1"),
            std::string::npos);
}

}  // namespace
}  // namespace heavesim
