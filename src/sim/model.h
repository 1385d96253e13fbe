// Model: everything about a run that does not change while it runs, compiled once from
// a Scenario (MuJoCo's mjModel). The changing state is in Data (sim/data.h); one Step
// and one Run (sim/step.h) advance a Data under a Model for every command.
//   Scenario --CompileModel--> Model: wave field, hull model and rest pose, engine
//   definition, the table of rates, fault limits, the winch's typed configuration and,
//   for a driven run, the passive pre-run (h of Formula 41 and the oracle's record).
// A Model is never written after it is compiled, so one Model may serve many Data
// (a compare's controllers share its passive pre-run; threads may share a Model).
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/engine.h"
#include "hydro/cummins.h"
#include "hydro/hull_forces.h"
#include "scenario/scenario.h"
#include "sea/wave_field.h"
#include "sim/fault_monitor.h"
#include "sim/metrics.h"
#include "sim/oracle_record.h"
#include "sim/recorder.h"
#include "sim/winch_loop.h"

namespace heavesim {

/// How often each block runs, in whole physics steps: the one place a rate becomes a
/// tick. A block is due at step k (k = 0, 1, ...: the step that starts at k dt) when
/// k % every == 0.
struct RateTable {
  double physics_dt_s = 1e-3;
  long total_steps = 0;     // the run ends after this many steps (duration / dt)
  int hydro_every = 1;      // hull pressure integration (hull.hydro_rate_hz)
  int control_every = 1;    // position loop and predictor (control.period_s)
  int sensors_every = 1;    // sensor sampling (sensors.rate_Hz; the channels keep it on clocks of their own)
  int output_every = 1;     // time-series rows (physics.output_rate_hz)
  int drive_substeps = 1;   // the drive's electrical sub-steps per physics step (at least)
  static bool Due(long step, int every) { return step % every == 0; }
};

/// The rate table of a scenario (the loader has checked the ratios are whole).
RateTable MakeRateTable(const Scenario& s);

/// What the passive pre-run of a driven scenario gives the driven run: the reference
/// record the oracle previews (control ticks from 0 to the end plus one horizon, so
/// that a run cut short and one run to the end see the same preview) and the
/// statistics of h over the run's duration.
/// It may be recorded on a thread of its own while the driven run goes on (a second
/// core does the pre-run instead of the driven run waiting for it): At() waits for a
/// reference not yet recorded, record() and stats() wait for the end. Every value read
/// is the one a pre-run made beforehand gives, whatever the threads' timing.
class PassiveRun final : public RecordedReference {
 public:
  PassiveRun(const PassiveRun&) = delete;
  PassiveRun& operator=(const PassiveRun&) = delete;
  ~PassiveRun() override;  // stops a pre-run still going and joins its thread

  double At(long i) const override;
  const PassiveRecord& record() const;  // the whole record
  const PassiveStats& stats() const;
  /// Whether the pre-run has ended (record() and stats() would not wait).
  bool done() const;

 private:
  class Recorder;  // the pre-run's observer (model.cc)
  friend std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent,
                                                            std::shared_ptr<const HydroDatabase> hydro_database);
  explicit PassiveRun(long capacity);
  void Publish(double reference_m);  // the next control tick's reference
  void Finish(std::exception_ptr error);
  void WaitForEnd() const;

  static constexpr long kDoneBit = 1L << 62;
  std::vector<double> reference_;            // sized once: readers never see it move
  std::atomic<long> published_{0};           // references written | kDoneBit at the end
  std::atomic<bool> cancel_{false};
  std::exception_ptr error_;                 // what ended a pre-run that threw
  PassiveRecord record_;                     // filled at the end
  PassiveStats stats_;
  std::thread thread_;
};

struct Model {
  Scenario scenario;         // the definition it was compiled from
  RateTable rates;
  WaveField waves;
  HullModel hull;
  Pose rest_pose;            // hull CoG at rest with the load hanging (static balance)
  Pose initial_pose;         // rest pose displaced by hull.initial_*
  EngineDef engine;
  FaultLimits limits;
  bool driven = false;       // a drive or a plugin moves the winch (else: pay-out profile)
  double stretch_factor = 1; // 1 + m g / EA: unstretched length per geometric length
  std::shared_ptr<const PassiveRun> passive;  // driven runs only
  // predict.oracle_record: closed_loop: the record the oracle reads instead of the
  // passive one (sim/oracle_record.h) and how it was found; null otherwise
  std::shared_ptr<const RecordedReference> oracle_record;
  OracleRecordReport oracle_report;
  // hull.database: the coefficients about the CoG, the radiation kernel and its fit
  // error (hydro/cummins.h); null without a database
  std::shared_ptr<const HullDatabaseModel> hull_database;
};

struct CompileOptions {
  bool force_passive = false;  // ignore control: the winch follows the pay-out profile
  // a passive pre-run already made for this scenario's sea, hull, rope and seed (compare
  // shares one between controllers); null: CompileModel makes it
  std::shared_ptr<const PassiveRun> passive;
  // record a pre-run CompileModel makes on a second core, when there is one
  bool concurrent_passive = true;
  // start the hull at its still-water equilibrium without the load's heel (the captive
  // test) instead of the static balance with the load hanging
  bool hull_at_still_water_equilibrium = false;
  // a hydrodynamic database to use instead of the scenario's hull.database source (tests
  // build theirs in code); null: the scenario's
  std::shared_ptr<const HydroDatabase> hydro_database;
};

/// The step a pre-run stops at: one prediction horizon past the end, so that the preview
/// near the end is the real future and a run cut short sees what the same run taken
/// further sees.
long PreRunStopStep(const Model& model);

/// The engine's definition of a scenario's bodies with the hull at `hull_pose`.
EngineDef MakeEngineDef(const Scenario& s, const HullModel& hull, const Pose& hull_pose);

/// Throws std::runtime_error when the hull cannot be built (bad mesh) or its database
/// cannot be read or used.
std::shared_ptr<const Model> CompileModel(const Scenario& scenario, const CompileOptions& options = {});

/// The passive pre-run of a scenario (the same sea, hull and seed, the winch following
/// only the pay-out profile), run with the same Step as every other run: on a thread of
/// its own when `concurrent` (it returns at once), else here.
/// `hydro_database`: CompileOptions::hydro_database of the driven run, if any.
std::shared_ptr<const PassiveRun> RecordPassiveRun(const Scenario& scenario, bool concurrent = false,
                                                   std::shared_ptr<const HydroDatabase> hydro_database = nullptr);
/// Whether this process may use a second core: more than one CPU in its affinity mask
/// (a Slurm task or `taskset` with one CPU gets false).
bool SecondCoreAvailable();

}  // namespace heavesim
