// The lock on a campaign's output directory: DIR/campaign.lock, held with flock(2) for
// as long as the campaign runs and naming its holder ("pid 1234 on host node7"). Two
// campaigns in one directory would run the same cases twice and write the tables over
// each other; the second is refused with the holder's name. The kernel (or the NFS lock
// manager) drops a flock when its process dies, so a lock file that no process holds is
// a campaign that died: the next one takes it over and says whose it was.
#pragma once

#include <optional>
#include <string>

namespace heavesim::campaign {

class DirLock {
 public:
  /// Takes DIR/campaign.lock. Nothing, with *holder as the lock file names it (empty:
  /// not named yet), when another process holds it; *note says whose stale lock was
  /// taken over. Throws WriteError (sim/output.h) when the lock file cannot be made (a
  /// read-only directory).
  static std::optional<DirLock> Take(const std::string& dir, std::string* holder, std::string* note);

  /// "pid 1234 on host node7": what the lock file says of this process.
  static std::string ThisHolder();

  DirLock(DirLock&& other) noexcept;
  DirLock& operator=(DirLock&&) = delete;
  DirLock(const DirLock&) = delete;
  ~DirLock();  // removes the file, then releases it

 private:
  DirLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
};

/// The environment variable through which a campaign hands its lock to the reduce job it
/// submits (campaign.cc): a reduce whose variable names the holder runs under its lock.
inline constexpr const char* kLockHolderVariable = "HEAVESIM_CAMPAIGN_LOCK_HOLDER";

}  // namespace heavesim::campaign
