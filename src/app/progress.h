// A one-line progress bar on stderr when stderr is a terminal; silent otherwise, so
// logs and CI output carry nothing extra.
#pragma once

#include <chrono>
#include <string>

namespace heavesim {

class ProgressBar {
 public:
  /// `unit` names what Update counts: "s" of simulated time, "runs", ...
  explicit ProgressBar(std::string label, std::string unit = "s");
  ~ProgressBar();
  void Update(double t_s, double duration_s);
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace heavesim
