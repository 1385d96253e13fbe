// The causal AR predictor: accuracy on waves, hold before the model exists,
// determinism, and no allocation in steady state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "ahead_error.h"
#include "alloc_counter.h"
#include "predict/predictor.h"

namespace heavesim {
namespace {

using namespace testing_predict;

// a rope-length-like reference: a level of tens of metres under a heave of a metre
double OneWave(double t) {
  return 25.0 + 1.2 * std::sin(2 * std::numbers::pi * t / 7.57 + 0.3);
}

std::unique_ptr<ReferencePredictor> Ar() { return MakeArPredictor(PredictorParams{}, kT); }

TEST(ArPredictorTest, PredictsASinusoidAFifthOfASecondAhead) {
  // oracle: the sinusoid itself at t + 0.2 s; tolerance 1 % of the amplitude (RMS over
  // 30..120 s). Why achievable: a sampled sinusoid minus its running mean is exactly an
  // AR(3) sequence, so RLS finds an exact model; what remains is the linear
  // interpolation between 20 Hz points, at most (0.05 s)^2 / 8 w^2 A = 2e-4 A.
  const double rms = RmsAheadError(Ar, OneWave, 120.0, 0.0);
  EXPECT_LT(rms, 0.01 * 1.2);
  std::printf("[ info ] one wave: RMS error %.2e of the amplitude\n", rms / 1.2);
}

TEST(ArPredictorTest, PredictsTwoSinusoidsAFifthOfASecondAhead) {
  // oracle: the sum itself at t + 0.2 s; tolerance 3 % of the larger amplitude (1.0 m;
  // the peak of the sum is 1.6 m). An exact AR(5) exists; the margin covers the slower
  // convergence of RLS with two frequencies to separate.
  const double rms = RmsAheadError(Ar, TwoWaves, 120.0, 0.0);
  EXPECT_LT(rms, 0.03 * 1.0);
  std::printf("[ info ] two waves: RMS error %.2e of the larger amplitude\n", rms);
}

TEST(ArPredictorTest, BeatsHoldingTheLastValueUnderMeasurementNoise) {
  // oracle: the hold predictor's error on the same noisy data (the "no model" baseline:
  // 0.2 s of wave, 2 A sin(w 0.1 s) / sqrt 2 = 0.12 A, plus the noise). With noise of
  // 5 % of the amplitude the model passes about its own noise level into the
  // prediction (measured 0.44 x hold at the default p = 16, D = 2; 0.52 at p = 8, D = 5); the bound 0.75 x hold leaves room for the seed.
  const double noise = 0.05 * 1.2;
  const double ar = RmsAheadError(Ar, OneWave, 300.0, noise);
  const double hold = RmsAheadError(Ar, OneWave, 300.0, noise, true);
  EXPECT_LT(ar, 0.75 * hold);
  std::printf("[ info ] 5 %% noise: AR %.3f m, hold %.3f m RMS\n", ar, hold);
}

TEST(ArPredictorTest, StaysAccurateOverTwelveHours) {
  // oracle: the sinusoid at t + 0.2 s, 1 % of the amplitude, over the last minute of a
  // 12 h run. A pure sinusoid excites 3 of the p directions of P; without the trace
  // guard the others grow by 1 / 0.999 per decimated sample (at D = 5: past 1e29 after
  // 50 min, overflowing near 10 h; sooner at the default D = 2), after which the
  // prediction is NaN.
  auto pred = MakeArPredictor(PredictorParams{}, kT);
  std::vector<double> out(kAhead + 1);
  const long end = 12L * 3600 * 100;
  double sum2 = 0.0;
  int n = 0;
  for (long k = 0; k < end; ++k) {
    pred->Observe(k * kT, OneWave(k * kT));
    if (k < end - 6000) continue;
    pred->Predict(kAhead, out.data());
    const double e = out[kAhead] - OneWave((k + kAhead) * kT);
    sum2 += e * e;
    ++n;
  }
  const double rms = std::sqrt(sum2 / n);
  ASSERT_TRUE(std::isfinite(rms));
  EXPECT_LT(rms, 0.01 * 1.2);
}

TEST(ArPredictorTest, HoldsTheLastValueUntilTheModelHasSeenOrderPlusOneSamples) {
  // oracle: the definition. Order p, decimation D (by default the longest of the online
  // orders, 32, and 2): samples at k = 0, D, .., so the (p + 1)-th arrives at k = p D;
  // before it every value of the horizon is the last measurement.
  const PredictorParams params;
  const int first = 32 * params.ar_decimation;
  auto pred = MakeArPredictor(params, kT);
  EXPECT_STREQ(pred->name(), "ar");
  std::vector<double> out(31);
  for (int k = 0; k < first; ++k) {
    pred->Observe(k * kT, OneWave(k * kT));
    pred->Predict(30, out.data());
    for (double v : out) ASSERT_EQ(v, OneWave(k * kT)) << "k = " << k;
  }
  pred->Observe(first * kT, OneWave(first * kT));
  pred->Predict(30, out.data());
  EXPECT_EQ(out[0], OneWave(first * kT));  // the horizon starts at the measurement
  EXPECT_NE(out[30], out[0]);
}

TEST(ArPredictorTest, IsDeterministic) {
  // oracle: bit equality of two predictors fed the same series
  auto a = MakeArPredictor(PredictorParams{}, kT);
  auto b = MakeArPredictor(PredictorParams{}, kT);
  std::vector<double> oa(41), ob(41);
  for (int k = 0; k < 6000; ++k) {
    a->Observe(k * kT, TwoWaves(k * kT));
    b->Observe(k * kT, TwoWaves(k * kT));
    a->Predict(40, oa.data());
    b->Predict(40, ob.data());
    ASSERT_EQ(std::memcmp(oa.data(), ob.data(), oa.size() * sizeof(double)), 0) << k;
  }
}

TEST(ArPredictorTest, ObserveAndPredictDoNotAllocateInSteadyState) {
  // oracle: a count of calls to malloc and operator new (alloc_counter.h) around
  // Observe and Predict after the first Predict of the horizon
  if (!alloc_counter::kAvailable) GTEST_SKIP() << "malloc counting needs glibc, without ASan";
  auto pred = MakeArPredictor(PredictorParams{}, kT);
  std::vector<double> out(301);
  for (int k = 0; k < 100; ++k) {
    pred->Observe(k * kT, TwoWaves(k * kT));
    pred->Predict(300, out.data());
  }
  alloc_counter::Start();
  for (int k = 100; k < 3000; ++k) {
    pred->Observe(k * kT, TwoWaves(k * kT));
    pred->Predict(300, out.data());
  }
  EXPECT_EQ(alloc_counter::Stop(), 0);
}

TEST(ArPredictorTest, RejectsBadParametersWithTheValue) {
  PredictorParams p;
  p.ar_order = -1;
  try {
    MakeArPredictor(p, kT);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got -1"), std::string::npos) << e.what();
  }
  p = PredictorParams{};
  p.ar_forgetting = 1.5;
  EXPECT_THROW(MakeArPredictor(p, kT), std::invalid_argument);
  p = PredictorParams{};
  p.ar_decimation = 0;
  EXPECT_THROW(MakeArPredictor(p, kT), std::invalid_argument);
  EXPECT_THROW(MakeArPredictor(PredictorParams{}, -0.01), std::invalid_argument);
}

}  // namespace
}  // namespace heavesim
