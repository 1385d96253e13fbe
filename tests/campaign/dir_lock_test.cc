// The output directory's lock: one holder at a time, named to the one refused; a lock
// no process holds (its campaign was killed) is taken over and said so.
#include "campaign/dir_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "test_files.h"

namespace heavesim::campaign {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_dir_lock_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(DirLock, ASecondTakerIsRefusedWithTheHoldersName) {
  const fs::path dir = FreshDir("second");
  std::string holder, note;
  {
    std::optional<DirLock> first = DirLock::Take(dir.string(), &holder, &note);
    ASSERT_TRUE(first);
    EXPECT_TRUE(note.empty()) << note;
    EXPECT_EQ(Slurp(dir / "campaign.lock"), DirLock::ThisHolder() + "\n");
    EXPECT_NE(DirLock::ThisHolder().find("pid " + std::to_string(getpid()) + " on host "), std::string::npos);
    // a flock is per open file: a second Take, even in this process, is another holder
    std::optional<DirLock> second = DirLock::Take(dir.string(), &holder, &note);
    EXPECT_FALSE(second);
    EXPECT_EQ(holder, DirLock::ThisHolder());
  }
  // released and removed: the next one takes it with nothing to say
  EXPECT_FALSE(fs::exists(dir / "campaign.lock"));
  note.clear();
  EXPECT_TRUE(DirLock::Take(dir.string(), &holder, &note));
  EXPECT_TRUE(note.empty()) << note;
}

TEST(DirLock, AStaleLockOfADeadProcessIsTakenOverWithAMessage) {
  const fs::path dir = FreshDir("stale");
  // a process of this host that has ended: its pid, as a killed campaign leaves it
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  std::string me = DirLock::ThisHolder();
  const std::string host = me.substr(me.find(" on host ") + 9);
  const std::string dead = "pid " + std::to_string(child) + " on host " + host;
  Spit(dir / "campaign.lock", dead + "\n");
  std::string holder, note;
  std::optional<DirLock> lock = DirLock::Take(dir.string(), &holder, &note);
  ASSERT_TRUE(lock);
  EXPECT_NE(note.find("taking over the lock of " + dead + ": that process is gone"), std::string::npos) << note;
  EXPECT_EQ(Slurp(dir / "campaign.lock"), DirLock::ThisHolder() + "\n");
}

}  // namespace
}  // namespace heavesim::campaign
