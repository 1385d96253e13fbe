// The oracle predictor: anchored on the measurement, the record read ahead, shifted by a
// smoothed offset.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kT = 0.01;  // control period, s

std::vector<double> Record(int n) {
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i)
    r[i] = 20.0 + 1.1 * std::sin(2 * std::numbers::pi * i * kT / 7.57);
  return r;
}

TEST(OraclePredictorTest, ReturnsTheRecordedFutureWhenTheMeasurementIsTheRecord) {
  // oracle: the record itself, bit for bit (offset 0), and its last value past its end
  const std::vector<double> r = Record(3000);
  auto pred = MakeOraclePredictor(r, kT);
  EXPECT_STREQ(pred->name(), "oracle");
  std::vector<double> out(51);
  for (int k = 0; k < 3000; ++k) {
    pred->Observe(k * kT, r[k]);
    pred->Predict(50, out.data());
    for (int i = 0; i <= 50; ++i) ASSERT_EQ(out[i], r[std::min(k + i, 2999)]) << k << " " << i;
  }
}

TEST(OraclePredictorTest, OffsetFollowsAConstantBias) {
  // oracle: record + 0.7 over the whole horizon from the first step (the first
  // observation sets the offset); 1e-12 is the round-off of (r + b) - r
  const std::vector<double> r = Record(2000);
  auto pred = MakeOraclePredictor(r, kT);
  std::vector<double> out(31);
  for (int k = 0; k < 1900; ++k) {
    pred->Observe(k * kT, r[k] + 0.7);
    pred->Predict(30, out.data());
    for (int i = 0; i <= 30; ++i) ASSERT_NEAR(out[i], r[k + i] + 0.7, 1e-12);
  }
}

TEST(OraclePredictorTest, PreviewStartsAtTheMeasurement) {
  // oracle: preview[0] is the measured reference itself, whatever the record says and
  // however noisy the measurement; 1e-12 is the round-off of r + o + (y - r - o)
  const std::vector<double> r = Record(2000);
  auto pred = MakeOraclePredictor(r, kT);
  std::mt19937_64 gen(3);
  std::vector<double> out(31);
  for (int k = 0; k < 1500; ++k) {
    const double y = r[k] + 0.3 * std::sin(0.01 * k) + 0.05 * ((gen() >> 11) * 0x1.0p-53 - 0.5);
    pred->Observe(k * kT, y);
    pred->Predict(30, out.data());
    ASSERT_NEAR(out[0], y, 1e-12) << k;
  }
}

TEST(OraclePredictorTest, ABiasStepDecaysWithTheFilterTimeConstant) {
  // oracle: after a step b at N = 0 the offset filter gives o(N) = b (1 - (tau / (tau +
  // T))^N), tau = 1 s, and the preview i steps ahead is r + o + (b - o) lambda^i with
  // lambda = e^{-T / tau}; tolerance 1e-12 (round-off)
  const std::vector<double> r = Record(3000);
  auto pred = MakeOraclePredictor(r, kT);
  pred->Observe(0.0, r[0]);
  std::vector<double> out(201);
  for (int n = 1; n <= 500; ++n) {
    pred->Observe(n * kT, r[n] + 0.4);
    pred->Predict(200, out.data());
    const double o = 0.4 * (1.0 - std::pow(1.0 / (1.0 + kT), n));
    for (int i : {0, 1, 50, 200})
      ASSERT_NEAR(out[i] - r[n + i], o + (0.4 - o) * std::exp(-i * kT / 1.0), 1e-12) << n << " " << i;
  }
  // after 5 s the far end of the preview follows the step to within 0.7 %
  EXPECT_NEAR(out[200] - r[700], 0.4, 0.4 * 0.007);
}

TEST(OraclePredictorTest, OffsetTimeConstantIsAParameter) {
  // oracle: the same step with tau = 0.25 s: o(N) = b (1 - (tau / (tau + T))^N)
  const std::vector<double> r = Record(1000);
  auto pred = MakeOraclePredictor(r, kT, 0.25);
  pred->Observe(0.0, r[0]);
  std::vector<double> out(101);
  for (int n = 1; n <= 100; ++n) pred->Observe(n * kT, r[n] + 0.4);
  pred->Predict(100, out.data());
  const double o = 0.4 * (1.0 - std::pow(0.25 / (0.25 + kT), 100));
  EXPECT_NEAR(out[100] - r[200], o + (0.4 - o) * std::exp(-100 * kT / 0.25), 1e-12);
  EXPECT_THROW(MakeOraclePredictor(r, kT, 0.0), std::invalid_argument);
}

TEST(OraclePredictorTest, MeasurementNoiseMovesTheFarPreviewOnlyByTheFilteredAmount) {
  // oracle: white noise s through o += a (e - o) has std s sqrt(a / (2 - a)), a = T /
  // (tau + T). The output is AR(1) with rho = 1 - a, its square correlates as rho^2k,
  // so for the variance N samples count as N_eff = N (1 - rho^2) / (1 + rho^2)
  // independent ones; tolerance 4 standard errors of the std, std / sqrt(2 N_eff).
  // 1000 steps ahead the anchor has decayed to e^{-10} of the noise: the filtered
  // offset is what is left. The Gaussian draws come from mt19937_64 (bit-specified)
  // and Box-Muller.
  const int n = 200000, ahead = 1000;
  std::vector<double> r(n, 15.0);
  auto pred = MakeOraclePredictor(r, kT);
  std::mt19937_64 gen(11);
  const double s = 0.05;
  double sum = 0.0, sum2 = 0.0;
  std::vector<double> out(ahead + 1);
  for (int k = 0; k < n; ++k) {
    const double u1 = ((gen() >> 11) + 1) * 0x1.0p-53, u2 = (gen() >> 11) * 0x1.0p-53;
    const double w = std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
    pred->Observe(k * kT, 15.0 + s * w);
    pred->Predict(ahead, out.data());
    if (k >= 1000) {  // past the first-sample initialisation (10 time constants)
      sum += out[ahead] - 15.0;
      sum2 += (out[ahead] - 15.0) * (out[ahead] - 15.0);
    }
  }
  const int m = n - 1000;
  const double sd = std::sqrt(sum2 / m - (sum / m) * (sum / m));
  const double a = kT / (1.0 + kT);
  const double expected = s * std::sqrt(a / (2 - a));
  const double rho2 = (1 - a) * (1 - a);
  const double n_eff = m * (1 - rho2) / (1 + rho2);
  EXPECT_NEAR(sd, expected, 4 * expected / std::sqrt(2 * n_eff));
  EXPECT_LT(sd, 0.1 * s);
}

TEST(OraclePredictorTest, RejectsAnEmptyRecordAndABadPeriod) {
  EXPECT_THROW(MakeOraclePredictor({}, kT), std::invalid_argument);
  EXPECT_THROW(MakeOraclePredictor({1.0}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace heavesim
