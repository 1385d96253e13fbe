// What the Python module does with the GIL released (src/python/bind_model.cc,
// bind_data.cc, bind_run.cc): Models compiled on two threads at once, and one Model's
// two Datas run on two threads at once. A TSan-built extension cannot be loaded into a
// plain interpreter, so this is the C++ side of the same calls, run under
// ThreadSanitizer by .ci/run (label `threaded`). Oracle: the same runs one after the
// other on one thread; every output row must be the same bits.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {
namespace {

Scenario Case(const std::string& file, const std::string& controller) {
  ScenarioLoad load = LoadScenario(std::string(HEAVESIM_SOURCE_DIR) + "/scenarios/" + file,
                                   {"duration_s=3", "control.controller=" + controller});
  if (!load.ok()) throw std::runtime_error(load.errors.front().Format());
  return *load.scenario;
}

struct Trace final : RunObserver {
  std::vector<double> values;
  void OnOutput(const Model&, const Data&, const SimSample& s) override {
    values.push_back(s.load_heave_m);
    values.push_back(s.engine.rope_length_m);
  }
};

std::vector<double> RunOnce(const Model& model) {
  Data data(model);
  Trace trace;
  EXPECT_FALSE(Run(model, data, &trace).faulted);
  return trace.values;
}

// a driven case (its passive pre-run on a thread of its own) and a case with a hull
// database (the radiation kernel made on two threads)
const char* const kCases[] = {"paper/case1.yaml", "mesh/raked_barge.yaml"};

TEST(ModelThreads, ModelsCompiledAndRunOnTwoThreadsAtOnceAreTheSerialRuns) {
  for (const char* file : kCases) {
    const Scenario s = Case(file, "mptp");
    const std::vector<double> serial = RunOnce(*CompileModel(s));
    ASSERT_FALSE(serial.empty()) << file;
    std::vector<double> got[2];
    std::vector<std::thread> threads;
    for (int i = 0; i < 2; ++i) threads.emplace_back([&, i] { got[i] = RunOnce(*CompileModel(s)); });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(got[0], serial) << file;
    EXPECT_EQ(got[1], serial) << file;
  }
}

TEST(ModelThreads, OneModelsTwoDatasRunOnTwoThreadsAtOnceAreTheSerialRuns) {
  // the threads start while the model's passive pre-run is still being recorded
  const std::shared_ptr<const Model> model = CompileModel(Case("paper/case1.yaml", "pi"));
  std::vector<double> got[2];
  std::vector<std::thread> threads;
  for (int i = 0; i < 2; ++i) threads.emplace_back([&, i] { got[i] = RunOnce(*model); });
  for (std::thread& t : threads) t.join();
  ASSERT_FALSE(got[0].empty());
  EXPECT_EQ(got[0], got[1]);
  EXPECT_EQ(got[0], RunOnce(*model));
}

}  // namespace
}  // namespace heavesim
