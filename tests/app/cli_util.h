// Running the heavesim command from a test, as a user does: exit code and output.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace heavesim::testing {

namespace fs = std::filesystem;


struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// `env` is put before the command, e.g. "LD_DEBUG=files".
inline CommandResult Heavesim(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(HEAVESIM_BINARY) + " " + args + " 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe.get())) r.output += buffer.data();
  const int status = pclose(pipe.release());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string Scenario(const std::string& rel) { return std::string(HEAVESIM_SOURCE_DIR) + "/" + rel; }

}  // namespace heavesim::testing
