// Output paths of every command that writes (src/app/output_paths.h): a file where a
// folder is needed, a folder where a file is needed, a folder that does not exist. Each is
// exit 2 with the option named, and nothing written. Oracle: the rule in output_paths.h,
// and the folder's listing before and after.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "app/output_paths.h"
#include "cli_util.h"

namespace {

using heavesim::OutputDirectoryFault;
using heavesim::OutputFileFault;
using heavesim::testing::CommandResult;
using heavesim::testing::Heavesim;
using heavesim::testing::ReadFile;
using heavesim::testing::Scenario;
namespace fs = std::filesystem;

// every path under `dir`, with each file's bytes
std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(e.path().string() + (e.is_regular_file() ? "=" + ReadFile(e.path()) : "/"));
  return out;
}

// a folder of each test's own: ctest runs the tests of this file side by side
struct Scratch {
  fs::path dir = heavesim::testing::TempDir(std::string("output_paths_") +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path file = dir / "a_file";
  fs::path folder = dir / "a_folder";
  Scratch() {
    std::ofstream(file) << "keep me\n";
    fs::create_directories(folder);
  }
  ~Scratch() { fs::remove_all(dir); }
};

// the command exits 2, names `option` and the path, and writes nothing under the scratch dir
void ExpectRefused(const Scratch& s, const std::string& args, const std::string& message) {
  const std::set<std::string> before = Listing(s.dir);
  const CommandResult r = Heavesim(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\nexpected: " << message << "\n" << r.output;
  EXPECT_EQ(Listing(s.dir), before) << args;
}

TEST(OutputPathsTest, AFileWhereADirectoryIsNeeded) {
  const Scratch s;
  EXPECT_EQ(OutputDirectoryFault(s.file.string()), s.file.string() + " is a file, not a directory");
  EXPECT_EQ(OutputDirectoryFault((s.file / "sub").string()),
            (s.file / "sub").string() + ": " + s.file.string() + " is a file, not a directory");
  EXPECT_EQ(OutputDirectoryFault(s.folder.string()), "");
  EXPECT_EQ(OutputDirectoryFault((s.folder / "new" / "deeper").string()), "");
  EXPECT_EQ(OutputDirectoryFault(s.folder.string() + "/"), "");
}

TEST(OutputPathsTest, ADirectoryWhereAFileIsNeeded) {
  const Scratch s;
  EXPECT_EQ(OutputFileFault(s.folder.string()), s.folder.string() + " is a directory; give a file name in it");
  EXPECT_EQ(OutputFileFault((s.dir / "none" / "x.ckpt").string()),
            (s.dir / "none" / "x.ckpt").string() + ": the directory " + (s.dir / "none").string() + " does not exist");
  EXPECT_EQ(OutputFileFault((s.file / "x.ckpt").string()),
            (s.file / "x.ckpt").string() + ": " + s.file.string() + " is a file, not a directory");
  EXPECT_EQ(OutputFileFault((s.folder / "x.ckpt").string()), "");
  EXPECT_EQ(OutputFileFault(s.file.string()), "");  // replaced when written
  // in the output directory the command makes first, or that directory itself
  EXPECT_EQ(OutputFileFault((s.dir / "out" / "x.ckpt").string(), (s.dir / "out").string()), "");
  EXPECT_EQ(OutputFileFault((s.dir / "out").string(), (s.dir / "out").string()),
            (s.dir / "out").string() + " is the output directory; give a file name");
  if (fs::exists("/dev/null")) {
    EXPECT_EQ(OutputFileFault("/dev/null"), "/dev/null is not a regular file");
  }
}

TEST(OutputPathsTest, RunRefusesBadPathsBeforeWritingAnything) {
  const Scratch s;
  const std::string run = "run " + Scenario("scenarios/paper/case1.yaml") + " --set duration_s=2";
  const std::string out = (s.dir / "out").string();
  ExpectRefused(s, run + " --out " + s.file.string(), "--out: " + s.file.string() + " is a file, not a directory");
  // --force does not make a file a folder
  ExpectRefused(s, run + " --force --out " + s.file.string(), "--out: " + s.file.string() + " is a file");
  ExpectRefused(s, run + " --out " + (s.file / "sub").string(), "--out: " + (s.file / "sub").string() + ": ");
  // a folder for the checkpoint: refused before the run opens its time series
  ExpectRefused(s, run + " --checkpoint-at 1 --checkpoint " + s.folder.string() + " --out " + out,
                "--checkpoint: " + s.folder.string() + " is a directory");
  ExpectRefused(s, run + " --checkpoint-at 1 --checkpoint " + (s.dir / "no" / "c.ckpt").string() + " --out " + out,
                "--checkpoint: " + (s.dir / "no" / "c.ckpt").string() + ": the directory ");
  ExpectRefused(s, run + " --checkpoint-at 1 --checkpoint " + out + " --out " + out,
                "--checkpoint: " + out + " is the output directory");
  ExpectRefused(s, run + " --checkpoint-at 1e300 --checkpoint " + (s.folder / "c.ckpt").string() + " --out " + out,
                "--checkpoint-at: 1e+300 s is after the run's end (duration_s = 2 s)");
  ExpectRefused(s, run + " --render " + s.folder.string() + " --out " + out,
                "--render: " + s.folder.string() + " is a directory");
  // and a checkpoint in the output directory the run makes is fine
  const CommandResult ok =
      Heavesim(run + " --checkpoint-at 1 --checkpoint " + out + "/c.ckpt --out " + out);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "c.ckpt"));
}

TEST(OutputPathsTest, EveryOtherCommandRefusesBadPathsBeforeWritingAnything) {
  const Scratch s;
  const std::string case1 = Scenario("scenarios/paper/case1.yaml");
  const std::string file_msg = s.file.string() + " is a file, not a directory";
  for (const char* command : {"forces", "pendulum"})
    ExpectRefused(s, std::string(command) + " " + case1 + " --out " + s.file.string(), "--out: " + file_msg);
  ExpectRefused(s, "compare " + case1 + " --controllers pi --out " + s.file.string(), "--out: " + file_msg);
  ExpectRefused(s, "compare " + case1 + " --controllers pi --force --out " + s.file.string(), "--out: " + file_msg);
  ExpectRefused(s, "campaign " + Scenario("scenarios/campaigns/lift25.campaign.yaml") + " --out " + s.file.string(),
                "--out: " + file_msg);
  ExpectRefused(s, "plot " + s.folder.string() + " --out " + s.file.string(), "--out: " + file_msg);
  ExpectRefused(s, "render " + s.folder.string() + " --out " + s.folder.string(),
                "--out: " + s.folder.string() + " is a directory");
  ExpectRefused(s, "render " + s.folder.string() + " --out " + (s.dir / "no" / "v.mp4").string(),
                "--out: " + (s.dir / "no" / "v.mp4").string() + ": the directory ");
  ExpectRefused(s, "render " + s.folder.string() + " --frames " + s.file.string(), "--frames: " + file_msg);
}

}  // namespace
