// SensorChannel: sample schedule, transport delay by interpolation in a bounded
// history, seeded noise, dropout. See sensors.h for the signal equation.
#include "sensors/sensors.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace heavesim {
namespace {

// sample instants are n / rate; t arrives as a sum or product of steps, so 0.03 may
// come as 0.029999999999999999. A tolerance of 1e-6 sample periods counts such a call
// as on the instant without ever merging two distinct instants.
constexpr double kInstantTolerance = 1e-6;

[[noreturn]] void Fail(const std::string& what, double got) {
  std::ostringstream os;
  os.precision(17);
  os << "SensorChannel: " << what << ", got " << got;
  throw std::invalid_argument(os.str());
}

}  // namespace

SensorChannel::SensorChannel(const SensorChannelParams& params, std::uint64_t stream_key)
    : params_(params), rng_(SplitMixStream::FromKey(stream_key)) {
  // validate at the edge; inside, the numbers are trusted
  if (!(params_.delay_s >= 0.0) || !std::isfinite(params_.delay_s))
    Fail("delay_s must be finite and >= 0", params_.delay_s);
  if (!(params_.noise_sigma >= 0.0) || !std::isfinite(params_.noise_sigma))
    Fail("noise_sigma must be finite and >= 0", params_.noise_sigma);
  max_delay_s_ = params_.delay_s;
  for (std::size_t i = 0; i < params_.delay_changes.size(); ++i) {
    const DelayChange& c = params_.delay_changes[i];
    if (!(c.delay_s >= 0.0) || !std::isfinite(c.delay_s))
      Fail("delay_changes[" + std::to_string(i) + "].delay_s must be finite and >= 0", c.delay_s);
    if (i > 0 && !(c.at_s >= params_.delay_changes[i - 1].at_s))
      Fail("delay_changes must be sorted by at_s; delay_changes[" + std::to_string(i) + "].at_s",
           c.at_s);
    max_delay_s_ = std::max(max_delay_s_, c.delay_s);
  }
  for (std::size_t i = 0; i < params_.dropouts.size(); ++i) {
    const Dropout& d = params_.dropouts[i];
    if (!(d.to_s >= d.from_s))
      Fail("dropouts[" + std::to_string(i) + "].to_s must be >= from_s (" +
               std::to_string(d.from_s) + ")",
           d.to_s);
  }
}

double SensorChannel::Gaussian() { return rng_.Gaussian(); }

double SensorChannel::DelayAt(double t_s) const {
  // the last change whose time has come wins (the list is sorted)
  double delay = params_.delay_s;
  for (const DelayChange& c : params_.delay_changes) {
    if (c.at_s > t_s) break;
    delay = c.delay_s;
  }
  return delay;
}

double SensorChannel::Measure(double t_s, double true_value) {
  // record the true value, then drop what no delay can reach any more: keep the last
  // entry at or before t - max_delay as the left end of the interpolation
  history_.emplace_back(t_s, true_value);
  const double oldest_needed_s = t_s - max_delay_s_;
  while (history_.size() >= 2 && history_[1].first <= oldest_needed_s) history_.pop_front();

  // is a sample instant due? (every call is one when rate <= 0)
  const double rate = params_.rate_hz;
  if (rate > 0.0) {
    if (t_s < next_sample_s_ - kInstantTolerance / rate) return held_;
    next_sample_s_ = (std::floor(t_s * rate + kInstantTolerance) + 1.0) / rate;
  }

  // the noise is drawn even when the sample is lost, so that the samples after a
  // dropout carry the same noise as in a run without it (a fault changes one thing)
  const double noise = Gaussian();
  for (const Dropout& d : params_.dropouts) {
    if (t_s >= d.from_s && t_s < d.to_s) {
      ++dropped_;
      return held_;
    }
  }

  // the true value d ago: linear interpolation between the fed values around it; the
  // oldest value before the history reaches back that far
  const double t_query = t_s - DelayAt(t_s);
  const auto after = std::upper_bound(
      history_.begin(), history_.end(), t_query,
      [](double t, const std::pair<double, double>& e) { return t < e.first; });
  double x;
  if (after == history_.begin()) {
    x = history_.front().second;
  } else if (after == history_.end()) {
    x = history_.back().second;
  } else {
    const auto before = after - 1;
    const double w = (t_query - before->first) / (after->first - before->first);
    x = before->second + w * (after->second - before->second);
  }
  held_ = x + params_.noise_sigma * noise;
  has_value_ = true;
  return held_;
}

}  // namespace heavesim
