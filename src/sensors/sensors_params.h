// The sensors block's parameters, with their defaults (scenarios/README.md, `sensors`):
// what the winch measures, and the faults every channel applies alike. Plain structs:
// the scenario loader fills them, the simulation loop makes SensorChannels from them.
#pragma once

#include <vector>

namespace heavesim {

/// A step change of a channel's delay at a given time (fault injection).
struct DelayChange {
  double at_s = 0.0;
  double delay_s = 0.0;

  bool operator==(const DelayChange&) const = default;
};

/// A time window in which the channel delivers nothing new (dropout).
struct Dropout {
  double from_s = 0.0;
  double to_s = 0.0;

  bool operator==(const Dropout&) const = default;
};

/// The winch's sensors (Cases 4-6: white noise on the measured reference).
struct SensorsParams {
  // white noise on the measured boom-tip heave dZ: sigma = max(noise_sigma_m,
  // noise_fraction * std of the passive run's dZ), the motion reference unit's "5 cm or
  // 5 %" (of the heave, not of the rope length the pay-out ramps)
  double noise_sigma_m = 0.0;
  double noise_fraction = 0.0;
  double angle_noise_sigma_deg = 0.0;  // on the swing angles
  double delay_s = 0.0;                // transport delay of every channel
  double rate_hz = 100.0;              // sample rate of every channel
  std::vector<Dropout> dropouts;           // no new samples: the controller holds the last
  std::vector<DelayChange> delay_changes;  // step changes of the delay

  bool operator==(const SensorsParams&) const = default;
};

/// The latency of the measured heave at the start of a run (delay changes are faults
/// that nothing downstream knows of), s.
inline double HeaveLatency(const SensorsParams& s) { return s.delay_s; }

}  // namespace heavesim
