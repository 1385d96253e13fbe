// Delay compensation (src/predict/latency_shift.cc): a preview shifted by a latency d is
// the unshifted preview read d later, for the shift alone and for a predictor fed
// measurements d late.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "predict/predictor.h"

namespace heavesim {
namespace {

constexpr double kT = 0.01;  // control period, s
constexpr int kHorizon = 30;

double Wave(double t) { return 25.0 + 1.2 * std::sin(2 * std::numbers::pi * t / 7.57 + 0.3); }

TEST(LatencyShiftTest, AWholeShiftReadsTheUnshiftedPreviewThatManyPeriodsLater) {
  // oracle: the values themselves, exactly (no arithmetic on them)
  std::vector<double> unshifted(static_cast<std::size_t>(ShiftedPreviewLength(kHorizon, 2.0)));
  ASSERT_EQ(unshifted.size(), static_cast<std::size_t>(kHorizon + 3));
  for (std::size_t i = 0; i < unshifted.size(); ++i) unshifted[i] = Wave(0.37 + kT * double(i));
  std::vector<double> out(kHorizon + 1);
  ShiftPreview(unshifted.data(), kHorizon, 2.0, out.data());
  for (int i = 0; i <= kHorizon; ++i) EXPECT_EQ(out[i], unshifted[i + 2]) << i;
}

TEST(LatencyShiftTest, AFractionalShiftInterpolatesBetweenPeriods) {
  // 2.5 periods (25 ms at 100 Hz): halfway between the values 2 and 3 periods later; on
  // a straight line that is the line itself at i + 2.5 (to rounding, 1e-12 m)
  std::vector<double> unshifted(static_cast<std::size_t>(ShiftedPreviewLength(kHorizon, 2.5)));
  ASSERT_EQ(unshifted.size(), static_cast<std::size_t>(kHorizon + 4));
  for (std::size_t i = 0; i < unshifted.size(); ++i) unshifted[i] = 3.0 + 0.25 * double(i);
  std::vector<double> out(kHorizon + 1);
  ShiftPreview(unshifted.data(), kHorizon, 2.5, out.data());
  for (int i = 0; i <= kHorizon; ++i) EXPECT_NEAR(out[i], 3.0 + 0.25 * (i + 2.5), 1e-12) << i;
}

TEST(LatencyShiftTest, ACompensatedPredictorOnLateMeasurementsIsThePlainOneReadLater) {
  // the AR model sees the same values in both runs, the compensated one each labelled
  // d = 20 ms (2 periods) earlier; so its preview at k must be the plain model's preview
  // made at k - 2 and read 2 periods further: bit for bit, since nothing else differs
  const int delay = 2;
  auto plain = MakeArPredictor(PredictorParams{}, kT);
  auto compensated = MakeLatencyCompensated(MakeArPredictor(PredictorParams{}, kT), delay * kT, kT, kHorizon);
  std::vector<std::vector<double>> plain_previews;
  std::vector<double> preview(kHorizon + delay + 1), shifted(kHorizon + 1);
  long checked = 0;
  for (long k = 0; k < 4000; ++k) {
    const double t = kT * double(k);
    plain->Observe(t, Wave(t));
    plain->Predict(kHorizon + delay, preview.data());
    plain_previews.push_back(preview);
    if (k < delay) continue;
    // what arrives at t is the wave of t - d
    compensated->Observe(t, Wave(kT * double(k - delay)));
    compensated->Predict(kHorizon, shifted.data());
    const std::vector<double>& earlier = plain_previews[static_cast<std::size_t>(k - delay)];
    for (int i = 0; i <= kHorizon; ++i) ASSERT_EQ(shifted[i], earlier[static_cast<std::size_t>(i + delay)]) << k;
    ++checked;
  }
  EXPECT_GT(checked, 3900);
}

TEST(LatencyShiftTest, TheOracleOnLateMeasurementsPreviewsFromNow) {
  // the record is the true reference; the measurement is it 30 ms late. Behind the
  // compensation the oracle's preview is the record from now on (its anchor error is
  // zero: the late measurement is compared with the record at its own time), to 1e-12 m;
  // without it the preview starts 30 ms in the past, an error of up to w A d = 3 cm
  const int delay = 3;
  std::vector<double> record(6000);
  for (std::size_t i = 0; i < record.size(); ++i) record[i] = Wave(kT * double(i));
  auto late = MakeOraclePredictor(record, kT);
  auto compensated = MakeLatencyCompensated(MakeOraclePredictor(record, kT), delay * kT, kT, kHorizon);
  std::vector<double> out(kHorizon + 1);
  double late_error = 0.0;
  for (long k = delay; k < 5000; ++k) {
    const double t = kT * double(k);
    const double measured = record[static_cast<std::size_t>(k - delay)];
    compensated->Observe(t, measured);
    compensated->Predict(kHorizon, out.data());
    for (int i = 0; i <= kHorizon; ++i)
      ASSERT_NEAR(out[i], record[static_cast<std::size_t>(k + i)], 1e-12) << k << " " << i;
    late->Observe(t, measured);
    late->Predict(kHorizon, out.data());
    late_error = std::max(late_error, std::abs(out[0] - record[static_cast<std::size_t>(k)]));
  }
  EXPECT_GT(late_error, 0.02);
}

TEST(LatencyShiftTest, BadValuesAreRefusedByName) {
  auto ar = [] { return MakeArPredictor(PredictorParams{}, kT); };
  EXPECT_THROW(MakeLatencyCompensated(ar(), -0.01, kT, kHorizon), std::invalid_argument);
  EXPECT_THROW(MakeLatencyCompensated(ar(), std::nan(""), kT, kHorizon), std::invalid_argument);
  EXPECT_THROW(MakeLatencyCompensated(ar(), 0.02, 0.0, kHorizon), std::invalid_argument);
  EXPECT_THROW(MakeLatencyCompensated(nullptr, 0.02, kT, kHorizon), std::invalid_argument);
  try {
    MakeLatencyCompensated(ar(), -0.5, kT, kHorizon);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("latency_s"), std::string::npos) << e.what();
  }
  // a longer horizon than it was made for is a programming error, not a wrong read
  auto c = MakeLatencyCompensated(ar(), 0.02, kT, kHorizon);
  c->Observe(0.0, 1.0);
  std::vector<double> out(kHorizon + 2);
  EXPECT_THROW(c->Predict(kHorizon + 1, out.data()), std::logic_error);
}

}  // namespace
}  // namespace heavesim
