#include "sim/oracle_record.h"

#include <cmath>

#include "sim/model.h"

namespace heavesim {

std::vector<std::shared_ptr<const PreRunRecord>> RecordOraclePasses(const Model& model, int iterations,
                                                                    bool concurrent) {
  std::vector<std::shared_ptr<const PreRunRecord>> passes;
  std::shared_ptr<const RecordedReference> previous = model.passive;
  for (int n = 1; n <= iterations; ++n) {
    // a copy of the model whose oracle reads the record before it; the copy keeps that
    // record alive for as long as its pass reads it
    auto pass = std::make_shared<Model>(model);
    pass->oracle_passes.clear();
    pass->oracle_record = previous;
    passes.push_back(RecordPreRun(std::move(pass), concurrent));
    previous = passes.back();
  }
  return passes;
}

OracleRecordReport ReportOraclePasses(const Model& model) {
  OracleRecordReport r;
  r.iterations = static_cast<int>(model.oracle_passes.size());
  const long ticks = model.rates.total_steps / model.rates.control_every + 1;
  const RecordedReference* before = model.passive.get();
  for (std::size_t n = 0; n < model.oracle_passes.size(); ++n) {
    const PreRunRecord& pass = *model.oracle_passes[n];
    double sum = 0.0;
    for (long i = 0; i < ticks; ++i) {
      const double d = pass.At(i) - before->At(i);
      sum += d * d;
    }
    r.record_change_rms_m.push_back(std::sqrt(sum / double(ticks)));
    if (!pass.stopped_by().empty()) r.faults.push_back("pass " + std::to_string(n + 1) + ": " + pass.stopped_by());
    before = &pass;
  }
  return r;
}

}  // namespace heavesim
