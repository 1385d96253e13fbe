// Opening HeaveSim's modules (common/shared_module.h): the reasons a module cannot be used
// are named, with every path tried.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/shared_module.h"

namespace heavesim {
namespace {

std::string ErrorOf(const std::string& file, const char* entry) {
  try {
    OpenSharedModuleEntry(file, entry);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SharedModule, AMissingModuleNamesEveryPathTried) {
  const std::string e = ErrorOf("heavesim-no-such-module.so", "entry");
  EXPECT_NE(e.find("cannot load heavesim-no-such-module.so"), std::string::npos) << e;
  // an installed program's lib/heavesim, beside this program, then one folder up: the
  // build directory, where this test program's folder (build/tests) is
  EXPECT_NE(e.find(std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/heavesim-no-such-module.so: no such file"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("/lib/heavesim/heavesim-no-such-module.so: no such file"), std::string::npos) << e;
}

TEST(SharedModule, TheEnvironmentsFolderIsTriedFirst) {
  setenv("HEAVESIM_MODULE_DIR", "/nonexistent-heavesim-modules", 1);
  const std::string e = ErrorOf("heavesim-no-such-module.so", "entry");
  unsetenv("HEAVESIM_MODULE_DIR");
  EXPECT_EQ(e.find("\n  /nonexistent-heavesim-modules/heavesim-no-such-module.so: no such file"),
            e.find("\n  "))
      << e;
}

TEST(SharedModule, NoPathOfTheBuildIsCompiledIn) {
  // the places come from this program's own file: a copy in another folder looks there
  const std::string here = ThisObjectDir().string();
  EXPECT_EQ(here, std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/tests");
}

TEST(SharedModule, TheBuildTreesDataDirectoryLinksTheSources) {
  // build/share/heavesim, found one folder up from build/tests
  const std::string data = HeaveSimDataDir();
  EXPECT_EQ(data, std::string(HEAVESIM_BUILD_DIR_FOR_TESTS) + "/share/heavesim");
  EXPECT_TRUE(std::filesystem::exists(data + "/scenarios/default.yaml")) << data;
  EXPECT_TRUE(std::filesystem::exists(data + "/assets/crane/boom.obj")) << data;
  setenv("HEAVESIM_DATA_DIR", "/elsewhere", 1);
  EXPECT_EQ(HeaveSimDataDir(), "/elsewhere");
  unsetenv("HEAVESIM_DATA_DIR");
}

TEST(SharedModule, ALibraryWithoutTheEntryIsNotAModule) {
  // the example winch plugin is a shared library of the build, but no HeaveSim module
  const std::string e = ErrorOf("libideal_winch.so", "heavesim_import_commands");
  EXPECT_NE(e.find("no heavesim_import_commands (not a HeaveSim module)"), std::string::npos) << e;
}

TEST(SharedModule, TheImportModuleOpens) {
  EXPECT_NE(OpenSharedModuleEntry("heavesim-import.so", "heavesim_import_commands"), nullptr);
}

}  // namespace
}  // namespace heavesim
