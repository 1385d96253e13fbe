// The one atomic write every command uses: a file that cannot be written whole is never
// left under its name, the old one stays, and the error says which file and why. The
// failure is a real one from the kernel: a file size limit (RLIMIT_FSIZE, with SIGXFSZ
// ignored, so a write past it fails with EFBIG as a full disk fails with ENOSPC).
#include "sim/output.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/recorder.h"

namespace heavesim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_output_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// files of this process may grow to `bytes` while it lives
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved_;
    r.rlim_cur = bytes;
    EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &r), 0);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  sighandler_t old_handler_;
};

TEST(WriteFileAtomically, AWriteThatFailsLeavesTheOldFileAndNoPartial) {
  const fs::path dir = FreshDir("fail");
  const fs::path file = dir / "summary.json";
  WriteFileAtomically(file.string(), "old\n");
  const std::string big(100000, 'x');
  try {
    FileSizeLimit limit(4096);
    WriteFileAtomically(file.string(), big);
    FAIL() << "a write past the limit went through";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.error_number(), EFBIG);
    EXPECT_EQ(e.exit_code(), 3);  // a write that failed on the way: the run did not end
    EXPECT_NE(std::string(e.what()).find("summary.json.partial: write failed: File too large"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Slurp(file), "old\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json.partial"));
  // and whole when it fits, synced or not
  WriteFileAtomically(file.string(), big);
  EXPECT_EQ(Slurp(file), big);
  WriteFileAtomically(file.string(), "renamed\n", Durability::kRenamed);
  EXPECT_EQ(Slurp(file), "renamed\n");
}

TEST(WriteFileAtomically, APlaceThatTakesNoFilesIsBadInput) {
  const fs::path dir = FreshDir("place");
  try {
    WriteFileAtomically((dir / "no" / "such" / "dir" / "a.json").string(), "x");
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_EQ(e.exit_code(), 2) << e.what();
  }
  std::ofstream(dir / "file") << "x";
  try {
    EnsureDirectory((dir / "file" / "sub").string());
    FAIL();
  } catch (const WriteError& e) {
    EXPECT_EQ(e.exit_code(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot create directory"), std::string::npos) << e.what();
  }
}

TEST(CsvWriter, ATableCutByAFailedWriteIsNotRenamedIntoPlace) {
  const fs::path dir = FreshDir("csv");
  const fs::path file = dir / "timeseries.csv";
  try {
    FileSizeLimit limit(8192);
    CsvWriter csv(file.string(), {"time_s", "x_m"}, 10);
    CsvLine line;
    for (int i = 0; i < 5000; ++i) {
      line.clear();
      line << 0.001 * i << 1.0 / (i + 1);
      csv.Write(line);
    }
    csv.Close();
    FAIL() << "a table past the limit was closed as whole";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.error_number(), EFBIG);
    EXPECT_NE(std::string(e.what()).find("timeseries.csv: cannot write the table"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.partial"));
}

}  // namespace
}  // namespace heavesim
