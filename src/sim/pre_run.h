// Pre-runs: whole runs made before (or beside) a driven run for what it needs to know.
//   the passive pre-run: the same sea, hull and seed with the winch following only the
//     pay-out profile; h of Formula (41), and the oracle's record;
//   the oracle's closed-loop passes (predict.oracle_record: closed_loop,
//     sim/oracle_record.h): the driven run itself on the record before it.
// A pre-run publishes the reference at every control tick as it goes, so that it may run
// on a thread of its own while its reader (the driven run, or the next pass) goes on
// beside it: At() waits for a reference not yet recorded. Every value read is the one a
// pre-run made beforehand gives, whatever the threads' timing.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "predict/predictor.h"
#include "sim/metrics.h"
#include "sim/winch_loop.h"

namespace heavesim {

struct Model;
struct HydroDatabase;
struct HullDatabaseModel;
class PassiveRun;

/// The reference of a pre-run at every control tick from 0 to PreRunStopStep (sim/model.h).
class PreRunRecord : public RecordedReference {
 public:
  PreRunRecord(const PreRunRecord&) = delete;
  PreRunRecord& operator=(const PreRunRecord&) = delete;
  ~PreRunRecord() override;  // stops a pre-run still going and joins its thread

  double At(long i) const override;
  /// Whether the pre-run has ended (nothing would wait).
  bool done() const;
  /// The fault or error that stopped the pre-run before its end (its record then holds
  /// its last value from there); empty if none. Waits for the end.
  const std::string& stopped_by() const;

 protected:
  explicit PreRunRecord(long capacity);
  // stops a pre-run still going and joins its thread: a derived record's destructor calls
  // it first, so that the thread neither writes the derived members once they are gone
  // nor calls OnFinish while the object is being destroyed (ThreadSanitizer's finding)
  void StopAndJoin();
  void WaitForEnd() const;  // rethrows what the pre-run threw
  // the finished record's first n values, before readers learn it is done
  virtual void OnFinish(long n) { (void)n; }
  const std::vector<double>& published() const { return reference_; }
  class Recorder;  // the pre-run's observer (pre_run.cc)

 private:
  friend std::shared_ptr<const PreRunRecord> RecordPreRun(std::shared_ptr<const Model> model, bool concurrent);
  friend std::vector<std::uint8_t> SavePassiveRun(const PassiveRun& run);
  friend std::shared_ptr<const PassiveRun> LoadPassiveRun(const std::vector<std::uint8_t>& bytes);
  friend std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent,
                                                            std::shared_ptr<const HydroDatabase> hydro_database,
                                                            std::shared_ptr<const HullDatabaseModel> hull_database);
  // runs `model` into *out (and, for the passive pre-run, its statistics into *passive)
  static void Start(std::shared_ptr<const Model> model, PreRunRecord* out, PassiveRun* passive, bool concurrent);
  void Publish(double reference_m);  // the next control tick's reference
  void Finish(std::exception_ptr error, std::string stopped_by);

  static constexpr long kDoneBit = 1L << 62;
  std::vector<double> reference_;            // sized once: readers never see it move
  std::atomic<long> published_{0};           // references written | kDoneBit at the end
  std::atomic<bool> cancel_{false};
  std::exception_ptr error_;                 // what ended a pre-run that threw
  std::string stopped_by_;
  std::thread thread_;
};

/// What the passive pre-run of a driven scenario gives the driven run: the reference
/// record the oracle previews (control ticks from 0 to the end plus one horizon, so
/// that a run cut short and one run to the end see the same preview) and the
/// statistics of h over the run's duration. record() and stats() wait for the end.
class PassiveRun final : public PreRunRecord {
 public:
  ~PassiveRun() override { StopAndJoin(); }
  const PassiveRecord& record() const;  // the whole record
  const PassiveStats& stats() const;

 private:
  friend class PreRunRecord::Recorder;
  friend std::vector<std::uint8_t> SavePassiveRun(const PassiveRun& run);
  friend std::shared_ptr<const PassiveRun> LoadPassiveRun(const std::vector<std::uint8_t>& bytes);
  friend std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent,
                                                            std::shared_ptr<const HydroDatabase> hydro_database,
                                                            std::shared_ptr<const HullDatabaseModel> hull_database);
  explicit PassiveRun(long capacity) : PreRunRecord(capacity) {}
  void OnFinish(long n) override;
  PassiveRecord record_;  // filled at the end
  PassiveStats stats_;
};

/// Runs `model` from its start to PreRunStopStep(*model), publishing the true reference at
/// every control tick; on a thread of its own when `concurrent` (it returns at once),
/// else here, rethrowing what the run throws.
std::shared_ptr<const PreRunRecord> RecordPreRun(std::shared_ptr<const Model> model, bool concurrent);

/// The passive pre-run of a scenario (the same sea, hull and seed, the winch following
/// only the pay-out profile), run with the same Step as every other run: on a thread of
/// its own when `concurrent` (it returns at once), else here.
/// `hydro_database`: CompileOptions::hydro_database of the driven run, if any;
/// `hull_database`: the driven model's, shared instead of made again (sim/model.h).
std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent = false,
                                                   std::shared_ptr<const HydroDatabase> hydro_database = nullptr,
                                                   std::shared_ptr<const HullDatabaseModel> hull_database = nullptr);

/// What the passive pre-run of a driven scenario depends on, as text: the scenario with
/// its controller aside (the pre-run ignores control.controller; its record's length
/// follows the control period and the preview horizon, which every controller shares).
/// Two scenarios with one key have the same passive pre-run, bit for bit.
std::string PassivePreRunKey(const Scenario& scenario);

/// A finished passive pre-run as bytes (its record, statistics and how it ended), and
/// back: a pre-run that another process made stands in for one run here, and the driven
/// run on it writes the same bytes (tests/sim/passive_run_test.cc,
/// tests/campaign/case_run_test.cc). Save waits for the end and rethrows what stopped
/// the pre-run; the bytes end with a checksum of the rest, and Load throws StateError on
/// bytes it did not write (a checksum that disagrees, a field out of its bounds).
std::vector<std::uint8_t> SavePassiveRun(const PassiveRun& run);
std::shared_ptr<const PassiveRun> LoadPassiveRun(const std::vector<std::uint8_t>& bytes);

}  // namespace heavesim
