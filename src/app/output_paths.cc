#include "app/output_paths.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace heavesim {

namespace fs = std::filesystem;

namespace {

fs::path Normal(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal();
}

// the path without a trailing separator ("runs/a/" names the folder runs/a)
fs::path WithoutTrailingSlash(fs::path p) {
  while (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

}  // namespace

std::string OutputDirectoryFault(const std::string& dir) {
  if (dir.empty()) return "an empty path";
  const fs::path target = WithoutTrailingSlash(Normal(dir));
  // the nearest part of the path that exists must be a directory we may write in
  for (fs::path p = target;; p = p.parent_path()) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st)) {
        if (p == target) return dir + " is a file, not a directory";
        return dir + ": " + p.string() + " is a file, not a directory";
      }
      if (::access(p.c_str(), W_OK | X_OK) != 0) {
        const std::string why = std::strerror(errno);
        if (p == target) return dir + " is not writable (" + why + ")";
        return dir + ": cannot make it in " + p.string() + " (not writable: " + why + ")";
      }
      return {};
    }
    if (p == p.parent_path() || p.empty()) return {};
  }
}

std::string OutputFileFault(const std::string& file, const std::string& made_dir) {
  if (file.empty()) return "an empty path";
  const fs::path target = Normal(file);
  if (!target.has_filename()) return file + " names a directory; give a file name";
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) return file + " is a directory; give a file name in it";
  if (fs::exists(st) && !fs::is_regular_file(st)) return file + " is not a regular file";
  const fs::path folder = target.parent_path();
  if (!made_dir.empty() && WithoutTrailingSlash(Normal(made_dir)) == target)
    return file + " is the output directory; give a file name";
  if (!made_dir.empty() && WithoutTrailingSlash(Normal(made_dir)) == folder) return {};
  const fs::file_status folder_st = fs::status(folder, ec);
  if (!fs::exists(folder_st)) return file + ": the directory " + folder.string() + " does not exist";
  if (!fs::is_directory(folder_st)) return file + ": " + folder.string() + " is a file, not a directory";
  if (::access(folder.c_str(), W_OK | X_OK) != 0) return file + ": the directory " + folder.string() + " is not writable";
  return {};
}

}  // namespace heavesim
