#include "sim/data.h"

#include "sim/lift_summary.h"

#include <cstring>
#include <new>
#include <type_traits>

namespace heavesim {

void RopeEvents::Add(const EngineState& e) {
  const bool now_slack = e.rope_tension_N <= 0.0;
  if (now_slack && !slack) ++slack_events;
  if (now_slack && last_t_s >= 0.0) slack_time_s += e.time_s - last_t_s;
  if (!now_slack && slack) snap_until_s = e.time_s + 1.0;
  if (e.time_s <= snap_until_s) snap_peak_N = std::max(snap_peak_N, e.rope_tension_N);
  slack = now_slack;
  last_t_s = e.time_s;
}

Data::Data(const Model& model)
    : forces(MakeHullForces(model.scenario.hull, model.hull, model.waves)), payout(model.scenario.rope) {
  // the statistics are saved as their bytes (SaveData): their padding starts as zeros,
  // not as whatever the stack held, so that one run's checkpoints are another's
  static_assert(std::is_trivially_destructible_v<RunStatistics>);
  std::memset(static_cast<void*>(&stats), 0, sizeof stats);
  new (&stats) RunStatistics();
  StartLiftStats(model, stats.lift);
  if (model.hull_database) cummins = std::make_unique<CumminsForces>(*model.hull_database, model.waves, model.rest_pose);
  // the winch first: a plugin that drives a drum puts it into the engine
  EngineDef def = model.engine;
  if (model.driven) {
    const InitialRope rope{def.rope_length_m, def.payload_mass_kg * def.gravity_mps2};
    // only a noise scaled by the passive run's reference waits for that run's end here
    const PassiveRun* passive = model.passive.get();
    const double reference_std_m =
        passive && model.scenario.sensors.noise_fraction > 0.0 ? passive->record().reference_std_m : 0.0;
    const RecordedReference* oracle_record = model.oracle_record ? model.oracle_record.get() : passive;
    winch = std::make_unique<WinchLoop>(model.scenario, oracle_record, reference_std_m, rope, model.rates);
    if (winch->drum()) def.drum = *winch->drum();
  }
  engine = std::make_unique<Engine>(def);
  load_z0_m = engine->state().load.position_m.z();
  tip_z0_m = engine->state().boom_tip_m.z();
  hull_start_m = engine->state().hull_cog.position_m;
}

Data::~Data() = default;
Data::Data(Data&&) noexcept = default;
Data& Data::operator=(Data&&) noexcept = default;

namespace {
constexpr std::uint32_t kDataTag = 0x44415441;  // "DATA"
constexpr std::uint32_t kEndTag = 0x454e4421;   // "END!"
}  // namespace

std::vector<std::uint8_t> SaveData(const Model& model, const Data& data) {
  StateWriter w;
  w.Tag(kDataTag);
  data.engine->SaveState(w);
  w.Put(data.hydro.last);
  w.Put(data.hydro.previous);
  w.Put(data.hydro.applied);
  w.Put(data.hydro.has_previous);
  w.Put(data.hydro.updates);
  w.Put<std::uint8_t>(data.cummins ? 1 : 0);
  if (data.cummins) data.cummins->SaveState(w);
  w.Put(data.payout.state());
  w.Put(data.load_z0_m);
  w.Put(data.tip_z0_m);
  w.Put(data.hull_start_m);
  // the controller's solve times are wall-clock figures: left out, so that the same run
  // saves the same bytes (a resumed run's timing block then covers what it ran itself)
  // (memcpy, not a copy: it keeps the padding bytes too, so they are the Data's, not the stack's)
  RunStatistics stats;
  std::memcpy(static_cast<void*>(&stats), &data.stats, sizeof stats);
  stats.drive.solve_sum = 0.0;
  stats.drive.solve_worst = 0.0;
  w.Put(stats);
  w.Put<std::uint8_t>(data.winch ? 1 : 0);
  if (data.winch) data.winch->SaveState(w);
  w.Tag(kEndTag);
  return w.Take();
}

void RestoreData(const Model& model, Data& data, const std::vector<std::uint8_t>& bytes) {
  StateReader r(bytes);
  r.ExpectTag(kDataTag, "the start");
  data.engine->LoadState(r);
  for (Wrench* w : {&data.hydro.last, &data.hydro.previous, &data.hydro.applied}) r.Get(*w);
  r.Get(data.hydro.has_previous);
  r.Get(data.hydro.updates);
  if ((r.Get<std::uint8_t>() != 0) != bool(data.cummins))
    throw StateError("checkpoint and scenario disagree on whether the hull has a radiation memory");
  if (data.cummins) data.cummins->LoadState(r);
  data.payout.set_state(r.Get<PayoutState>());
  r.Get(data.load_z0_m);
  r.Get(data.tip_z0_m);
  r.Get(data.hull_start_m);
  r.Get(data.stats);
  const bool winch = r.Get<std::uint8_t>() != 0;
  if (winch != bool(data.winch)) throw StateError("checkpoint and scenario disagree on whether the winch is driven");
  if (data.winch) data.winch->LoadState(r);
  r.ExpectTag(kEndTag, "the end");
  if (!r.AtEnd()) throw StateError("checkpoint state has " + std::to_string(r.remaining()) + " bytes too many");
}

}  // namespace heavesim
