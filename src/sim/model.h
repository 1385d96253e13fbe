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
#include "sim/pre_run.h"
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
  // predict.oracle_record: closed_loop: the closed-loop passes (sim/oracle_record.h),
  // each on the record before it, and the last, which the oracle reads instead of the
  // passive record; empty and null otherwise
  std::vector<std::shared_ptr<const PreRunRecord>> oracle_passes;
  std::shared_ptr<const RecordedReference> oracle_record;
  // hull.database: the coefficients about the CoG, the radiation kernel and its fit
  // error (hydro/cummins.h); null without a database
  std::shared_ptr<const HullDatabaseModel> hull_database;
};

struct CompileOptions {
  bool force_passive = false;  // ignore control: the winch follows the pay-out profile
  // a passive pre-run already made for this scenario's sea, hull, rope and seed (compare
  // shares one between controllers); null: CompileModel makes it
  std::shared_ptr<const PassiveRun> passive;
  // record the pre-runs CompileModel makes on threads of their own, when there is a
  // second core (the passive one, and the oracle's closed-loop passes)
  bool concurrent_passive = true;
  // start the hull at its still-water equilibrium without the load's heel (the captive
  // test) instead of the static balance with the load hanging
  bool hull_at_still_water_equilibrium = false;
  // a hydrodynamic database to use instead of the scenario's hull.database source (tests
  // build theirs in code); null: the scenario's
  std::shared_ptr<const HydroDatabase> hydro_database;
  // the database model (radiation kernel, excitation) of this very scenario, made already:
  // a driven model hands its own to its passive pre-run, which would make the same one
  // again (it is most of a model's compile time); null: made from the database
  std::shared_ptr<const HullDatabaseModel> hull_database;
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

/// Whether this process may use a second core: more than one CPU in its affinity mask
/// (a Slurm task or `taskset` with one CPU gets false).
bool SecondCoreAvailable();

}  // namespace heavesim
