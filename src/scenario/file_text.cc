#include "scenario/file_text.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "common/random.h"

namespace heavesim::scenario_detail {

namespace fs = std::filesystem;

namespace {
// a scenario is a page of keys; anything bigger is the wrong file
constexpr std::uintmax_t kMaxFileBytes = 1u << 20;

}  // namespace

bool ReadFileText(const fs::path& path, std::string* text, std::string* why) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    *why = "file not found: " + path.string();
    return false;
  }
  if (!fs::is_regular_file(path, ec)) {
    *why = "not a regular file: " + path.string();
    return false;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    *why = "file too large for a scenario (" + std::to_string(size) + " bytes): " + path.string();
    return false;
  }
  // the size a file reports is not a bound (files of /proc report 0 and may never end):
  // read in blocks (some of /proc want multiples of 8 bytes) until one byte too many
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot read " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  constexpr size_t kBlock = 1 << 16;
  std::string buf;
  while (buf.size() <= kMaxFileBytes) {
    const size_t have = buf.size();
    buf.resize(have + kBlock);
    in.read(buf.data() + have, static_cast<std::streamsize>(kBlock));
    buf.resize(have + static_cast<size_t>(in.gcount()));
    if (!in) break;
  }
  if (in.bad()) {
    *why = "cannot read " + path.string() + ": " + std::strerror(errno);
    return false;
  }
  if (buf.size() > kMaxFileBytes) {
    *why = "file too large for a scenario (more than " + std::to_string(kMaxFileBytes) +
           " bytes): " + path.string();
    return false;
  }
  *text = std::move(buf);
  return true;
}

std::string Fnv1a64Hex(std::string_view bytes) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a64(bytes)));
  return hex;
}

}  // namespace heavesim::scenario_detail
