// The motion reference unit (src/sensors/mru.h): its heave and angles against the
// filter's transfer function HP_n(j w), and what a constant bias leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include "sensors/mru.h"

namespace heavesim {
namespace {

constexpr double kPi = std::numbers::pi;

MruParams Noiseless(int order = 3, double corner_period_s = 20.0) {
  MruParams p;
  p.filter_order = order;
  p.filter_corner_period_s = corner_period_s;
  p.accelerometer_noise_sigma_mps2 = p.accelerometer_bias_mps2 = 0.0;
  p.gyro_noise_sigma_rad_s = p.gyro_bias_rad_s = 0.0;
  return p;
}

// amplitude and phase of y against sin(w t), by least squares on [from, to) at the
// MRU's own sample instants (no hold between them)
struct Fit {
  double amplitude = 0.0, phase_rad = 0.0;
};

template <class F>
Fit FitSine(const MruParams& p, double w, double from_s, double to_s, F reading) {
  Mru mru(p, 1, 2);
  Eigen::MatrixXd A;
  Eigen::VectorXd y;
  const long n0 = std::lround(from_s * p.rate_hz), n1 = std::lround(to_s * p.rate_hz);
  A.resize(n1 - n0, 3);
  y.resize(n1 - n0);
  for (long k = 0; k < n1; ++k) {
    const double t = double(k) / p.rate_hz;
    // a heave of 1 m: a = -w^2 sin(w t); a roll (and pitch) of 1 rad: rate = w cos(w t)
    const MruReading r =
        mru.Measure(t, {-w * w * std::sin(w * t), w * std::cos(w * t), w * std::cos(w * t), std::sin(w * t)});
    if (k < n0) continue;
    A.row(k - n0) << std::sin(w * t), std::cos(w * t), 1.0;
    y[k - n0] = reading(r);
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  return {std::hypot(c[0], c[1]), std::atan2(c[1], c[0])};
}

TEST(MruTest, HeaveAndAnglesFollowTheHighPassTransferFunction) {
  // oracle: HP_3(j w) of the analog Butterworth filter at 1/(20 s) (MruTransfer). The
  // discrete filter departs from it by the bilinear transform's frequency warping,
  // (w dt)^2 / 12 < 2e-5 at 4 s, so the tolerance is 1e-3 in gain and 0.05 deg in phase;
  // the fit starts after 20 corner periods, when the start's transient is below 1e-6
  const MruParams p = Noiseless();
  for (double period_s : {4.0, 7.57, 12.0, 20.0}) {
    const double w = 2 * kPi / period_s;
    const std::complex<double> h = MruTransfer(3, 20.0, w);
    const double to_s = 400.0 + 10 * period_s;
    const Fit heave = FitSine(p, w, 400.0, to_s, [](const MruReading& r) { return r.heave_m; });
    const Fit roll = FitSine(p, w, 400.0, to_s, [](const MruReading& r) { return r.roll_rad; });
    const Fit pitch = FitSine(p, w, 400.0, to_s, [](const MruReading& r) { return r.pitch_rad; });
    std::printf("[ info ] T = %5.2f s: |H| %.5f, heave %.5f, roll %.5f; arg H %+7.3f deg, heave %+7.3f\n",
                period_s, std::abs(h), heave.amplitude, roll.amplitude, std::arg(h) * 180 / kPi,
                heave.phase_rad * 180 / kPi);
    for (const Fit& f : {heave, roll, pitch}) {
      EXPECT_NEAR(f.amplitude, std::abs(h), 1e-3) << period_s;
      EXPECT_NEAR(std::remainder(f.phase_rad - std::arg(h), 2 * kPi) * 180 / kPi, 0.0, 0.05) << period_s;
    }
  }
}

TEST(MruTest, GnssAidedHeaveFollowsTheComplementaryTransferFunction) {
  // oracle: h = HP_n z + (1 - HP_n) Z z, Z the GNSS's sample-and-hold seen at the MRU's
  // instants: the held sample is i MRU periods old at the i-th instant after it, i = 0 ..
  // N - 1 (N = MRU rate / GNSS rate), so at w its fundamental is Z = (1/N) sum_i
  // e^(-j w i dt). N = 1 gives h = z exactly (gain 1, phase 0); at the default 10 Hz
  // the hold's mean delay of 45 ms passes through 1 - HP_n only. Tolerances as above.
  for (const double gnss_hz : {100.0, 10.0}) {
    MruParams p = Noiseless();
    p.heave_output = MruHeaveOutput::kGnssAided;
    p.gnss_noise_sigma_m = 0.0;
    p.gnss_rate_hz = gnss_hz;
    const int hold = int(std::lround(p.rate_hz / gnss_hz));
    for (double period_s : {4.0, 7.57, 12.0, 20.0}) {
      const double w = 2 * kPi / period_s;
      const std::complex<double> hp = MruTransfer(3, 20.0, w);
      std::complex<double> z = 0.0;
      for (int i = 0; i < hold; ++i) z += std::polar(1.0 / hold, -w * i / p.rate_hz);
      const std::complex<double> h = hp + (1.0 - hp) * z;
      const Fit heave = FitSine(p, w, 400.0, 400.0 + 10 * period_s, [](const MruReading& r) { return r.heave_m; });
      std::printf("[ info ] GNSS %3.0f Hz, T = %5.2f s: |H| %.5f, heave %.5f; arg H %+7.3f deg, heave %+7.3f\n", gnss_hz,
                  period_s, std::abs(h), heave.amplitude, std::arg(h) * 180 / kPi, heave.phase_rad * 180 / kPi);
      EXPECT_NEAR(heave.amplitude, std::abs(h), 1e-3) << gnss_hz << " Hz, " << period_s << " s";
      EXPECT_NEAR(std::remainder(heave.phase_rad - std::arg(h), 2 * kPi) * 180 / kPi, 0.0, 0.05) << period_s;
      if (hold == 1) EXPECT_NEAR(std::abs(h - 1.0), 0.0, 1e-12);
    }
  }
}

TEST(MruTest, TheTransferFunctionIsAButterworthHighPass) {
  // oracle: the Butterworth magnitude |HP_n(j w)|^2 = 1 / (1 + (w_c / w)^(2n)), and at
  // the corner n x 45 deg of phase lead
  for (int n : {2, 3, 4}) {
    for (double period_s : {4.0, 10.0, 20.0, 60.0}) {
      const double ratio = period_s / 20.0;
      EXPECT_NEAR(std::abs(MruTransfer(n, 20.0, 2 * kPi / period_s)), 1.0 / std::sqrt(1.0 + std::pow(ratio, 2 * n)),
                  1e-12);
    }
    EXPECT_NEAR(std::remainder(std::arg(MruTransfer(n, 20.0, 2 * kPi / 20.0)) - n * kPi / 4, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(MruTest, AnAccelerometerBiasLeavesNoHeaveAtOrderThreeAndAFixedOffsetAtTwo) {
  // oracle: the DC gain of HP_n(s) / s^2, 0 for n >= 3 and 1 / w_c^2 for n = 2
  for (int order : {2, 3}) {
    MruParams p = Noiseless(order);
    p.accelerometer_bias_mps2 = 0.01;
    Mru mru(p, 1, 2);
    MruReading r;
    for (long k = 0; k <= 100 * 1000; ++k) r = mru.Measure(k / 100.0, {});
    const double wc = 2 * kPi / 20.0;
    const double expected = order == 2 ? 0.01 / (wc * wc) : 0.0;
    EXPECT_NEAR(r.heave_m, expected, 1e-4 + 1e-3 * expected) << order;
  }
}

TEST(MruTest, NoiseIsSeededAndSampledAtTheUnitsRate) {
  MruParams p;  // the defaults: noise and bias on both sensors
  Mru a(p, 7, 8), b(p, 7, 8), c(p, 9, 8);
  double diff_ab = 0.0, diff_ac = 0.0;
  MruReading held;
  for (long k = 0; k < 20000; ++k) {
    const double t = k / 1000.0;  // fed at 1 kHz, sampled at 100 Hz
    const MruReading ra = a.Measure(t, {}), rb = b.Measure(t, {}), rc = c.Measure(t, {});
    diff_ab += std::abs(ra.heave_m - rb.heave_m);
    diff_ac += std::abs(ra.heave_m - rc.heave_m);
    if (k % 10 != 0) EXPECT_EQ(ra.heave_m, held.heave_m) << k;  // held between samples
    held = ra;
  }
  EXPECT_EQ(diff_ab, 0.0);
  EXPECT_GT(diff_ac, 0.0);
}

TEST(MruTest, BadParametersAreRefusedByName) {
  MruParams p;
  p.filter_order = 1;
  EXPECT_THROW(Mru(p, 1, 2), std::invalid_argument);
  p = MruParams{};
  p.accelerometer_noise_sigma_mps2 = -1.0;
  try {
    Mru m(p, 1, 2);
    ADD_FAILURE() << "accepted a negative sigma";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accelerometer_noise_sigma_mps2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(IntegratingHighPass(3, 0.0, 2, 0.01), std::invalid_argument);
  EXPECT_THROW(IntegratingHighPass(3, 20.0, 4, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace heavesim
