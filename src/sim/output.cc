#include "sim/output.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace heavesim {

void EnsureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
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

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(partial + ": cannot open for writing");
    out << text;
    if (!out) throw std::runtime_error(partial + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename into place: " + ec.message());
}

void WriteJson(const std::string& path, const nlohmann::ordered_json& json) {
  WriteFileAtomically(path, json.dump(2) + "\n");
}

}  // namespace heavesim
