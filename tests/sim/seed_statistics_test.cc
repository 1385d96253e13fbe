// The seed range of --seeds and the Student t interval of compare --seeds.
// Oracles: the printed t table (t_{0.975,n-1}), the two-pass sample deviation written
// out here, and the interval's coverage over many synthetic normal samples.
#include "sim/seed_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace heavesim {
namespace {

TEST(SeedRange, ACountIsSeedsOneToNAndARangeIsInclusive) {
  std::string error;
  const auto n = ParseSeedRange("3", &error);
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(n->first, 1u);
  EXPECT_EQ(n->last, 3u);
  EXPECT_EQ(n->count(), 3u);
  const auto r = ParseSeedRange("11..20", &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->first, 11u);
  EXPECT_EQ(r->count(), 10u);
  const auto one = ParseSeedRange("0..0", &error);
  ASSERT_TRUE(one) << error;
  EXPECT_EQ(one->count(), 1u);
}

TEST(SeedRange, RefusesWhatIsNotARange) {
  for (const char* bad : {"", "0", "-3", "abc", "3x", "5..2", "1..", "..4", "1...4", "1..20000", "2.5"}) {
    std::string error;
    EXPECT_FALSE(ParseSeedRange(bad, &error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
}

TEST(StudentInterval, HalfWidthIsTQuantileTimesDeviationOverRootN) {
  // t_{0.975, dof} from the printed table (e.g. Student's t table of any statistics text)
  const std::pair<int, double> kTable[] = {{1, 12.706}, {2, 4.303}, {4, 2.776}, {9, 2.262}, {29, 2.045}};
  for (const auto& [dof, t] : kTable) EXPECT_NEAR(StudentQuantile(0.975, dof), t, 5e-4) << dof;

  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(10);
  for (double& v : x) v = 95.0 + normal(rng);
  double mean = 0.0;
  for (double v : x) mean += v / 10.0;
  double sq = 0.0;
  for (double v : x) sq += (v - mean) * (v - mean);
  const double s = std::sqrt(sq / 9.0);
  const MeanInterval m = StudentInterval(x);
  ASSERT_TRUE(m.has_interval);
  EXPECT_EQ(m.n, 10u);
  EXPECT_NEAR(m.mean, mean, 1e-12);
  EXPECT_NEAR(m.stddev, s, 1e-12);
  EXPECT_NEAR(m.half_width, 2.262157 * s / std::sqrt(10.0), 1e-5);
  EXPECT_NEAR(m.low(), mean - m.half_width, 1e-12);
  EXPECT_NEAR(m.high(), mean + m.half_width, 1e-12);
}

TEST(StudentInterval, CoversTheTrueMeanNinetyFivePercentOfTheTime) {
  // 4000 samples of 5 normal draws with sigma 1: the 95 % interval holds the true mean in
  // 95 % of them; the binomial sd of the fraction is 0.34 %, so 93.5..96.5 % is 4.4 sd wide
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> normal(3.0, 1.0);
  int covered = 0;
  constexpr int kSamples = 4000;
  for (int i = 0; i < kSamples; ++i) {
    std::vector<double> x(5);
    for (double& v : x) v = normal(rng);
    const MeanInterval m = StudentInterval(x);
    if (m.low() <= 3.0 && 3.0 <= m.high()) ++covered;
  }
  const double fraction = double(covered) / kSamples;
  EXPECT_GT(fraction, 0.935);
  EXPECT_LT(fraction, 0.965);
  // the normal's 1.96 in place of t_{0.975,4} = 2.776 would cover far less: the test can tell
  std::mt19937_64 rng2(2026);
  std::normal_distribution<double> normal2(3.0, 1.0);
  int z_covered = 0;
  for (int i = 0; i < kSamples; ++i) {
    std::vector<double> x(5);
    for (double& v : x) v = normal2(rng2);
    const MeanInterval m = StudentInterval(x);
    const double z_half = m.half_width * 1.96 / StudentQuantile(0.975, 4);
    if (m.mean - z_half <= 3.0 && 3.0 <= m.mean + z_half) ++z_covered;
  }
  EXPECT_LT(double(z_covered) / kSamples, 0.91);
}

TEST(StudentInterval, OneValueHasAMeanAndNoInterval) {
  const MeanInterval m = StudentInterval({88.5});
  EXPECT_EQ(m.n, 1u);
  EXPECT_DOUBLE_EQ(m.mean, 88.5);
  EXPECT_FALSE(m.has_interval);
  EXPECT_FALSE(StudentInterval({}).has_interval);
}

}  // namespace
}  // namespace heavesim
