#include "sim/oracle_record.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/data.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {

RecordedVector::RecordedVector(std::vector<double> values) : values_(std::move(values)) {
  if (values_.empty()) values_.push_back(0.0);
}

double RecordedVector::At(long i) const {
  return values_[static_cast<std::size_t>(std::clamp<long>(i, 0, static_cast<long>(values_.size()) - 1))];
}

namespace {

// the true reference at every control tick, as the passive pre-run records it
class TickRecorder final : public RunObserver {
 public:
  explicit TickRecorder(std::size_t capacity) { reference_m_.reserve(capacity); }
  SampleParts sample_parts() const override { return SampleParts::kWithoutWaves; }
  void OnStep(const Model& model, const Data& data) override { Take(model, data); }
  void Take(const Model& model, const Data& data) {
    if (!RateTable::Due(data.step(), model.rates.control_every)) return;
    reference_m_.push_back(Sample(model, data, SampleParts::kWithoutWaves).reference_m);
  }
  std::vector<double> Release() { return std::move(reference_m_); }

 private:
  std::vector<double> reference_m_;
};

double RmsChange(const RecordedReference& before, const std::vector<double>& after, long ticks) {
  double sum = 0.0;
  for (long i = 0; i < ticks; ++i) {
    const double d = after[static_cast<std::size_t>(std::min<long>(i, long(after.size()) - 1))] - before.At(i);
    sum += d * d;
  }
  return ticks > 0 ? std::sqrt(sum / double(ticks)) : 0.0;
}

}  // namespace

std::shared_ptr<const RecordedVector> RecordClosedLoopOracle(const Model& model, int iterations,
                                                             OracleRecordReport* report) {
  const long stop_step = PreRunStopStep(model);
  const long ticks = stop_step / model.rates.control_every + 1;
  const long run_ticks = model.rates.total_steps / model.rates.control_every + 1;
  // each pass runs a copy of the model whose oracle reads the record before it
  Model pass = model;
  std::shared_ptr<const RecordedReference> previous = model.passive;
  std::shared_ptr<const RecordedVector> record;
  OracleRecordReport r;
  for (int n = 1; n <= iterations; ++n) {
    pass.oracle_record = previous;
    Data data(pass);
    TickRecorder recorder(static_cast<std::size_t>(ticks));
    recorder.Take(pass, data);
    const RunOutcome outcome = Run(pass, data, &recorder, stop_step);
    if (outcome.faulted) r.faults.push_back("pass " + std::to_string(n) + ": " + outcome.reason);
    std::vector<double> values = recorder.Release();
    r.record_change_rms_m.push_back(RmsChange(*previous, values, run_ticks));
    record = std::make_shared<const RecordedVector>(std::move(values));
    previous = record;
  }
  r.iterations = iterations;
  if (report) *report = std::move(r);
  return record;
}

}  // namespace heavesim
