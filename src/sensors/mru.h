// Motion reference unit (MRU): what a real one at the hull's centre of gravity reports.
//   inputs:  the true vertical acceleration a_z(t) of its mounting point, m/s^2, and the
//            hull's body rates about x and y (roll, pitch), rad/s
//   sensors: sampled at rate_hz, each sample the mean of the inputs fed since the last
//            one (anti-aliasing) plus bias and noise:  a_m = a_z + b_a + sigma_a w,
//            omega_m = omega + b_g + sigma_g w   (w ~ N(0, 1) iid, b constant)
//   heave:   h = G_2(s) a_m,   G_r(s) = HP_n(s) / s^r,   HP_n(s) = s^n / B_n(s / w_c)
//   angles:  phi, theta = G_1(s) omega_m
//   aided:   heave_output gnss_aided: h = G_2(s) a_m + (1 - HP_n(s)) z_g, z_g the GNSS
//            height sampled at gnss_rate_hz (held) plus sigma_g w; for a_m = s^2 z and
//            z_g = z, h = HP_n z + (1 - HP_n) z = z: the complementary filter of J.-M.
//            Godhavn, "High quality heave measurements based on GPS RTK and
//            accelerometer technology", OCEANS 2000, as in GNSS-aided MRUs
// HP_n is the Butterworth high-pass of order n and corner w_c = 2 pi / corner period:
// the double (single) integration's drift is filtered away with the wave band kept, so
// heave and angles follow the true ones through HP_n(j w) (MruTransfer; docs/sensors.md
// tabulates its gain and phase). G_r is one proper filter for n >= r: a constant bias
// then leaves no drift, and for the heave (r = 2) at n >= 3 no offset either; n = 2
// leaves b_a / w_c^2. The output's latency is applied downstream by the heave channel
// (a delay commutes with a linear filter), so it is not in this class.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include "common/random.h"
#include "common/state_archive.h"
#include "sensors/sensors_params.h"

namespace heavesim {

/// HP_n(j w) of the MRU's filter: the measured heave (or angle) over the true one.
std::complex<double> MruTransfer(int order, double corner_period_s, double w_rad_s);

/// G_r(s) = HP_n(s) / s^r = s^(n - r) / prod_k (s - w_c p_k), r = `integrations`, as a
/// cascade of first- and second-order sections, each discretised by the bilinear
/// transform at period dt_s. Throws std::invalid_argument unless 0 <= r <= n <= 8.
class IntegratingHighPass {
 public:
  IntegratingHighPass(int order, double corner_period_s, int integrations, double dt_s);
  double Step(double x);
  void SaveState(StateWriter& out) const;
  void LoadState(StateReader& in);

 private:
  struct Section {
    double b[3] = {0, 0, 0};
    double a[3] = {1, 0, 0};  // a[0] = 1
    double z[2] = {0, 0};     // transposed direct form II
  };
  std::vector<Section> sections_;
};

struct MruMotion {
  double vertical_acceleration_mps2 = 0.0;
  double roll_rate_rad_s = 0.0;   // body x
  double pitch_rate_rad_s = 0.0;  // body y
  double vertical_position_m = 0.0;  // the height the GNSS measures, from the mounting's, up
};

struct MruReading {
  double heave_m = 0.0;    // from the mean, up
  double roll_rad = 0.0;   // rotation about body x from the mean attitude
  double pitch_rad = 0.0;  // about body y
};

class Mru {
 public:
  /// Throws std::invalid_argument naming a bad parameter. The keys seed the
  /// accelerometer's, the gyro's and the GNSS's noise (StreamKey of common/random.h).
  Mru(const MruParams& params, std::uint64_t accelerometer_key, std::uint64_t gyro_key, std::uint64_t gnss_key = 3);
  /// Feeds the true motion at t (every physics step, t increasing); returns the last
  /// sample's reading (held between samples).
  MruReading Measure(double t_s, const MruMotion& motion);
  void SaveState(StateWriter& out) const;
  void LoadState(StateReader& in);

 private:
  MruParams params_;
  SplitMixStream accelerometer_rng_, gyro_rng_, gnss_rng_;
  IntegratingHighPass heave_, roll_, pitch_;
  IntegratingHighPass gnss_high_pass_;  // HP_n of the GNSS height (gnss_aided)
  double next_gnss_s_ = -1e300;
  double gnss_height_m_ = 0.0;  // the last GNSS sample, held
  double next_sample_s_ = -1e300;
  double sum_[3] = {0.0, 0.0, 0.0};  // the inputs fed since the last sample
  long summed_ = 0;
  MruReading reading_;
};

}  // namespace heavesim
