// The oracle's closed-loop record (sim/oracle_record.h) as a fixed point: each pass's
// record must move less than the one before, and the run on the last record must meet
// that record again, closer than the last pass moved it. Oracle: the true reference
// the final run itself records at its control ticks (the quantity the record is to
// predict), compared with the passive record the oracle read before.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {
namespace {

Scenario FaithfulCase1(double duration_s, const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"duration_s=" + std::to_string(duration_s)};
  all.insert(all.end(), sets.begin(), sets.end());
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/paper-faithful/case1.yaml", all);
  if (!load.ok()) throw std::runtime_error(load.errors.front().Format());
  return *load.scenario;
}

// the true reference at every control tick of a run to its end
struct Ticks final : RunObserver {
  std::vector<double> reference_m;
  void OnStep(const Model& model, const Data& data) override {
    if (RateTable::Due(data.step(), model.rates.control_every))
      reference_m.push_back(Sample(model, data, SampleParts::kWithoutWaves).reference_m);
  }
};

double RmsAgainst(const RecordedReference& record, const std::vector<double>& truth) {
  double sum = 0.0;
  // tick 0 is the state before the first step, which Ticks does not see
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double d = truth[i] - record.At(static_cast<long>(i) + 1);
    sum += d * d;
  }
  return std::sqrt(sum / double(truth.size()));
}

TEST(OracleRecordTest, ThePassesConvergeOnTheRunsOwnFuture) {
  for (const char* controller : {"mptp", "mpc"}) {
    const Scenario s = FaithfulCase1(30.0, {std::string("control.controller=") + controller,
                                            "predict.oracle_iterations=3"});
    ASSERT_EQ(s.predict.oracle_record, OracleRecord::kClosedLoop);  // as the faithful case ships
    const auto model = CompileModel(s);
    ASSERT_TRUE(model->oracle_record);
    const OracleRecordReport& r = model->oracle_report;
    ASSERT_EQ(r.iterations, 3);
    ASSERT_EQ(r.record_change_rms_m.size(), 3u);
    EXPECT_TRUE(r.faults.empty());
    // the first pass moves the record by the swing's change (centimetres); a contraction
    // halves each change at least (measured: ~17x per pass on Case 1)
    EXPECT_GT(r.record_change_rms_m[0], 1e-3) << controller;
    EXPECT_LT(r.record_change_rms_m[1], 0.5 * r.record_change_rms_m[0]) << controller;
    EXPECT_LT(r.record_change_rms_m[2], 0.5 * r.record_change_rms_m[1]) << controller;

    Data data(*model);
    Ticks truth;
    EXPECT_FALSE(heavesim::Run(*model, data, &truth).faulted);
    // the run meets its record to within the last pass's change, and much closer than
    // the passive record it would have read otherwise
    const double closed = RmsAgainst(*model->oracle_record, truth.reference_m);
    const double passive = RmsAgainst(*model->passive, truth.reference_m);
    EXPECT_LT(closed, r.record_change_rms_m[2]) << controller;
    EXPECT_LT(closed, 0.1 * passive) << controller;
  }
}

TEST(OracleRecordTest, TheRecordIsTheSameEveryTimeAndOnlyWhenAsked) {
  const Scenario s = FaithfulCase1(10.0, {"control.controller=mptp"});
  const auto a = CompileModel(s);
  const auto b = CompileModel(s);
  const auto& ra = dynamic_cast<const RecordedVector&>(*a->oracle_record).values();
  const auto& rb = dynamic_cast<const RecordedVector&>(*b->oracle_record).values();
  EXPECT_EQ(ra, rb);
  EXPECT_EQ(a->oracle_report.record_change_rms_m, b->oracle_report.record_change_rms_m);
  // one value per control tick to one horizon past the end, as the passive record
  EXPECT_EQ(ra.size(), a->passive->record().reference_m.size());
  // the passive record when asked for, and no record for a causal predictor
  EXPECT_FALSE(CompileModel(FaithfulCase1(10.0, {"predict.oracle_record=passive"}))->oracle_record);
  EXPECT_FALSE(CompileModel(FaithfulCase1(10.0, {"predict.mode=ar"}))->oracle_record);
}

}  // namespace
}  // namespace heavesim
