// The bad-scenario corpus (tests/bad_scenarios/) through the heavesim command, as a user
// meets it: every malformed file makes `heavesim run FILE --out DIR` exit 2 with a
// FILE:LINE:COLUMN: KEY: message naming the problem, without a crash, a sanitizer report
// or a hang, and without creating or touching DIR.
// Oracle: tests/bad_scenarios/expected.txt, one line per file, the expected message
// written by hand from the file (its positions counted in the file).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(HEAVESIM_SOURCE_DIR) / "tests" / "bad_scenarios";
// files of the folder that are not scenarios, and folders of files the scenarios name
const std::set<std::string> kNotInManifest = {"expected.txt", "make_deep_chain.sh"};
const std::set<std::string> kSupportFolders = {"deep_chain", "support"};
// a bad scenario is rejected before anything runs; under the sanitizers too, well inside
constexpr auto kTimeLimit = std::chrono::seconds(60);
constexpr size_t kMinimumCorpus = 45;

struct Expectation {
  std::string file;       // name in tests/bad_scenarios/
  std::string substring;  // expected on stderr
};

// gtest names a failing parameter by this
void PrintTo(const Expectation& e, std::ostream* os) { *os << e.file; }

std::vector<Expectation> ReadManifest() {
  std::vector<Expectation> out;
  std::ifstream in(kCorpus / "expected.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) {
      out.push_back({line, ""});  // reported by ManifestLinesAreWellFormed
      continue;
    }
    out.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return out;
}

struct Result {
  bool finished = false;  // false: killed after kTimeLimit
  bool signaled = false;
  int signal = 0;
  int exit_code = -1;
  std::string out, err;
};

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// runs HEAVESIM_BINARY with `args`, no shell, stdout and stderr to files in `scratch`
Result Heavesim(const std::vector<std::string>& args, const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {HEAVESIM_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  Result r;
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, HEAVESIM_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    r.err = std::string("posix_spawn failed: ") + std::strerror(spawn_error);
    return r;
  }
  // poll, so that a hang fails this test instead of the whole suite's time limit
  const auto deadline = std::chrono::steady_clock::now() + kTimeLimit;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.out = ReadFile(out_file);
      r.err = ReadFile(err_file);
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.finished = true;
  r.signaled = WIFSIGNALED(status);
  r.signal = r.signaled ? WTERMSIG(status) : 0;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out_file);
  r.err = ReadFile(err_file);
  return r;
}

/// A fresh folder under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "heavesim_bad_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// the name and size of everything under `dir`, and its own modification time
std::string Listing(const fs::path& dir) {
  std::ostringstream os;
  struct stat st {};
  if (stat(dir.c_str(), &st) == 0) os << "mtime " << st.st_mtim.tv_sec << "." << st.st_mtim.tv_nsec << "\n";
  std::vector<std::string> lines;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    struct stat fst {};
    stat(e.path().c_str(), &fst);
    lines.push_back(fs::relative(e.path(), dir).string() + " " + std::to_string(fst.st_size) + " " +
                    std::to_string(fst.st_mtim.tv_sec) + "." + std::to_string(fst.st_mtim.tv_nsec));
  }
  std::sort(lines.begin(), lines.end());
  for (const std::string& l : lines) os << l << "\n";
  return os.str();
}

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// what a crash or a sanitizer leaves on stderr even when the exit code looks right
::testing::AssertionResult NoSanitizerReport(const std::string& err) {
  for (const char* mark : {"runtime error:", "AddressSanitizer", "LeakSanitizer", "terminate called"})
    if (err.find(mark) != std::string::npos)
      return ::testing::AssertionFailure() << "stderr has \"" << mark << "\":\n" << err;
  return ::testing::AssertionSuccess();
}

void ExpectRejected(const Result& r, const Expectation& e, const std::string& command) {
  ASSERT_TRUE(r.finished) << command << " still running after " << kTimeLimit.count() << " s";
  EXPECT_FALSE(r.signaled) << command << " died of signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
  EXPECT_NE(r.err.find(e.substring), std::string::npos)
      << command << "\nexpected on stderr: " << e.substring << "\ngot:\n" << r.err;
  static const std::regex kPosition("^[^:]+:[0-9]+:[0-9]+: ");
  EXPECT_TRUE(std::regex_search(FirstLine(r.err), kPosition)) << command << "\n" << r.err;
  EXPECT_TRUE(NoSanitizerReport(r.err)) << command;
}

class BadScenarioTest : public ::testing::TestWithParam<Expectation> {};

TEST_P(BadScenarioTest, RunExitsTwoWithThePositionedMessageAndWritesNothing) {
  const Expectation& e = GetParam();
  const std::string file = (kCorpus / e.file).string();
  ASSERT_TRUE(fs::is_regular_file(file)) << file;

  // a fresh output directory: not created
  {
    ScratchDir scratch;
    const fs::path work = scratch.path() / "work";
    fs::create_directories(work);
    const fs::path out = work / "out";
    const Result r = Heavesim({"run", file, "--out", out.string()}, scratch.path());
    ExpectRejected(r, e, "heavesim run " + e.file);
    EXPECT_FALSE(fs::exists(out)) << out;
    // nor anything next to it (a temporary name, a partial folder)
    EXPECT_TRUE(fs::is_empty(work)) << Listing(work);
  }
  // an existing output directory with a result in it: not touched
  {
    ScratchDir scratch;
    const fs::path out = scratch.path() / "work" / "out";
    fs::create_directories(out);
    std::ofstream(out / "summary.json") << "{\"status\": \"ok\"}\n";
    const std::string before = Listing(scratch.path() / "work");
    const Result r = Heavesim({"run", file, "--out", out.string()}, scratch.path());
    ExpectRejected(r, e, "heavesim run " + e.file + " (existing --out)");
    EXPECT_EQ(Listing(scratch.path() / "work"), before);
    EXPECT_EQ(ReadFile(out / "summary.json"), "{\"status\": \"ok\"}\n");
  }
}

std::string TestName(const ::testing::TestParamInfo<Expectation>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenarioTest, ::testing::ValuesIn(ReadManifest()), TestName);

TEST(BadScenarioCorpusTest, ManifestLinesAreWellFormed) {
  const std::vector<Expectation> manifest = ReadManifest();
  EXPECT_GE(manifest.size(), kMinimumCorpus);
  std::set<std::string> seen;
  static const std::regex kShape("^[A-Za-z0-9_./-]+:[0-9]+:[0-9]+: .+");
  for (const Expectation& e : manifest) {
    EXPECT_TRUE(seen.insert(e.file).second) << "listed twice: " << e.file;
    EXPECT_TRUE(std::regex_match(e.substring, kShape))
        << e.file << ": expected FILE:LINE:COLUMN: message, got \"" << e.substring << "\"";
  }
}

// no silent skips: every file of the folder is in the manifest, every manifest file exists
TEST(BadScenarioCorpusTest, ManifestCoversEveryFile) {
  std::set<std::string> listed;
  for (const Expectation& e : ReadManifest()) listed.insert(e.file);
  std::set<std::string> present;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory()) {
      EXPECT_TRUE(kSupportFolders.count(name)) << "unexpected folder " << entry.path();
      continue;
    }
    if (!kNotInManifest.count(name)) present.insert(name);
  }
  for (const std::string& f : present) EXPECT_TRUE(listed.count(f)) << f << " is not in expected.txt";
  for (const std::string& f : listed) EXPECT_TRUE(present.count(f)) << f << " is in expected.txt but not in the folder";
}

// extends_too_deep.yaml tests the limit only while the chain is longer than it
TEST(BadScenarioCorpusTest, DeepChainIsDeeperThanTheLimit) {
  int links = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus / "deep_chain")) links += entry.is_regular_file();
  EXPECT_EQ(links, 40) << "run tests/bad_scenarios/make_deep_chain.sh";
}

// validate says the same as run, and prints nothing on stdout for a bad file
TEST(BadScenarioCorpusTest, ValidateReportsTheSame) {
  const std::vector<Expectation> manifest = ReadManifest();
  const std::map<std::string, Expectation> by_file = [&] {
    std::map<std::string, Expectation> m;
    for (const Expectation& e : manifest) m[e.file] = e;
    return m;
  }();
  for (const char* name : {"empty.yaml", "binary_png.yaml", "syntax_unclosed_flow_map.yaml",
                           "unknown_key_typo.yaml", "nan_duration.yaml", "extends_cycle_a.yaml",
                           "extends_too_deep.yaml", "missing_plugin.yaml",
                           "sensors_dropout_reversed.yaml", "huge_box_panel_count.yaml"}) {
    ASSERT_TRUE(by_file.count(name)) << name;
    const Expectation& e = by_file.at(name);
    ScratchDir scratch;
    const Result r = Heavesim({"validate", (kCorpus / e.file).string()}, scratch.path());
    ExpectRejected(r, e, std::string("heavesim validate ") + name);
    EXPECT_EQ(r.out, "") << name;
  }
}

// every line of stderr is one diagnostic, even for a file with several problems
TEST(BadScenarioCorpusTest, EveryStderrLineIsADiagnostic) {
  static const std::regex kPosition("^[^:]+:[0-9]+:[0-9]+: ");
  for (const char* name : {"unknown_key_in_list_item.yaml", "unknown_key_with_newline.yaml",
                           "binary_nul_bytes.yaml", "huge_digits.yaml"}) {
    ScratchDir scratch;
    const Result r = Heavesim({"validate", (kCorpus / name).string()}, scratch.path());
    EXPECT_EQ(r.exit_code, 2) << name;
    std::istringstream lines(r.err);
    int count = 0;
    for (std::string line; std::getline(lines, line); ++count)
      EXPECT_TRUE(std::regex_search(line, kPosition)) << name << ": " << line;
    EXPECT_GE(count, 1) << name;
  }
}

}  // namespace
