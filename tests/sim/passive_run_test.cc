// The passive pre-run on a thread of its own against the same pre-run made beforehand:
// the record, its statistics and the driven run that reads it while it is being made
// must be the same numbers bit for bit, whatever the threads' timing. Oracle: the serial
// pre-run (what every run used before the pre-run could go on a second core).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/state_archive.h"
#include "scenario/scenario_loader.h"
#include "sim/metrics.h"
#include "sim/model.h"
#include "sim/pre_run.h"
#include "sim/step.h"

namespace heavesim {
namespace {

Scenario Case(const std::string& file, double duration_s, const std::string& controller) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/" + file,
                                   {"duration_s=" + std::to_string(duration_s), "control.controller=" + controller});
  if (!load.ok()) throw std::runtime_error(load.errors.front().Format());
  return *load.scenario;
}

// every output row's load heave and rope length, and the run's CE inputs
struct Trace final : RunObserver {
  std::vector<double> values;
  void OnOutput(const Model&, const Data&, const SimSample& s) override {
    values.push_back(s.load_heave_m);
    values.push_back(s.engine.rope_length_m);
  }
};

std::vector<double> DrivenTrace(const Scenario& s, bool concurrent) {
  CompileOptions options;
  options.concurrent_passive = concurrent;
  const auto model = CompileModel(s, options);
  Data data(*model);
  Trace trace;
  EXPECT_FALSE(Run(*model, data, &trace).faulted);
  trace.values.push_back(model->passive->stats().load_error_m.stddev());
  return trace.values;
}

TEST(PassiveRunTest, APreRunOnTheDrivenModelsDatabaseModelIsThePreRunThatMakesItsOwn) {
  // the driven model hands its hull database model (radiation kernel, excitation: most of
  // a compile) to its passive pre-run; the pre-run that builds its own from the strip
  // theory must give the same record and statistics bit for bit
  const Scenario s = Case("paper/case1.yaml", 10.0, "mptp");
  CompileOptions serial;
  serial.concurrent_passive = false;
  const auto driven = CompileModel(s, serial);
  ASSERT_NE(driven->hull_database, nullptr) << "Case 1 uses the strip theory's database";
  const auto own = RecordPassiveRun(s, false);
  const auto shared = RecordPassiveRun(s, false, nullptr, driven->hull_database);
  EXPECT_EQ(shared->record().reference_m, own->record().reference_m);
  EXPECT_EQ(shared->stats().load_error_m.stddev(), own->stats().load_error_m.stddev());
  EXPECT_EQ(driven->passive->record().reference_m, own->record().reference_m);
  // a model compiled on a given database model uses that one, with its added mass
  CompileOptions given = serial;
  given.force_passive = true;
  given.hull_database = driven->hull_database;
  const auto reused = CompileModel(s, given);
  EXPECT_EQ(reused->hull_database.get(), driven->hull_database.get());
  EXPECT_EQ(reused->hull.added_mass_kg, driven->hull.added_mass_kg);
  EXPECT_EQ(reused->hull.added_inertia_kgm2, driven->hull.added_inertia_kgm2);
}

TEST(PassiveRunTest, TheRecordOnAThreadIsTheSerialRecord) {
  const Scenario s = Case("paper/case2.yaml", 20.0, "mptp");
  const auto serial = RecordPassiveRun(s, false);
  const auto concurrent = RecordPassiveRun(s, true);
  // read while it is being written: every value waits for its own tick
  const long n = static_cast<long>(serial->record().reference_m.size());
  ASSERT_GT(n, 2000);  // 20 s plus a horizon at 100 Hz
  for (long i = 0; i < n + 5; ++i) ASSERT_EQ(concurrent->At(i), serial->At(i)) << "tick " << i;
  EXPECT_EQ(concurrent->record().reference_m, serial->record().reference_m);
  EXPECT_EQ(concurrent->record().reference_std_m, serial->record().reference_std_m);
  EXPECT_EQ(concurrent->stats().load_error_m.stddev(), serial->stats().load_error_m.stddev());
  EXPECT_EQ(concurrent->stats().boom_tip_heave_m.max_abs(), serial->stats().boom_tip_heave_m.max_abs());
  EXPECT_TRUE(concurrent->done());
  // past the end: the last value, as the oracle previews beyond the record
  EXPECT_EQ(serial->At(n + 100), serial->record().reference_m.back());
}

TEST(PassiveRunTest, ADrivenRunReadingTheRecordAsItComesIsBitIdentical) {
  // the oracle previews the pre-run's future each control tick: a driven run on a
  // second core must read exactly the serial run's numbers
  for (const char* controller : {"mptp", "pso-mptp", "mpc"}) {
    const Scenario s = Case("paper/case1.yaml", 15.0, controller);
    EXPECT_EQ(DrivenTrace(s, true), DrivenTrace(s, false)) << controller;
  }
}

TEST(PassiveRunTest, ASavedPreRunLoadsAsTheSameRecordAndDrivesTheSameRun) {
  // what a campaign's cases share through DIR/pre-runs: a pre-run saved to bytes and
  // loaded back is the same record and statistics bit for bit, and the driven run on it
  // the same as on the pre-run it came from. Oracle: the pre-run before saving
  const Scenario s = Case("paper/case5.yaml", 12.0, "mptp");  // noise, and a lowering
  const auto made = RecordPassiveRun(s, false);
  const std::vector<std::uint8_t> bytes = SavePassiveRun(*made);
  const auto loaded = LoadPassiveRun(bytes);
  ASSERT_TRUE(loaded->done());
  EXPECT_EQ(loaded->record().reference_m, made->record().reference_m);
  EXPECT_EQ(loaded->record().reference_std_m, made->record().reference_std_m);
  const long n = static_cast<long>(made->record().reference_m.size());
  for (long i = -2; i < n + 5; ++i) ASSERT_EQ(loaded->At(i), made->At(i)) << "tick " << i;
  const PassiveStats& a = made->stats();
  const PassiveStats& b = loaded->stats();
  EXPECT_EQ(b.load_error_m.stddev(), a.load_error_m.stddev());
  EXPECT_EQ(b.load_error_m.count(), a.load_error_m.count());
  EXPECT_EQ(b.boom_tip_heave_m.max_abs(), a.boom_tip_heave_m.max_abs());
  for (int w = 0; w < kCeWindows; ++w) EXPECT_EQ(b.load_error_by_window_m[w].mean(), a.load_error_by_window_m[w].mean());
  EXPECT_EQ(loaded->stopped_by(), made->stopped_by());
  EXPECT_EQ(SavePassiveRun(*loaded), bytes);

  auto trace_on = [&](std::shared_ptr<const PassiveRun> passive) {
    CompileOptions options;
    options.passive = std::move(passive);
    const auto model = CompileModel(s, options);
    Data data(*model);
    Trace trace;
    EXPECT_FALSE(heavesim::Run(*model, data, &trace).faulted);
    return trace.values;
  };
  EXPECT_EQ(trace_on(loaded), trace_on(made));

  // bytes it did not write are refused, not misread
  for (const std::size_t keep : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(keep));
    EXPECT_THROW(LoadPassiveRun(cut), StateError) << keep << " bytes";
  }
  // and so is a flipped bit anywhere, a recorded reference value's included (the checksum)
  for (std::size_t at = 0; at < bytes.size(); at += 97) {
    std::vector<std::uint8_t> flipped = bytes;
    flipped[at] ^= 0x04;
    EXPECT_THROW(LoadPassiveRun(flipped), StateError) << "byte " << at;
  }
}

TEST(PassiveRunTest, ARunThatEndsFirstDoesNotWaitForItsPreRun) {
  if (!SecondCoreAvailable()) GTEST_SKIP() << "one CPU: the pre-run is made beforehand";
  // a 10-minute pre-run takes seconds; 50 steps of the driven run take well under a
  // millisecond, so the pre-run is still going when the model is dropped, and the
  // destructor must stop it (no thread outlives what it writes into: the sanitizer build
  // checks the memory)
  const Scenario s = Case("paper/case1.yaml", 600.0, "mptp");
  for (int i = 0; i < 3; ++i) {
    const auto model = CompileModel(s);
    Data data(*model);
    for (int k = 0; k < 50; ++k) Step(*model, data);
    EXPECT_FALSE(model->passive->done());
  }
}

}  // namespace
}  // namespace heavesim
