#include "campaign/dir_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/output.h"

namespace heavesim::campaign {

namespace {

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string ReadAll(int fd) {
  std::string text;
  char buf[256];
  for (off_t at = 0;;) {
    const ssize_t n = pread(fd, buf, sizeof buf, at);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

// what became of a holder that holds no lock: gone, or (pid reused) some other process
std::string Fate(const std::string& holder) {
  std::istringstream in(holder);
  std::string word, host;
  long pid = 0;
  if (!(in >> word >> pid >> word >> word >> host) || pid <= 0) return "no process holds it";
  if (host != HostName()) return "no process holds it (its host " + host + " released it)";
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return "that process is gone";
  // killed, and not yet reaped by its parent: gone too
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto close_paren = line.rfind(')');
  if (close_paren != std::string::npos && line.size() > close_paren + 2 && line[close_paren + 2] == 'Z')
    return "that process is gone";
  return "no process holds it (pid " + std::to_string(pid) + " is now another process)";
}

}  // namespace

std::string DirLock::ThisHolder() { return "pid " + std::to_string(getpid()) + " on host " + HostName(); }

std::optional<DirLock> DirLock::Take(const std::string& dir, std::string* holder, std::string* note) {
  const std::string path = (std::filesystem::path(dir) / "campaign.lock").string();
  // a holder that removes the file as we open it leaves us a lock on nothing: try again
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw WriteError(path, "cannot make the campaign's lock", errno);
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int why = errno;
      *holder = ReadAll(fd);
      close(fd);
      if (why != EWOULDBLOCK) throw WriteError(path, "cannot lock it", why);
      return std::nullopt;
    }
    struct stat held {}, named {};
    if (fstat(fd, &held) != 0 || stat(path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
        held.st_dev != named.st_dev) {
      close(fd);
      continue;
    }
    const std::string previous = ReadAll(fd);
    if (!previous.empty())
      *note = path + ": taking over the lock of " + previous + ": " + Fate(previous);
    const std::string me = ThisHolder() + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()) ||
        fsync(fd) != 0) {
      const int why = errno;
      close(fd);
      throw WriteError(path, "cannot write the campaign's lock", why);
    }
    return DirLock(fd, path);
  }
  *holder = "";  // the file kept changing under us: another campaign is starting
  return std::nullopt;
}

DirLock::DirLock(DirLock&& other) noexcept : fd_(other.fd_), path_(std::move(other.path_)) { other.fd_ = -1; }

DirLock::~DirLock() {
  if (fd_ < 0) return;
  unlink(path_.c_str());
  close(fd_);
}

}  // namespace heavesim::campaign
