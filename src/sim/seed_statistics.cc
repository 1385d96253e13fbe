#include "sim/seed_statistics.h"

#include <charconv>
#include <cmath>

#include <boost/math/distributions/students_t.hpp>

namespace heavesim {

namespace {

bool ParseSeed(const std::string& text, std::uint64_t* out) {
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), *out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

std::optional<SeedRange> ParseSeedRange(const std::string& text, std::string* error) {
  const std::size_t dots = text.find("..");
  SeedRange r;
  if (dots == std::string::npos) {
    if (!ParseSeed(text, &r.last) || r.last == 0) {
      *error = "expected a count N >= 1 (seeds 1..N) or a range a..b of seeds, got '" + text + "'";
      return std::nullopt;
    }
    r.first = 1;
  } else if (!ParseSeed(text.substr(0, dots), &r.first) || !ParseSeed(text.substr(dots + 2), &r.last)) {
    *error = "expected a range a..b of non-negative integer seeds, got '" + text + "'";
    return std::nullopt;
  } else if (r.last < r.first) {
    *error = "the range " + text + " is empty: the last seed is below the first";
    return std::nullopt;
  }
  if (r.last - r.first >= kMaxSeeds) {
    *error = "'" + text + "' is more than " + std::to_string(kMaxSeeds) + " seeds";
    return std::nullopt;
  }
  return r;
}

double StudentQuantile(double p, double dof) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

MeanInterval StudentInterval(const std::vector<double>& sample, double confidence) {
  MeanInterval m;
  m.n = sample.size();
  if (m.n == 0) return m;
  double sum = 0.0;
  for (double v : sample) sum += v;
  m.mean = sum / double(m.n);
  if (m.n < 2) return m;
  // two passes: the deviations from the mean, not the raw squares, keep CE's ~1e2
  // values from cancelling
  double sq = 0.0;
  for (double v : sample) sq += (v - m.mean) * (v - m.mean);
  m.stddev = std::sqrt(sq / double(m.n - 1));
  m.half_width = StudentQuantile(0.5 + 0.5 * confidence, double(m.n - 1)) * m.stddev / std::sqrt(double(m.n));
  m.has_interval = true;
  return m;
}

}  // namespace heavesim
