// The plugin ABI from the host's side: the example user plugin loads and runs; a
// missing file, a missing entry point, a wrong ABI version, a failing init and each
// field of a table that breaks the ABI give a PluginError that says which.
#include "plugin/plugin_host.h"

#include "plugin/builtin/builtin_winch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "../app/cli_util.h"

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

// tests/plugin/bad_table_plugin.c with the fault HEAVESIM_BAD_TABLE selects: the error
// of loading, initialising and asking for the drum, or "" when all three pass
std::string BadTableError(const std::string& fault) {
  setenv("HEAVESIM_BAD_TABLE", fault.c_str(), 1);
  const std::string error = [] {
    try {
      auto p = WinchPlugin::Load(Built("tests/libbad_table_plugin.so"));
      p->Init("", 1, 25.0, 1000.0);
      p->Drum();
    } catch (const PluginError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  unsetenv("HEAVESIM_BAD_TABLE");
  return error;
}

TEST(PluginTableTest, EachBrokenFieldIsRefusedByName) {
  const std::string path = Built("tests/libbad_table_plugin.so");
  EXPECT_EQ(BadTableError("none"), "");  // the same plugin, unbroken, loads
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"telemetry_names_null", "telemetry_names: is NULL with telemetry_count 3"},
      {"telemetry_name_null", "telemetry_names[1]: is NULL"},
      {"telemetry_count_huge", "telemetry_count: must be in 0..256, got 1000000"},
      {"telemetry_comma", "telemetry_names[1]: has character 44 at 1"},
      {"telemetry_repeated", "telemetry_names[2]: \"a_m\" repeats telemetry_names[0]"},
      {"state_bytes_max", "state_bytes: must be at most 1073741824, got " +
                              std::to_string(std::numeric_limits<std::size_t>::max())},
      {"name_null", "name: is NULL"},
      {"name_long", "name: is longer than 128 characters"},
      {"step_null", "step: is NULL"},
      {"save_without_restore", "restore_state: is NULL while save_state is set"},
      {"drum_inertia_inf", "drum.reflected_inertia_kg: must be finite, > 0 and at most 1e+12, got inf"},
      {"drum_damping_nan", "drum.reflected_damping_Nspm: must be finite, >= 0 and at most 1e+12, got nan"},
  };
  for (const auto& [fault, message] : faults) {
    // the path first, then the field and what is wrong with it
    const std::string error = BadTableError(fault);
    EXPECT_EQ(error.rfind(path + ": " + message, 0), 0u) << fault << ": " << error;
  }
}

TEST(PluginTableTest, AVersionOneTableIsReadOnlyAsFarAsItGoes) {
  // oracle: the v1 table's size; the bytes after it are never read (here: they are
  // garbage that would fail the save/restore pairing rule if they were)
  static int (*const init)(void*, const char*, uint64_t, double, double, char*, size_t) =
      [](void*, const char*, uint64_t, double, double, char*, size_t) { return 0; };
  static int (*const step)(void*, const hs_winch_measurements*, hs_winch_command*) =
      [](void*, const hs_winch_measurements*, hs_winch_command*) { return 0; };
  std::vector<unsigned char> bytes(sizeof(hs_winch_plugin), 0xA5);
  hs_winch_plugin v1{};
  v1.abi_version = 1;
  v1.name = "v1";
  v1.state_bytes = 8;
  v1.init = init;
  v1.step = step;
  std::memcpy(bytes.data(), &v1, HEAVESIM_WINCH_V1_TABLE_BYTES);
  const hs_winch_plugin t = CheckedPluginTable(reinterpret_cast<const hs_winch_plugin*>(bytes.data()), "v1.so");
  EXPECT_EQ(t.save_state, nullptr);
  EXPECT_EQ(t.drum, nullptr);
  EXPECT_EQ(t.state_format_version, 0u);
}

TEST(PluginTableTest, LibraryHashIsTheFilesSha256) {
  // oracle: FIPS 180-2's test vectors, "abc" and the empty message, and one longer than
  // the hash's 64 KiB read chunk (a million 'a', FIPS 180-2 appendix B.3)
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "heavesim_sha256_test";
  fs::create_directories(dir);
  const std::pair<std::string, std::string> vectors[] = {
      {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
      {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {std::string(1000000, 'a'), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"}};
  for (const auto& [text, sha256] : vectors) {
    const fs::path file = dir / "bytes";
    std::ofstream(file, std::ios::binary) << text;
    EXPECT_EQ(PluginLibraryHash(file.string()), sha256) << text.size() << " bytes";
  }
  fs::remove_all(dir);
}

TEST(PluginTableTest, LibraryHashIsOfTheFileAndRefusesAnother) {
  const std::string ideal = Built("libideal_winch.so"), v1 = Built("tests/libreckless_v1_plugin.so");
  const std::string h = PluginLibraryHash(ideal);
  EXPECT_EQ(h.size(), 64u);
  EXPECT_EQ(h, PluginLibraryHash(ideal));
  EXPECT_NE(h, PluginLibraryHash(v1));
  EXPECT_EQ(WinchPlugin::Load(ideal, h)->library_hash(), h);
  try {
    WinchPlugin::Load(v1, h);
    ADD_FAILURE() << "a library of another hash loaded";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find(PluginLibraryHash(v1)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(h), std::string::npos) << e.what();
  }
  EXPECT_THROW(PluginLibraryHash(std::string(HEAVESIM_BUILD_DIR_FOR_TESTS)), PluginError);  // a folder
}

TEST(PluginTableTest, TheRunCommandRefusesABrokenTableBeforeWritingAnything) {
  // the crashes: rc 139, rc 1 and rc 134 (after the outputs were opened) before
  const std::filesystem::path dir = testing::TempDir("bad_table_cli");
  const std::string path = Built("tests/libbad_table_plugin.so");
  for (const auto& [fault, field] : std::vector<std::pair<std::string, std::string>>{
           {"telemetry_names_null", "telemetry_names"},
           {"telemetry_name_null", "telemetry_names[1]"},
           {"state_bytes_max", "state_bytes"},
           {"drum_inertia_inf", "drum.reflected_inertia_kg"}}) {
    const std::filesystem::path out = dir / fault;
    const auto r = testing::Heavesim("run " + testing::Scenario("scenarios/paper/case1.yaml") +
                                         " --set duration_s=1 --set control.controller=none --set control.plugin=" +
                                         path + " --out " + out.string(),
                                     "HEAVESIM_BAD_TABLE=" + fault);
    EXPECT_EQ(r.exit_code, 2) << fault << ": " << r.output;
    EXPECT_NE(r.output.find(path + ": " + field + ":"), std::string::npos) << fault << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << fault;
  }
}

}  // namespace
}  // namespace heavesim
