// Step and Run: the one loop every command uses (run, the passive pre-run, pendulum,
// forces, compare), and the one place that knows the order of the blocks:
//   sea (WaveField) -> hull forces (hydro, every rates.hydro_every steps, extrapolated
//   between) -> damping and mooring -> pay-out profile -> winch loop (sensors ->
//   predictor -> plugin: drive + controller) -> engine step
// Run adds the one fault policy (sim/fault_monitor.h) and the run's statistics.
#pragma once

#include <string>

#include "sim/data.h"
#include "sim/sample.h"
#include "sim/model.h"

namespace heavesim {

/// One physics step of model.rates.physics_dt_s. Throws std::runtime_error when the
/// winch plugin asks to stop.
void Step(const Model& model, Data& data);

/// Which parts of a sample the caller reads: everything, or all but the wave elevation at
/// the hull (a sum over every wave component, which the passive pre-run's record needs not).
enum class SampleParts { kAll, kWithoutWaves };

/// The sample of the data's present state (kWithoutWaves: wave_elevation_m left 0).
SimSample Sample(const Model& model, const Data& data, SampleParts parts = SampleParts::kAll);

/// What a command watches of a run. Both are called after the step's fault check.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// After every physics step.
  virtual void OnStep(const Model&, const Data&) {}
  /// At every output step (k % rates.output_every == 0, k = 0 included), and once more
  /// with the state that tripped a fault.
  virtual void OnOutput(const Model&, const Data&, const SimSample&) {}
  /// What of each output row's sample the observer (and whoever reads the Data's output
  /// statistics after the run) needs.
  virtual SampleParts sample_parts() const { return SampleParts::kAll; }
};

/// faulted: the run stopped before its end, on a numerical fault or, with rope_parted,
/// on the rope parting (a physical outcome, sim/fault_monitor.h).
struct RunOutcome {
  bool faulted = false;
  std::string reason;  // e.g. "rope tension ... at t = 3.2 s (step 3200)"
  bool rope_parted = false;
  double stop_time_s = 0.0;   // simulated time of the step that stopped the run
  double tension_N = 0.0;     // the rope's tension then
};

/// Steps until data reaches `stop_step` (negative: rates.total_steps) or a fault. A
/// Data restored from a checkpoint continues where it was; the output row of its last
/// step is not repeated.
RunOutcome Run(const Model& model, Data& data, RunObserver* observer = nullptr, long stop_step = -1);

}  // namespace heavesim
