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
#include "sim/oracle_record.h"
#include "sim/step.h"

namespace heavesim {
namespace {

Scenario FaithfulCase1(double duration_s, const std::vector<std::string>& sets) {
  // the closed-loop record: HeaveSim's bound, which the faithful cases offer beside the
  // paper's passive one (README.md, "HeaveSim's bound")
  std::vector<std::string> all = {"duration_s=" + std::to_string(duration_s), "predict.oracle_record=closed_loop"};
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
    ASSERT_EQ(s.predict.oracle_record, OracleRecord::kClosedLoop);
    const auto model = CompileModel(s);
    ASSERT_TRUE(model->oracle_record);
    const OracleRecordReport r = ReportOraclePasses(*model);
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

std::vector<double> Values(const RecordedReference& r, long n) {
  std::vector<double> v;
  for (long i = 0; i < n; ++i) v.push_back(r.At(i));
  return v;
}

TEST(OracleRecordTest, ThePassesOnThreadsAreTheSerialPasses) {
  // each pass reads the one before while it is being written: the numbers must be the
  // ones of passes made one after the other, whatever the threads' timing
  for (const char* controller : {"mptp", "pi"}) {
    const Scenario s = FaithfulCase1(10.0, {std::string("control.controller=") + controller});
    CompileOptions serial_options;
    serial_options.concurrent_passive = false;
    const auto serial = CompileModel(s, serial_options);
    const auto concurrent = CompileModel(s);
    const long n = static_cast<long>(serial->passive->record().reference_m.size());
    ASSERT_EQ(serial->oracle_passes.size(), 2u);  // the default predict.oracle_iterations
    ASSERT_EQ(concurrent->oracle_passes.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p)
      EXPECT_EQ(Values(*concurrent->oracle_passes[p], n + 3), Values(*serial->oracle_passes[p], n + 3))
          << controller << " pass " << p + 1;
    EXPECT_EQ(ReportOraclePasses(*concurrent).record_change_rms_m, ReportOraclePasses(*serial).record_change_rms_m);
    // and the driven run that reads the last pass as it comes
    Data a(*serial), b(*concurrent);
    Ticks ta, tb;
    heavesim::Run(*serial, a, &ta);
    heavesim::Run(*concurrent, b, &tb);
    EXPECT_EQ(ta.reference_m, tb.reference_m) << controller;
  }
}

TEST(OracleRecordTest, ARunThatEndsFirstStopsItsPasses) {
  if (!SecondCoreAvailable()) GTEST_SKIP() << "one CPU: the passes are made beforehand";
  // 10-minute passes take seconds each, and each waits on the one before; dropping the
  // model after 50 steps must stop all of them, the last first, without a thread
  // outliving the record it writes or reads (the sanitizer build checks the memory)
  const Scenario s = FaithfulCase1(600.0, {"control.controller=mptp"});
  for (int i = 0; i < 2; ++i) {
    const auto model = CompileModel(s);
    Data data(*model);
    for (int k = 0; k < 50; ++k) Step(*model, data);
    EXPECT_FALSE(model->oracle_passes.back()->done());
  }
}

TEST(OracleRecordTest, ARecordOnlyWhenAskedFor) {
  // one value per control tick to one horizon past the end, as the passive record
  const auto model = CompileModel(FaithfulCase1(5.0, {"control.controller=mptp"}));
  const long n = static_cast<long>(model->passive->record().reference_m.size());
  EXPECT_NE(model->oracle_record->At(n - 1), model->oracle_record->At(n - 2));
  EXPECT_TRUE(model->oracle_passes.back()->stopped_by().empty());
  // the passive record when asked for, and no record for a causal predictor
  EXPECT_FALSE(CompileModel(FaithfulCase1(5.0, {"predict.oracle_record=passive"}))->oracle_record);
  EXPECT_FALSE(CompileModel(FaithfulCase1(5.0, {"predict.mode=ar"}))->oracle_record);
}

}  // namespace
}  // namespace heavesim
