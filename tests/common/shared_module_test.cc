// Opening HeaveSim's modules (common/shared_module.h): the reasons a module cannot be used
// are named, with every path tried.
#include <gtest/gtest.h>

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
  // beside this program, then the build directory
  EXPECT_NE(e.find(std::string(HEAVESIM_MODULE_DIR) + "/heavesim-no-such-module.so: no such file"), std::string::npos)
      << e;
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
