// The `drive` section of the schema: DriveParams (src/drive/drive_params.h) key by key,
// with the field names as key names, then the drive block's own ValidateDriveParams.
#include <optional>

#include "scenario/scenario_keys_sections.h"

namespace heavesim::scenario_detail {
namespace {

constexpr const char* kChangeKeys = "{at_s, R_s_ohm, L_d_H, L_q_H}";

// 1 MHz is 10 x the fastest PWM of a SiC drive; 1e7 steps/s is 1000 x the default 1e4
constexpr double kMaxCurrentLoopRateHz = 1e6;
constexpr double kMaxElectricalStepsPerS = 1e7;

// drive.changes: Case 8's change of the motor's electrical parameters
void ReadChanges(ReadContext& ctx, MapView& drive, std::vector<PmsmChange>* schedule) {
  const std::string path = drive.KeyPath("changes");
  const YNode* list = drive.Find("changes");
  static const char* const kItemKeys[] = {"at_s", "R_s_ohm", "L_d_H", "L_q_H"};
  for (const char* k : kItemKeys) ctx.NoteKnown(path + "[]." + k);
  const auto read_item = [&](MapView& m, const YNode& item, const std::string& item_path, PmsmChange& c) {
    const YNode* r = m.Number("R_s_ohm", &c.R_s_ohm, Range::Positive());
    const YNode* ld = m.Number("L_d_H", &c.L_d_H, Range::Positive());
    const YNode* lq = m.Number("L_q_H", &c.L_q_H, Range::Positive());
    const auto given = [](const YNode* n) { return n && !n->IsNull(); };
    // a misspelt key is reported as unknown, with a suggestion, and says it better
    if (!given(r) && !given(ld) && !given(lq) && !HasOtherKeys(item, kItemKeys))
      ctx.Error(item.pos, item_path, "give at least one of R_s_ohm, L_d_H, L_q_H");
  };
  ReadChangeList(ctx, list, path, kChangeKeys, schedule, read_item);
}

}  // namespace

void ReadDrive(ReadContext& ctx, MapView& drive, const Pos& fallback, DriveParams* p) {
  {
    // the nominal electrical values sit in PmsmParams::electrical; the keys are flat
    MapView motor = drive.Section("motor");
    motor.Number("R_s_ohm", &p->motor.electrical.R_s_ohm, Range::Positive());
    motor.Number("L_d_H", &p->motor.electrical.L_d_H, Range::Positive());
    motor.Number("L_q_H", &p->motor.electrical.L_q_H, Range::Positive());
    motor.Number("psi_f_Wb", &p->motor.psi_f_Wb, Range::Positive());
    motor.Integer("pole_pairs", &p->motor.pole_pairs, 1, 100);
    motor.Number("rotor_inertia_kgm2", &p->motor.rotor_inertia_kgm2, Range::Positive());
  }
  {
    MapView winch = drive.Section("winch");
    winch.Number("gear_ratio", &p->winch.gear_ratio, Range::Positive());
    winch.Number("drum_radius_m", &p->winch.drum_radius_m, Range::Positive());
    winch.Number("drum_inertia_kgm2", &p->winch.drum_inertia_kgm2, Range::NonNegative());
    winch.Number("gear_efficiency", &p->winch.gear_efficiency,
                 Range{0.0, 1.0, /*lo_open=*/true, /*hi_open=*/false});
    winch.Number("viscous_friction_Nmsprad", &p->winch.viscous_friction_Nmsprad,
                 Range::NonNegative());
  }
  {
    MapView inverter = drive.Section("inverter");
    inverter.Number("dc_bus_V", &p->inverter.dc_bus_V, Range::Positive());
    inverter.Number("current_limit_A", &p->inverter.current_limit_A, Range::Positive());
  }
  {
    MapView current = drive.Section("current_loop");
    // the drive integrates rate x substeps electrical steps per simulated second (1e4 by
    // default); a huge rate would hang the run rather than fail it
    const YNode* rate = current.Number("rate_Hz", &p->current_loop.rate_Hz,
                                       Range{0.0, kMaxCurrentLoopRateHz, true, false});
    const YNode* substeps =
        current.Integer("substeps_per_period", &p->current_loop.substeps_per_period, 1, 1000);
    current.Number("bandwidth_radps", &p->current_loop.bandwidth_radps, Range::Positive());
    const double per_second = p->current_loop.rate_Hz * p->current_loop.substeps_per_period;
    if (per_second > kMaxElectricalStepsPerS && !ctx.HadErrorIn("drive.current_loop")) {
      const std::string key = substeps ? "drive.current_loop.substeps_per_period"
                                       : "drive.current_loop.rate_Hz";
      ctx.Error((substeps ? substeps : rate)->pos, key,
                "makes " + FormatWhole(per_second) +
                    " electrical steps per simulated second (rate_Hz x substeps_per_period, at "
                    "most " +
                    FormatWhole(kMaxElectricalStepsPerS) + "), got " +
                    (substeps ? substeps : rate)->text);
    }
  }
  {
    MapView speed = drive.Section("speed_loop");
    speed.Number("rate_Hz", &p->speed_loop.rate_Hz, Range::Positive());
    speed.Number("natural_frequency_radps", &p->speed_loop.natural_frequency_radps,
                 Range::Positive());
    speed.Number("damping_ratio", &p->speed_loop.damping_ratio, Range::Positive());
    speed.Number("design_payload_kg", &p->speed_loop.design_payload_kg, Range::NonNegative());
    speed.Number("setpoint_weight", &p->speed_loop.setpoint_weight, Range::NonNegative());
    speed.Number("max_acceleration_mps2", &p->speed_loop.max_acceleration_mps2, Range::NonNegative());
    speed.Bool("tension_feedforward", &p->speed_loop.tension_feedforward);
  }
  // how each electrical sub-step is evaluated: the same exact step either way (pmsm.h)
  drive.Enum("electrical_step", &p->electrical_step,
             {{"precomputed", ElectricalStep::kPrecomputed}, {"closed_form", ElectricalStep::kClosedForm}});
  ReadChanges(ctx, drive, &p->schedule);

  // the drive block's own checks, e.g. the speed loop's period a whole number of
  // current-loop periods; after a bad key the defaults left in place would mislead
  if (ctx.HadErrorIn("drive")) return;
  try {
    ValidateDriveParams(*p);
  } catch (const FieldErrorException& e) {
    ReportBlockError(ctx, e.error(), "drive",
                     {{"drive.motor.electrical.", "drive.motor."}, {"drive.schedule[", "drive.changes["}},
                     fallback);
  }
}

}  // namespace heavesim::scenario_detail
