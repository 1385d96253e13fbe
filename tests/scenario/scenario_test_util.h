// Helpers shared by the scenario tests: loading inline YAML, formatted diagnostics, and
// a scratch folder for the tests that need files on disk (extends, meshes, plugins).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"

namespace heavesim::testing_util {

inline std::vector<std::string> Messages(const ScenarioLoad& load) {
  std::vector<std::string> out;
  for (const Diagnostic& d : load.errors) out.push_back(d.Format());
  return out;
}

/// All messages on one line each, for failure output.
inline std::string Joined(const ScenarioLoad& load) {
  std::string out;
  for (const std::string& m : Messages(load)) out += m + "\n";
  return out;
}

/// The scenario of `yaml` (loaded as `path`), expecting no errors.
inline Scenario MustLoad(const std::string& yaml, const std::string& path = "test.yaml",
                         const std::vector<std::string>& overrides = {}) {
  const ScenarioLoad load = LoadScenarioFromString(yaml, path, overrides);
  EXPECT_TRUE(load.ok()) << Joined(load);
  return load.scenario.value_or(Scenario{});
}

/// The formatted errors of `yaml` (loaded as case.yaml), expecting some.
inline std::vector<std::string> ErrorsOf(const std::string& yaml,
                                         const std::vector<std::string>& overrides = {}) {
  const ScenarioLoad load = LoadScenarioFromString(yaml, "case.yaml", overrides);
  EXPECT_FALSE(load.ok());
  EXPECT_FALSE(load.scenario.has_value());
  return Messages(load);
}

/// The one error of `yaml`, formatted.
inline std::string OnlyError(const std::string& yaml,
                             const std::vector<std::string>& overrides = {}) {
  const std::vector<std::string> errors = ErrorsOf(yaml, overrides);
  EXPECT_EQ(errors.size(), 1u) << ::testing::PrintToString(errors);
  return errors.empty() ? std::string() : errors.front();
}

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

/// A fresh folder under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "heavesim_scenario_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  /// Writes `text` to `relative` (creating folders) and returns the full path.
  std::string Write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

/// An OBJ of the closed box L x B x D, bottom at z = 0 about the centreline, counter-
/// clockwise from outside; `skip` leaves that triangle (0..11) out, opening the box.
inline std::string BoxObj(double length_m, double beam_m, double depth_m, int skip = -1) {
  std::string text;
  for (int i = 0; i < 8; ++i)
    text += "v " + std::to_string((i & 1 ? 0.5 : -0.5) * length_m) + " " +
            std::to_string((i & 2 ? 0.5 : -0.5) * beam_m) + " " + std::to_string(i & 4 ? depth_m : 0.0) + "\n";
  const int faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                            {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  for (int f = 0; f < 12; ++f)
    if (f != skip)
      text += "f " + std::to_string(faces[f][0] + 1) + " " + std::to_string(faces[f][1] + 1) + " " +
              std::to_string(faces[f][2] + 1) + "\n";
  return text;
}

}  // namespace heavesim::testing_util
