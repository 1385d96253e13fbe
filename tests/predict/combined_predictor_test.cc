// The combined predictor (src/predict/combined_predictor.cc): on a clean signal it must
// predict as well as the better of its two parts, the AR model, and on a noisy one as
// well as the harmonic bank. Oracle: each part run alone on the same samples (a
// differential test); determinism and checkpoints by bit equality.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "ahead_error.h"
#include "common/state_archive.h"
#include "predict/predictor.h"

namespace heavesim {
namespace {

using namespace testing_predict;

constexpr int kHorizon = 30;  // the previews the combined predictor scores (the mpc's Np)

std::unique_ptr<ReferencePredictor> Combined() { return MakeCombinedPredictor(PredictorParams{}, kT, kHorizon); }
std::unique_ptr<ReferencePredictor> Harmonic() { return MakeHarmonicPredictor(PredictorParams{}, kT); }
std::unique_ptr<ReferencePredictor> Ar() { return MakeArPredictor(PredictorParams{}, kT); }

TEST(CombinedPredictorTest, PredictsLikeItsBetterPartOnCleanAndOnNoisySignals) {
  // Clean two waves: the AR model is exact (an AR(5) exists) and the harmonic bank is
  // not (its oscillators sit between the waves' frequencies); noise 5 cm (a motion
  // reference unit's, Cases 4-6): the bank averages it, the AR model passes it on. The
  // combined predictor has chosen by 30 s (its costs remember 10 s, the fade takes 1 s),
  // so over 30..300 s it must come within 10 % of the better part (measured: 0.94 x the
  // better clean, 1.01 x noisy, where the parts differ by 1.4 %, less than the test's
  // noise, and the bank is kept).
  const Signal y = TwoWaves;
  for (double noise : {0.0, 0.05}) {
    const double combined = RmsAheadError(Combined, y, 300.0, noise);
    const double ar = RmsAheadError(Ar, y, 300.0, noise);
    const double harmonic = RmsAheadError(Harmonic, y, 300.0, noise);
    const double better = std::min(ar, harmonic), worse = std::max(ar, harmonic);
    EXPECT_LT(combined, 1.1 * better) << "noise " << noise;
    EXPECT_LE(combined, worse) << "noise " << noise;
    std::printf("[ info ] two waves, noise %.2f m: combined %.5f, AR %.5f, harmonic %.5f m RMS\n", noise,
                combined, ar, harmonic);
  }
}

TEST(CombinedPredictorTest, IsDeterministicAndRestoresItsState) {
  // oracle: bit equality: two predictors fed the same series agree; a third, loaded at
  // k = 3000 from the first one's SaveState, agrees with it from then on
  EXPECT_STREQ(Combined()->name(), "combined");
  std::unique_ptr<ReferencePredictor> a;
  std::vector<double> oa;
  ExpectDeterministicAndRestores(Combined, kHorizon, &a, &oa);
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_TRUE(a);
  // a longer horizon than the one scored is predicted afresh from both parts
  std::vector<double> longer(2 * kHorizon + 1);
  a->Predict(2 * kHorizon, longer.data());
  for (int j = 0; j <= kHorizon; ++j) EXPECT_NEAR(longer[j], oa[j], 1e-12) << j;
}

TEST(CombinedPredictorTest, RejectsBadParametersNamingThem) {
  PredictorParams p;
  p.combined_memory_s = 0.0;
  try {
    MakeCombinedPredictor(p, kT, kHorizon);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("combined_memory_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeCombinedPredictor(PredictorParams{}, kT, 0), std::invalid_argument);
}

}  // namespace
}  // namespace heavesim
