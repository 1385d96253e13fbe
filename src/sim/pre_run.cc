#include "sim/pre_run.h"

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/random.h"
#include "common/state_archive.h"
#include "sim/data.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {

// The pre-run's observer: the reference at every control tick; for the passive pre-run,
// h at every output row of the run's duration too.
class PreRunRecord::Recorder final : public RunObserver {
 public:
  Recorder(PreRunRecord& out, PassiveRun* passive, long duration_steps)
      : out_(out), passive_(passive), duration_steps_(duration_steps) {}
  // the pre-run's own output statistics go unread: no wave elevation for them either
  SampleParts sample_parts() const override { return SampleParts::kWithoutWaves; }
  void OnStep(const Model& model, const Data& data) override {
    // a reader that ended first does not wait for the rest of its pre-run
    if (out_.cancel_.load(std::memory_order_relaxed)) throw Cancelled();
    Take(model, data);
  }
  void Take(const Model& model, const Data& data) {
    const long k = data.step();
    const bool control = RateTable::Due(k, model.rates.control_every);
    const bool output = passive_ && k <= duration_steps_ && RateTable::Due(k, model.rates.output_every);
    if (!control && !output) return;
    // the record takes the reference, h and the boom tip: not the waves' elevation
    const SimSample s = Sample(model, data, SampleParts::kWithoutWaves);
    if (output) {
      PassiveStats& stats = passive_->stats_;
      stats.load_error_m.Add(s.load_error_m);
      stats.load_error_by_window_m[CeWindow(s.time_s)].Add(s.load_error_m);
      stats.boom_tip_heave_m.Add(s.boom_tip_heave_m);
    }
    if (control) {
      if (k <= duration_steps_) reference_.Add(s.reference_m);
      out_.Publish(s.reference_m);
    }
  }
  void Finish() {
    if (passive_) passive_->record_.reference_std_m = reference_.stddev();
  }
  struct Cancelled {};

 private:
  PreRunRecord& out_;
  PassiveRun* passive_;
  long duration_steps_;
  RunningStats reference_;
};

PreRunRecord::PreRunRecord(long capacity) : reference_(static_cast<std::size_t>(capacity)) {}

PreRunRecord::~PreRunRecord() { StopAndJoin(); }

void PreRunRecord::StopAndJoin() {
  cancel_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

void PreRunRecord::Publish(double reference_m) {
  const long n = published_.load(std::memory_order_relaxed);
  if (n >= static_cast<long>(reference_.size())) throw std::logic_error("pre-run: more control ticks than planned");
  reference_[static_cast<std::size_t>(n)] = reference_m;
  published_.store(n + 1, std::memory_order_release);
  published_.notify_all();
}

void PreRunRecord::Finish(std::exception_ptr error, std::string stopped_by) {
  const long n = published_.load(std::memory_order_relaxed);
  OnFinish(n);
  error_ = error;
  stopped_by_ = std::move(stopped_by);
  published_.store(n | kDoneBit, std::memory_order_release);
  published_.notify_all();
}

double PreRunRecord::At(long i) const {
  long p = published_.load(std::memory_order_acquire);
  while (i >= (p & ~kDoneBit) && !(p & kDoneBit)) {
    published_.wait(p, std::memory_order_acquire);
    p = published_.load(std::memory_order_acquire);
  }
  const long n = p & ~kDoneBit;
  return n > 0 ? reference_[static_cast<std::size_t>(std::min(std::max(i, 0L), n - 1))] : 0.0;
}

void PreRunRecord::WaitForEnd() const {
  long p = published_.load(std::memory_order_acquire);
  while (!(p & kDoneBit)) {
    published_.wait(p, std::memory_order_acquire);
    p = published_.load(std::memory_order_acquire);
  }
  if (error_) std::rethrow_exception(error_);
}

bool PreRunRecord::done() const { return published_.load(std::memory_order_acquire) & kDoneBit; }

const std::string& PreRunRecord::stopped_by() const {
  long p = published_.load(std::memory_order_acquire);
  while (!(p & kDoneBit)) {
    published_.wait(p, std::memory_order_acquire);
    p = published_.load(std::memory_order_acquire);
  }
  return stopped_by_;
}

void PreRunRecord::Start(std::shared_ptr<const Model> model, PreRunRecord* out, PassiveRun* passive,
                         bool concurrent) {
  const long stop_step = PreRunStopStep(*model);
  // the thread reads only `model` (its own) and writes only *out, which joins it
  auto record = [model, stop_step, out, passive] {
    std::exception_ptr error;
    std::string stopped_by;
    try {
      Data data(*model);
      Recorder recorder(*out, passive, model->rates.total_steps);
      recorder.Take(*model, data);
      const RunOutcome outcome = Run(*model, data, &recorder, stop_step);
      if (outcome.faulted) stopped_by = outcome.reason;
      recorder.Finish();
    } catch (const Recorder::Cancelled&) {
    } catch (const std::exception& e) {
      error = std::current_exception();
      stopped_by = e.what();
    } catch (...) {
      error = std::current_exception();
      stopped_by = "unknown error";
    }
    out->Finish(error, std::move(stopped_by));
  };
  if (concurrent) {
    out->thread_ = std::thread(record);
  } else {
    record();
    if (out->error_) std::rethrow_exception(out->error_);
  }
}

std::shared_ptr<const PreRunRecord> RecordPreRun(std::shared_ptr<const Model> model, bool concurrent) {
  const long ticks = PreRunStopStep(*model) / model->rates.control_every + 1;
  std::shared_ptr<PreRunRecord> out(new PreRunRecord(ticks));
  PreRunRecord::Start(std::move(model), out.get(), nullptr, concurrent);
  return out;
}

void PassiveRun::OnFinish(long n) {
  const std::vector<double>& r = published();
  record_.reference_m.assign(r.begin(), r.begin() + n);
}

const PassiveRecord& PassiveRun::record() const {
  WaitForEnd();
  return record_;
}

const PassiveStats& PassiveRun::stats() const {
  WaitForEnd();
  return stats_;
}

std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent,
                                                   std::shared_ptr<const HydroDatabase> hydro_database,
                                                   std::shared_ptr<const HullDatabaseModel> hull_database) {
  CompileOptions passive;
  passive.force_passive = true;
  passive.hydro_database = std::move(hydro_database);
  passive.hull_database = std::move(hull_database);
  std::shared_ptr<const Model> model = CompileModel(scenario, passive);
  const long ticks = PreRunStopStep(*model) / model->rates.control_every + 1;
  std::shared_ptr<PassiveRun> out(new PassiveRun(ticks));
  PreRunRecord::Start(std::move(model), out.get(), out.get(), concurrent);
  return out;
}

std::string PassivePreRunKey(const Scenario& s) {
  // the resolved text (sorted keys, two-space indent) without control.controller
  std::istringstream in(s.resolved_yaml);
  std::string key = s.source_path + "|" + std::to_string(s.control.period_s) + "|" +
                    std::to_string(PreviewHorizon(s.control.controller)) + "|";
  bool in_control = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ') in_control = line.rfind("control:", 0) == 0;
    if (in_control && line.rfind("  controller:", 0) == 0) continue;
    key += line + "\n";
  }
  return key;
}

namespace {
constexpr std::uint32_t kPassiveRunTag = 0x50415353;  // "PASS"
constexpr std::uint32_t kPassiveRunVersion = 2;  // 2: the checksum at the end
constexpr std::uint32_t kPassiveRunEnd = 0x454e4421;  // "END!"

// FNV-1a 64 of the bytes before it (a cache's integrity, not a security hash)
std::uint64_t PassiveRunChecksum(const std::uint8_t* p, std::size_t n) { return Fnv1a64(p, n); }
}  // namespace

std::vector<std::uint8_t> SavePassiveRun(const PassiveRun& run) {
  run.WaitForEnd();
  const long n = run.published_.load(std::memory_order_acquire) & ~PreRunRecord::kDoneBit;
  StateWriter w;
  w.Reserve(64 + static_cast<std::size_t>(n) * sizeof(double) + sizeof(run.stats_) + run.stopped_by_.size());
  w.Tag(kPassiveRunTag);
  w.Put(kPassiveRunVersion);
  w.Put(static_cast<std::int64_t>(n));
  for (long i = 0; i < n; ++i) w.Put(run.reference_[static_cast<std::size_t>(i)]);
  w.Put(run.record_.reference_std_m);
  w.Put(run.stats_);
  w.PutString(run.stopped_by_);
  w.Tag(kPassiveRunEnd);
  w.Put(PassiveRunChecksum(w.bytes().data(), w.bytes().size()));
  return w.bytes();
}

std::shared_ptr<const PassiveRun> LoadPassiveRun(const std::vector<std::uint8_t>& bytes) {
  // the checksum first: a damaged or cut file is refused whole, whatever its fields say
  std::uint64_t stored = 0;
  if (bytes.size() < sizeof stored) throw StateError("passive pre-run: truncated");
  const std::size_t body = bytes.size() - sizeof stored;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (PassiveRunChecksum(bytes.data(), body) != stored)
    throw StateError("passive pre-run: checksum mismatch (truncated or corrupted)");
  StateReader r(bytes.data(), body);
  r.ExpectTag(kPassiveRunTag, "the passive pre-run's start");
  if (r.Get<std::uint32_t>() != kPassiveRunVersion) throw StateError("passive pre-run: another format version");
  // a finished record is read only up to its end: room for its n ticks is all it needs
  const auto n = r.Get<std::int64_t>();
  if (n < 0 || static_cast<std::uint64_t>(n) > r.remaining() / sizeof(double))
    throw StateError("passive pre-run: a record of " + std::to_string(n) + " ticks does not fit the bytes");
  std::shared_ptr<PassiveRun> out(new PassiveRun(static_cast<long>(n)));
  for (std::int64_t i = 0; i < n; ++i) out->reference_[static_cast<std::size_t>(i)] = r.Get<double>();
  out->record_.reference_m.assign(out->reference_.begin(), out->reference_.begin() + n);
  r.Get(out->record_.reference_std_m);
  r.Get(out->stats_);
  for (const RunningStats* s : {&out->stats_.load_error_m, &out->stats_.boom_tip_heave_m})
    if (s->count() < 0) throw StateError("passive pre-run: a negative sample count");
  for (const RunningStats& s : out->stats_.load_error_by_window_m)
    if (s.count() < 0) throw StateError("passive pre-run: a negative sample count");
  out->stopped_by_ = r.GetString();
  r.ExpectTag(kPassiveRunEnd, "the passive pre-run's end");
  if (!r.AtEnd()) throw StateError("passive pre-run: bytes after its end");
  out->published_.store(static_cast<long>(n) | PreRunRecord::kDoneBit, std::memory_order_release);
  return out;
}

}  // namespace heavesim
