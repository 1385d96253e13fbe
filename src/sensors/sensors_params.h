// The sensors block's parameters, with their defaults (scenarios/README.md, `sensors`):
// what the winch measures, and the faults every channel applies alike. Plain structs:
// the scenario loader fills them, the simulation loop makes SensorChannels from them.
#pragma once

#include <optional>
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

/// How the boom tip's heave is measured.
///   ideal: the true boom-tip z (plus the channel's delay and white noise)
///   mru:   a motion reference unit (src/sensors/mru.h): accelerometer and rate gyro
///          with bias, noise and latency, heave by double integration through a
///          high-pass filter
enum class HeaveModel { kIdeal, kMru };

/// What the MRU's heave output is.
///   high_pass:  the double integral through the high-pass, HP_n(s) / s^2 of the
///               accelerometer: the band's heave with HP_n's phase lead
///   gnss_aided: the complementary filter of the accelerometer and a GNSS height,
///               HP_n(s) / s^2 of the one plus (1 - HP_n(s)) of the other: the true heave
///               with neither gain nor phase error, plus the GNSS noise through 1 - HP_n
enum class MruHeaveOutput { kHighPass, kGnssAided };

/// A motion reference unit at the hull's centre of gravity. The defaults are a chosen
/// typical unit (scenarios/README.md, `sensors.heave.mru`).
struct MruParams {
  double rate_hz = 100.0;                    // sampling of both sensors
  double latency_s = 0.005;                  // from the motion to the heave output
  int filter_order = 3;                      // Butterworth high-pass, n >= 2
  double filter_corner_period_s = 20.0;      // 2 pi / its corner frequency
  double accelerometer_noise_sigma_mps2 = 0.01;  // white, per sample
  double accelerometer_bias_mps2 = 0.001;
  double gyro_noise_sigma_rad_s = 0.001;     // white, per sample
  double gyro_bias_rad_s = 1e-4;
  MruHeaveOutput heave_output = MruHeaveOutput::kHighPass;
  // gnss_aided: the GNSS height at the MRU's point, sampled and held, white noise per sample
  double gnss_rate_hz = 10.0;
  double gnss_noise_sigma_m = 0.02;

  bool operator==(const MruParams&) const = default;
};

/// The winch's sensors (Cases 4-6: white noise on the measured heave dZ).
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
  HeaveModel heave_model = HeaveModel::kIdeal;
  MruParams mru;
  // the swing-angle sensor (a load tracker): its own noise, rad (unset: the one of
  // angle_noise_sigma_deg), and its delay on top of delay_s
  std::optional<double> swing_noise_sigma_rad;
  double swing_delay_s = 0.0;

  bool operator==(const SensorsParams&) const = default;
};

/// The latency of the measured heave at the start of a run (delay changes are faults
/// that nothing downstream knows of), s.
inline double HeaveLatency(const SensorsParams& s) {
  return s.delay_s + (s.heave_model == HeaveModel::kMru ? s.mru.latency_s : 0.0);
}

}  // namespace heavesim
