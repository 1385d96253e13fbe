// The plugin ABI from the host's side: the example user plugin loads and runs; a
// missing file, a missing entry point, a wrong ABI version and a failing init each
// give a PluginError that says which.
#include "plugin/plugin_host.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

TEST(PluginHostTest, BuiltinPluginLoads) {
  auto plugin = WinchPlugin::Load(BuiltinPluginPath());
  EXPECT_EQ(plugin->name(), "heavesim-builtin");
  EXPECT_GT(plugin->telemetry_names().size(), 5u);
}

TEST(PluginHostTest, MissingFile) {
  EXPECT_NE(ErrorOf("/nonexistent/libnothing.so").find("plugin file not found"), std::string::npos);
}

TEST(PluginHostTest, MissingEntryPoint) {
  EXPECT_NE(ErrorOf(Built("tests/libno_entry_plugin.so")).find("missing entry point heavesim_winch_plugin"),
            std::string::npos);
}

TEST(PluginHostTest, AbiVersionMismatch) {
  EXPECT_NE(ErrorOf(Built("tests/libbad_abi_plugin.so")).find("plugin ABI version 2, this heavesim speaks version 1"),
            std::string::npos);
}

TEST(PluginHostTest, FailingInitCarriesThePluginsMessage) {
  EXPECT_NE(ErrorOf(Built("tests/libfailing_init_plugin.so")).find("init failed: gain must be > 0, got -1"),
            std::string::npos);
}

}  // namespace
}  // namespace heavesim
