// The sensor channel's sample schedule, delay, noise, dropout and memory bound.
#include "sensors/sensors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/random.h"

namespace heavesim {
namespace {

constexpr double kFeed_s = 1e-3;  // the channel is fed at 1 kHz, like the physics step

double Wave(double t) { return 0.8 * std::sin(1.3 * t) + 0.1 * t; }

TEST(SensorChannelTest, NoNoiseNoDelayReturnsTheInputAtSampleInstantsAndHolds) {
  // oracle: the input itself at t = n / 100 s (exact: no arithmetic on the value), and
  // the value of the last instant in between
  SensorChannelParams p;
  p.rate_hz = 100.0;
  SensorChannel ch(p, 1);
  double at_instant = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * kFeed_s;
    const double y = ch.Measure(t, Wave(t));
    if (k % 10 == 0) at_instant = Wave(t);
    ASSERT_EQ(y, at_instant) << "k = " << k;
  }
}

TEST(SensorChannelTest, SamplesAtItsOwnRate) {
  // oracle: counting. 37 Hz is not a divisor of the 1 kHz feed: in [0, 10) s there are
  // 370 instants n / 37, each taken at the first feed time at or after it
  SensorChannelParams p;
  p.rate_hz = 37.0;
  SensorChannel ch(p, 1);
  int samples = 0;
  double previous = -1.0;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * kFeed_s;
    const double y = ch.Measure(t, t);  // a ramp: the held value is the sample's time
    if (y != previous) {
      ++samples;
      const double n = std::floor(t * 37.0 + 1e-6);  // the instant just taken
      EXPECT_LT(t - n / 37.0, kFeed_s) << "sample at " << t << " late for instant " << n;
      previous = y;
    }
  }
  EXPECT_EQ(samples, 370);

  // rate <= 0: every call is a sample
  p.rate_hz = 0.0;
  SensorChannel every(p, 1);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(every.Measure(k * 0.0123, k), k);
}

TEST(SensorChannelTest, DelayOnARampReturnsTheRampDelayAgo) {
  // oracle: ramp(t - 0.2) = t - 0.2 (linear interpolation is exact on a ramp, 1e-12 is
  // round-off); before 0.2 s the oldest value, ramp(0) = 0. Fed at 1 kHz (delay on a
  // feed time) and at 30 Hz (delay between feed times).
  for (double feed_s : {kFeed_s, 1.0 / 30.0}) {
    SensorChannelParams p;
    p.rate_hz = 0.0;
    p.delay_s = 0.2;
    SensorChannel ch(p, 1);
    for (int k = 0; k * feed_s < 20.0; ++k) {
      const double t = k * feed_s;
      const double y = ch.Measure(t, 3.0 * t);
      ASSERT_NEAR(y, 3.0 * std::max(t - 0.2, 0.0), 1e-12) << "t = " << t;
    }
  }
}

TEST(SensorChannelTest, DelayStepChangeTakesEffectAtItsTime) {
  // oracle: ramp(t - d(t)) with d = 0 before 1 s, 0.3 from 1 s, 0.1 from 2 s
  SensorChannelParams p;
  p.rate_hz = 100.0;
  p.delay_changes = {{1.0, 0.3}, {2.0, 0.1}};
  SensorChannel ch(p, 1);
  for (int k = 0; k < 3000; k += 10) {  // fed on the sample instants only
    const double t = k * kFeed_s;
    const double d = k < 1000 ? 0.0 : (k < 2000 ? 0.3 : 0.1);
    ASSERT_NEAR(ch.Measure(t, t), t - d, 1e-12) << "t = " << t;
  }
}

TEST(SensorChannelTest, NoiseHasZeroMeanAndTheGivenStandardDeviation) {
  // oracle: the sampling distribution of N = 1e5 iid N(0, s^2) draws: mean within 4
  // standard errors s / sqrt(N), standard deviation within 4 s / sqrt(2 N), the share
  // within one sigma 0.682689 within 4 sqrt(q (1 - q) / N)
  const int n = 100000;
  const double sigma = 0.3;
  SensorChannelParams p;
  p.rate_hz = 0.0;
  p.noise_sigma = sigma;
  SensorChannel ch(p, 2024);
  double sum = 0.0, sum2 = 0.0;
  int inside = 0;
  for (int k = 0; k < n; ++k) {
    const double y = ch.Measure(k * kFeed_s, 5.0) - 5.0;
    sum += y;
    sum2 += y * y;
    inside += std::abs(y) < sigma;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 4.0 * sigma / std::sqrt(2.0 * n));
  const double q = 0.682689492137;
  EXPECT_NEAR(static_cast<double>(inside) / n, q, 4.0 * std::sqrt(q * (1 - q) / n));
}

TEST(SensorChannelTest, GeneratorMatchesTheSplitMix64Reference) {
  // oracle: the first outputs of the reference splitmix64.c (Vigna) from state 0
  std::uint64_t s = 0;
  EXPECT_EQ(SplitMix64Next(&s), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64Next(&s), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(SplitMix64Next(&s), 0x06c45d188009454fULL);
}

TEST(SensorChannelTest, GaussianMatchesAnIndependentImplementation) {
  // oracle: the same splitmix64 + top-53-bit + Box-Muller steps written in Python
  // (arbitrary-precision integers, math.log / math.cos), printed with float.hex(); bit
  // equality. A change of generator, bit selection or transform shows up here.
  std::uint64_t s = 0;
  EXPECT_EQ(StandardGaussian(&s), -0x1.cf9fb99cfab8fp-2);
  EXPECT_EQ(StandardGaussian(&s), 0x1.53470d1ebc1f2p+1);
  EXPECT_EQ(StandardGaussian(&s), -0x1.fa2a51dfe785cp-1);
}

std::vector<double> NoisyRun(std::uint64_t seed) {
  SensorChannelParams p;
  p.noise_sigma = 0.05;
  SensorChannel ch(p, seed);
  std::vector<double> out;
  for (int k = 0; k < 2000; ++k) out.push_back(ch.Measure(k * kFeed_s, Wave(k * kFeed_s)));
  return out;
}

TEST(SensorChannelTest, SameSeedSameSequenceDifferentSeedDifferent) {
  // oracle: bit equality (determinism); a different seed shares no sample value
  const std::vector<double> a = NoisyRun(7), b = NoisyRun(7), c = NoisyRun(8);
  EXPECT_EQ(a, b);
  int equal = 0;
  for (std::size_t i = 0; i < a.size(); ++i) equal += a[i] == c[i];
  EXPECT_EQ(equal, 0);
}

TEST(SensorChannelTest, DropoutHoldsTheLastValueAndCounts) {
  // oracle: the window [1.0, 1.5) s at 100 Hz holds 50 sample instants; the output in
  // it is the 0.99 s sample; after it the channel agrees bit for bit with a twin
  // without the dropout (the noise stream is not shifted by the fault)
  SensorChannelParams p;
  p.noise_sigma = 0.05;
  SensorChannel clean(p, 3);
  p.dropouts = {{1.0, 1.5}};
  SensorChannel faulty(p, 3);
  double before = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kFeed_s;
    const double y_clean = clean.Measure(t, Wave(t));
    const double y = faulty.Measure(t, Wave(t));
    if (k == 999) before = y;
    if (k >= 1000 && k < 1500) {
      ASSERT_EQ(y, before) << "t = " << t;
    } else {
      ASSERT_EQ(y, y_clean) << "t = " << t;
    }
  }
  EXPECT_EQ(faulty.dropped_samples(), 50);
  EXPECT_EQ(clean.dropped_samples(), 0);

  // a dropout from the start: nothing to hold yet
  p.dropouts = {{0.0, 0.1}};
  SensorChannel late(p, 3);
  EXPECT_EQ(late.Measure(0.0, 4.0), 0.0);
  EXPECT_FALSE(late.has_value());
}

TEST(SensorChannelTest, HistoryStaysBoundedOverAnHour) {
  // oracle: the history needs max delay x feed rate entries plus the two ends of the
  // interpolation: 0.5 s x 1 kHz + 2. Still exact at the end: ramp(t - 0.5).
  SensorChannelParams p;
  p.delay_s = 0.2;
  p.delay_changes = {{1800.0, 0.5}};
  SensorChannel ch(p, 1);
  std::size_t largest = 0;
  double y = 0.0, t = 0.0;
  for (long k = 0; k <= 3600000; ++k) {
    t = k * kFeed_s;
    y = ch.Measure(t, t);
    largest = std::max(largest, ch.history_size());
  }
  EXPECT_LE(largest, 502u);
  EXPECT_NEAR(y, t - 0.5, 1e-9);
}

TEST(SensorChannelTest, RejectsBadParametersWithTheValue) {
  SensorChannelParams p;
  p.delay_s = -0.1;
  try {
    SensorChannel ch(p, 1);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-0.1"), std::string::npos) << e.what();
  }
  p.delay_s = 0.0;
  p.delay_changes = {{2.0, 0.1}, {1.0, 0.1}};
  EXPECT_THROW(SensorChannel(p, 1), std::invalid_argument);
  p.delay_changes.clear();
  p.dropouts = {{2.0, 1.0}};
  EXPECT_THROW(SensorChannel(p, 1), std::invalid_argument);
  p.dropouts.clear();
  p.noise_sigma = -1.0;
  EXPECT_THROW(SensorChannel(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace heavesim
