// docs/heavesim.1, the installed manual page: every subcommand `heavesim --help` lists has
// its entry, so a new subcommand cannot ship undocumented.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "cli_util.h"

namespace heavesim {
namespace {

using testing::Heavesim;
using testing::ReadFile;

std::set<std::string> SubcommandsOfHelp() {
  const testing::CommandResult help = Heavesim("--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  std::set<std::string> names;
  std::istringstream lines(help.output.substr(help.output.find("Subcommands:")));
  const std::regex entry(R"(^  ([a-z][a-z-]*)\s{2,}\S.*)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, entry)) names.insert(m[1]);
  }
  return names;
}

TEST(ManPage, NamesEverySubcommandOfTheHelp) {
  const std::set<std::string> names = SubcommandsOfHelp();
  ASSERT_GE(names.size(), 9u);  // run, render, plot, validate, size, forces, pendulum, compare, campaign...
  const std::string page = ReadFile(std::string(HEAVESIM_SOURCE_DIR) + "/docs/heavesim.1");
  ASSERT_NE(page.find(".TH HEAVESIM 1"), std::string::npos);
  for (const std::string& name : names) {
    // roff writes a hyphen in a name as \-
    const std::string roff = std::regex_replace(name, std::regex("-"), "\\-");
    EXPECT_NE(page.find("\n.B " + roff + " "), std::string::npos) << "docs/heavesim.1 has no entry .B " << roff;
  }
}

}  // namespace
}  // namespace heavesim
