// Statistics over seeds, for `heavesim compare --seeds` and `heavesim tune --seeds`
// (docs/comparisons.md): the seed range a user gives and the mean of a sample with its
// Student t interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace heavesim {

/// Seeds first..last, both included.
struct SeedRange {
  std::uint64_t first = 1, last = 1;
  std::uint64_t count() const { return last - first + 1; }
};

/// The most seeds one command runs: a range past it is a typo, not a study.
inline constexpr std::uint64_t kMaxSeeds = 10000;

/// "N" (seeds 1..N) or "a..b" (a <= b); nothing and `*error` set for anything else
/// (not an integer, N = 0, b < a, more than kMaxSeeds seeds).
std::optional<SeedRange> ParseSeedRange(const std::string& text, std::string* error);

/// A sample's mean with its two-sided Student t interval:
///   mean +/- t_{(1+confidence)/2, n-1} s / sqrt(n), s the sample standard deviation (n - 1).
/// With fewer than two values there is no interval (has_interval false, half_width 0).
struct MeanInterval {
  std::size_t n = 0;
  double mean = 0.0, stddev = 0.0, half_width = 0.0;
  bool has_interval = false;
  double low() const { return mean - half_width; }
  double high() const { return mean + half_width; }
};
MeanInterval StudentInterval(const std::vector<double>& sample, double confidence = 0.95);

/// t_{p, dof}: the Student t quantile (Boost.Math).
double StudentQuantile(double p, double dof);

}  // namespace heavesim
