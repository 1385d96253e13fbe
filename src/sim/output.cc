#include "sim/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace heavesim {

void EnsureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WriteError(dir, "cannot create directory", ec.value());
}

std::string SafeName(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  // no leading dot: neither "." nor ".." nor a hidden file
  while (!out.empty() && out.front() == '.') out.front() = '_';
  return out.empty() ? "scenario" : out;
}

bool NonEmptyDirectory(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return false;
  if (!std::filesystem::is_directory(dir, ec)) return true;  // a file in the way counts too
  return std::filesystem::directory_iterator(dir, ec) != std::filesystem::directory_iterator();
}

WriteError::WriteError(const std::string& path, const std::string& what, int error_number)
    : std::runtime_error(path + ": " + what + ": " + std::strerror(error_number)), error_number_(error_number) {}

int WriteError::exit_code() const {
  switch (error_number_) {
    case EACCES: case EPERM: case EROFS: case ENOTDIR: case EISDIR: case ENOENT: case ENAMETOOLONG: case ELOOP:
      return 2;
    default:
      return kExitNumericalFault;
  }
}

namespace {

// closes on every path out; a close that fails after the data went out is reported
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void SyncDirectory(const std::filesystem::path& dir) {
  Fd d{::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (d.fd < 0) throw WriteError(dir.string(), "cannot open the directory to sync it", errno);
  // a file system that cannot sync a directory (EINVAL) has nothing more to offer
  if (::fsync(d.fd) != 0 && errno != EINVAL) throw WriteError(dir.string(), "cannot sync the directory", errno);
}

void WriteWhole(const std::string& partial, const std::string& text, Durability durability) {
  Fd f{::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
  if (f.fd < 0) throw WriteError(partial, "cannot open for writing", errno);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(f.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw WriteError(partial, "write failed", errno);
    done += static_cast<std::size_t>(n);
  }
  if (durability == Durability::kSynced && ::fsync(f.fd) != 0) throw WriteError(partial, "cannot sync", errno);
  const int fd = f.fd;
  f.fd = -1;
  // NFS and others report a failed write-back only here
  if (::close(fd) != 0) throw WriteError(partial, "close failed", errno);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text, Durability durability) {
  const std::string partial = path + ".partial";
  try {
    WriteWhole(partial, text, durability);
  } catch (const WriteError&) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw WriteError(path, "cannot rename into place", error_number);
  }
  if (durability == Durability::kSynced) SyncDirectory(std::filesystem::path(path).parent_path());
}

void WriteJson(const std::string& path, const nlohmann::ordered_json& json, Durability durability) {
  WriteFileAtomically(path, json.dump(2) + "\n", durability);
}

}  // namespace heavesim
