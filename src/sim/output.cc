#include "sim/output.h"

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
