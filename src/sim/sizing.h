// Drive sizing against a scenario's sea (`heavesim size`): what the winch must do to
// keep the load still, read off the passive run's reference, beside what the
// configured drive can do.
//
// The rule (scenarios/README.md, "Sizing the drive"): from the reference l_ref(t) of the
// passive pre-run, sampled at the control period T, central differences give the rope
// speed v and acceleration a at every sample. A compensated load hangs still, so the
// rope tension stays the static weight m g; the motor then needs, from Formula 14
// (pmsm.h's sign convention) and Formulas 11-13 in steady state with i_d = 0,
//   w = v G / r,  w' = a G / r,  T_e = J w' - m g r / (G eta) + b w,  i_q = T_e / K_t,
//   u_q = R_s i_q + p w psi_f,  u_d = -p w L_q i_q,  P = 1.5 u_q i_q,
// and each need is its peak over the run. Two readings of it:
//   the sea's needs       v as it is: what holding the load still takes;
//   within the W limit    v clipped at the speed the position loop may command
//                         (control.speed_max_mps, or the cap control.speed_cap_mps): what it
//                         can ask of the drive (Formula 37).
// A drive is sized by the rule when each capability is at least kSizingMargin times the
// need within the W limit:
//   rope speed     the speed at which |u| reaches the inverter's limit while hoisting
//                  the weight
//   acceleration   (K_t I_max - m g r / (G eta)) / J, as rope acceleration (hoisting),
//                  and at most drive.speed_loop.max_acceleration_mps2 (the ramp)
//   current        drive.inverter.current_limit_A;  torque K_t I_max
//   voltage        V_dc / sqrt(3);  power 1.5 (V_dc / sqrt(3)) I_max
// Where the sea's speed is beyond control.speed_max_mps or the drive's speed, or its
// voltage beyond the inverter's, the drive cannot follow the sea: a warning, not an error
// (the paper's own cases need up to 2 m/s against Formula 37's 1 m/s).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/winch_loop.h"

namespace heavesim {

inline constexpr double kSizingMargin = 1.2;

struct SizingLine {
  std::string what;          // e.g. "rope speed"
  std::string unit;          // e.g. "m/s"
  double sea_need = 0.0;     // the sea's peak
  double need = 0.0;         // the peak within the W limit
  double capability = 0.0;
  std::string limited_by;    // the key or rule that sets the capability
  bool follows_sea = false;  // a line whose shortfall against the sea is warned about
  double margin() const { return need > 0.0 ? capability / need : 0.0; }
};

struct SizingReport {
  std::vector<SizingLine> lines;  // speed, acceleration, current, torque, voltage, power
  double hover_current_A = 0.0;
  bool sized() const;  // every margin >= kSizingMargin
  double speed_limit_mps = 0.0;  // the speed the position loop may command
  std::string speed_limit_key = "control.speed_max_mps";  // the key that sets it
  /// One line naming the speed and voltage the sea needs beyond what the limits allow
  /// (empty when the drive can follow the sea).
  std::vector<std::string> Warnings() const;
  std::string Table() const;  // aligned text for the terminal
};

/// The needs of `record` (the passive run of `scenario`) against the scenario's drive.
SizingReport SizeDriveForSea(const Scenario& scenario, const PassiveRecord& record);

}  // namespace heavesim
