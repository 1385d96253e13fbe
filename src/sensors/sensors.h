// Sensors: what the hardware measures of a true signal. A channel samples at its own
// rate, reports what it sampled `delay_s` ago (a transport delay), adds seeded white
// Gaussian noise, and may drop out (then the last good value is held).
//   input: true value at time t   output: measured value (held between samples)
//   y(t_n) = x(t_n - d(t_n)) + sigma * w_n,   t_n = n / rate_hz,  w_n ~ N(0, 1) iid
// x between fed times is linearly interpolated; before the first fed value is d old,
// the oldest fed value stands in. Dropout windows are [from_s, to_s).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "common/random.h"
#include "common/state_archive.h"
#include "sensors/sensors_params.h"

namespace heavesim {

struct SensorChannelParams {
  double rate_hz = 100.0;     // sampling rate; <= 0 samples every call
  double delay_s = 0.0;       // transport delay
  double noise_sigma = 0.0;   // standard deviation of the white noise, channel units
  std::vector<DelayChange> delay_changes;  // sorted by at_s
  std::vector<Dropout> dropouts;
};

class SensorChannel {
 public:
  /// Throws std::invalid_argument on a negative delay or sigma, unsorted delay changes
  /// or a dropout that ends before it starts (the message names the value).
  /// `stream_key` seeds the channel's noise: StreamKey(scenario seed, channel's stream name)
  /// of common/random.h.
  SensorChannel(const SensorChannelParams& params, std::uint64_t stream_key);
  /// Feeds the true value at time t (called every physics or control step, t
  /// increasing) and returns the measurement available at t.
  double Measure(double t_s, double true_value);
  double last() const { return held_; }
  long dropped_samples() const { return dropped_; }
  /// False until the first sample outside a dropout (until then last() is 0).
  bool has_value() const { return has_value_; }
  /// Fed (time, value) pairs kept for the delay; bounded by max delay x feed rate + 2.
  std::size_t history_size() const { return history_.size(); }
  /// Changes the noise level (the MRU's "5 cm or 5 %" needs the signal's size first).
  void set_noise_sigma(double sigma) { params_.noise_sigma = sigma; }
  /// What Measure changes (sample clock, delay history, held value, random stream).
  void SaveState(StateWriter& out) const {
    out.Put(params_.noise_sigma);
    out.Put(rng_);
    out.Put(next_sample_s_);
    out.PutDeque(history_);
    out.Put(held_);
    out.Put(has_value_);
    out.Put(dropped_);
  }
  void LoadState(StateReader& in) {
    const double noise_sigma = in.Get<double>();
    in.Get(rng_);
    const double next_sample_s = in.Get<double>();
    if (!(noise_sigma >= 0.0 && std::isfinite(noise_sigma)) || !std::isfinite(next_sample_s))
      throw StateError("checkpoint state: a sensor's noise or next sample time is not finite");
    params_.noise_sigma = noise_sigma;
    next_sample_s_ = next_sample_s;
    std::deque<std::pair<double, double>> history;
    in.GetDeque(history);
    for (const auto& [t, v] : history)
      if (!std::isfinite(t) || !std::isfinite(v)) throw StateError("checkpoint state: a sensor's history is not finite");
    // the delay's interpolation searches the history by time: it must be in order
    for (std::size_t i = 1; i < history.size(); ++i)
      if (!(history[i - 1].first <= history[i].first)) throw StateError("checkpoint state: a sensor's history is out of order");
    history_ = std::move(history);
    in.Get(held_);
    if (!std::isfinite(held_)) throw StateError("checkpoint state: a sensor's held value is not finite");
    in.Get(has_value_);
    dropped_ = in.GetIndex<long>(0, std::numeric_limits<long>::max(), "a sensor's dropped sample count");
  }

 private:
  double Gaussian();
  double DelayAt(double t_s) const;
  SensorChannelParams params_;
  double max_delay_s_ = 0.0;  // the largest delay the channel will ever apply
  SplitMixStream rng_;        // the noise: splitmix64 + Box-Muller (common/random.h)
  double next_sample_s_ = -1e300;
  std::deque<std::pair<double, double>> history_;  // (time, true value), for the delay
  double held_ = 0.0;
  bool has_value_ = false;
  long dropped_ = 0;
};

}  // namespace heavesim
