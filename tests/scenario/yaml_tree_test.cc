// The YAML tree's bounds on what aliases expand to (src/scenario/yaml_tree.cc): nodes and
// bytes of text. Oracle: the bounds stated there (200000 nodes, 8 MiB of text), the time
// and peak memory of a child process that loads the file (getrusage through wait4), and
// positions counted by hand in the generated text.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "scenario/scenario_loader.h"
#include "scenario_test_util.h"

namespace heavesim {
namespace {

using testing_util::Contains;
using testing_util::Messages;
using testing_util::ScratchDir;

// a string of `string_bytes` behind `levels` levels of ten aliases each: 10^levels copies
std::string AliasBomb(size_t string_bytes, int levels) {
  std::string text = "l0: &l0 \"" + std::string(string_bytes, 'x') + "\"\n";
  for (int level = 1; level <= levels; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

struct ChildLoad {
  int exit_code = -1;
  double wall_s = 0.0;
  long peak_rss_kb = 0;
};

// loads `path` in a child process, so that its peak memory is the load's own
ChildLoad LoadInChild(const std::string& path, const std::string& expected_error) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const ScenarioLoad load = LoadScenario(path);
    const bool as_expected = load.errors.size() == 1 && load.errors[0].Format() == expected_error;
    _exit(as_expected ? 0 : 1);
  }
  ChildLoad out;
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return out;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  out.peak_rss_kb = usage.ru_maxrss;  // kilobytes on Linux
  return out;
}

TEST(YamlTreeTest, A10KBStringBehindFiveLevelsOfTenAliasesIsRefusedFastAndSmall) {
  ScratchDir dir;
  const std::string text = AliasBomb(10000, 5);
  ASSERT_LT(text.size(), 10400u);
  const std::string path = dir.Write("bomb.yaml", text);
  // 10 KB, 100 KB, 1 MB, then 10 MB at level 3: the string, level 1, level 2 and the
  // keys make 1110008 bytes, and 7 aliases of 1 MB more stay below 8388608; the 8th, at
  // line 4, column 10 + 7 x 5 ("l3: &l3 [" then "*l2, " five characters an alias), is refused
  const std::string expected = path +
                               ":4:45: YAML syntax error: document expands to more than 8388608 "
                               "bytes of text (aliases)";
  const ChildLoad r = LoadInChild(path, expected);
  EXPECT_EQ(r.exit_code, 0) << "the load did not give exactly: " << expected << "\n"
                            << testing_util::Joined(LoadScenario(path));
  EXPECT_LT(r.wall_s, 1.0);
  EXPECT_LT(r.peak_rss_kb, 100 * 1024);
  RecordProperty("wall_ms", static_cast<int>(r.wall_s * 1000));
  RecordProperty("peak_rss_kB", static_cast<int>(r.peak_rss_kb));
}

TEST(YamlTreeTest, TextUpTo8MiBExpandsAndOneAliasMoreDoesNot) {
  // 8 aliases of 1 MiB: exactly 8 MiB of text with the anchor's own; a ninth is one too many
  const std::string mib = std::string(1 << 20, 'y');
  const auto doc = [&](int aliases) {
    std::string t = "name: &s \"" + mib.substr(0, (1 << 20) - 1) + "\"\nlist: [";
    for (int k = 0; k < aliases; ++k) t += (k ? ", *s" : "*s");
    return t + "]\n";
  };
  // the keys "name" and "list" count too: 8 bytes
  std::vector<std::string> fits = Messages(LoadScenarioFromString(doc(7), "case.yaml"));
  for (const std::string& m : fits) EXPECT_FALSE(Contains(m, "expands")) << m;
  const std::vector<std::string> over = Messages(LoadScenarioFromString(doc(8), "case.yaml"));
  ASSERT_EQ(over.size(), 1u);
  // "list: [" then "*s, " four characters an alias: the 8th at column 8 + 7 x 4
  EXPECT_EQ(over[0], "case.yaml:2:36: YAML syntax error: document expands to more than 8388608 bytes of text (aliases)");
}

TEST(YamlTreeTest, NodesAreBoundedAtTheAliasThatPassesTheBound) {
  // ten x, then 10, 100, ... copies: 11 + 111 + 1111 + 11111 + 111111 nodes and the top
  // map's own 6 keys and 1 node, then f's first alias of 111111 passes 200000
  const std::string text =
      "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
      "b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
      "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
      "d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
      "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
      "f: [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n";
  EXPECT_EQ(Messages(LoadScenarioFromString(text, "case.yaml")),
            std::vector<std::string>{
                "case.yaml:6:5: YAML syntax error: document expands to more than 200000 nodes (aliases)"});
}

}  // namespace
}  // namespace heavesim
