// Everything that defines a drive: motor, winch, inverter, the two loops, and the
// scheduled parameter changes of Case 8. Defaults are a complete, consistent design;
// change fields one by one (Box2D's b2DefaultWorldDef habit), then ValidateDriveParams.
//
// Sizing (the paper gives only R_s = 4 ohm, L_d = L_q = 0.07 mH; all else is ours).
// Target: 1000 kg payload at the paper's rope-speed limit |W| <= 1 m/s (Formula 37),
// peak rope acceleration ~2 m/s^2, on a 930 V DC bus: the rectified 690 V AC of an
// offshore vessel's distribution (sqrt(2) x 690 V less the rectifier's drop). The bus is
// what `heavesim size` (sim/sizing.h) asks of the default scenario: 382 V within the
// paper's |W| <= 1 m/s, x 1.2 margin = 458 V, more than a 750 V bus's 433 V.
//   rope power at 1 m/s        m g v = 1000 * 9.81 * 1 = 9.81 kW
//   drum r = 0.25 m            4 rad/s at 1 m/s; D = 0.5 m is ~30 x a 16 mm rope
//   gear G = 40                motor 160 rad/s = 1528 rpm at 1 m/s (a standard rating)
//   p = 4, psi_f = 0.39 Wb     K_t = 1.5 p psi_f = 2.34 N m/A; back-EMF at 1 m/s
//                              e = p psi_f w_m = 249.6 V
//   hover torque               T_L = m g r / G = 61.3 N m
//   hover current              i_q = T_L / K_t = m g r / (G 1.5 p psi_f) = 26.2 A
//                              (52 % of the 50 A current limit)
//   voltage limit              V_dc / sqrt(3) = 537 V (SVPWM, dq amplitude-invariant)
//   hoisting at 1 m/s          u_q = e + R i_q = 249.6 + 104.8 = 354.4 V (66 %),
//                              u_d = -w_e L i_q = -1.2 V
//                              P_el = 13.9 kW = 9.81 kW rope + 4.12 kW copper (1.5 R i^2)
//   inertia                    J = 0.04 + 20 / 40^2 = 0.0525 kg m^2 (1344 kg at the rope;
//                              the payload adds m r^2 / G^2 = 0.039 kg m^2 via the rope)
//   2 m/s^2 at the rope        w_m' = a G / r = 320 rad/s^2: tension 11.81 kN -> 73.8 N m,
//                              plus J w_m' = 16.8 N m -> 90.6 N m, i_q = 38.7 A (77 %)
//   worst corner               2 m/s^2 while hoisting at 1 m/s: u = 249.6 + 4 * 38.7 =
//                              404 V (75 %); in a sinusoidal heave speed and acceleration
//                              peak 90 deg apart, and that worst point is 360 V.
// The copper loss is large because R_s = 4 ohm is fixed by the paper (a real 10 kW,
// 1500 rpm motor has ~0.2 ohm): a 1000 kg payload is what such a motor can honestly carry.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "drive/current_loop.h"
#include "drive/pmsm.h"
#include "drive/speed_loop.h"
#include "drive/winch.h"

namespace heavesim {

struct InverterParams {
  double dc_bus_V = 930.0;        // |u_dq| <= dc_bus_V / sqrt(3)
  double current_limit_A = 50.0;  // |i_q_ref| <= this (i_d_ref = 0)

  bool operator==(const InverterParams&) const = default;
};

/// A change of the motor's electrical parameters at drive time at_s (Case 8: at 30 s,
/// R_s 4 -> 5 ohm, L_d, L_q 0.07 -> 0.08 mH). Unset fields keep their value. The plant
/// changes; the controllers keep the nominal model they were designed with.
struct PmsmChange {
  double at_s = 0.0;
  std::optional<double> R_s_ohm;
  std::optional<double> L_d_H;
  std::optional<double> L_q_H;

  bool operator==(const PmsmChange&) const = default;
};

/// How Drive evaluates each electrical sub-step (scenario key drive.electrical_step);
/// both are the same exact ZOH step with w_e frozen over h (pmsm.h) and agree to
/// round-off: one sub-step in tests/drive/pmsm_test.cc, a closed-loop Case 1 in
/// tests/sim/closed_loop_test.cc.
enum class ElectricalStep {
  kPrecomputed,  // PmsmSubStepPrecomputed: speed-free terms once per parameter change
  kClosedForm,   // PmsmSubStep: the 2x2 exponential from scratch every sub-step
};

struct DriveParams {
  PmsmParams motor;
  WinchParams winch;
  InverterParams inverter;
  CurrentLoopParams current_loop;
  SpeedLoopParams speed_loop;
  std::vector<PmsmChange> schedule;  // sorted by at_s; applied inside Drive::Step
  ElectricalStep electrical_step = ElectricalStep::kPrecomputed;

  bool operator==(const DriveParams&) const = default;
};

/// The paper's Case 8 change, for scenarios and tests.
PmsmChange Case8MotorChange();

/// Throws FieldErrorException (src/common/field_error.h, a std::invalid_argument) at the
/// first bad field: its path and the rule with the value, e.g.
/// {"drive.motor.electrical.R_s_ohm", "must be > 0 and finite, got -1"}.
void ValidateDriveParams(const DriveParams& p);

/// |u_dq| the inverter can apply: V_dc / sqrt(3), the linear range of space-vector PWM.
inline double VoltageLimit(const DriveParams& p) { return p.inverter.dc_bus_V / std::sqrt(3.0); }

/// K_t = 1.5 p psi_f, N m per A of i_q (Formula 13 with i_d = 0).
inline double TorqueConstant(const PmsmParams& m) { return 1.5 * m.pole_pairs * m.psi_f_Wb; }

/// |u_dq| in steady state (Formula 11, i_d = 0) at motor speed w with q-current i:
/// u_q = R_s i + p w psi_f, u_d = -p w L_q i.
inline double SteadyStateVoltage(const DriveParams& p, double w_rad_s, double i_q_A) {
  const double w_e = p.motor.pole_pairs * w_rad_s;
  return std::hypot(p.motor.electrical.R_s_ohm * i_q_A + w_e * p.motor.psi_f_Wb, w_e * p.motor.electrical.L_q_H * i_q_A);
}

/// The steady-state numbers of the comment above, computed from the parameters, so a
/// changed design can be checked the same way (README.md, drive_params_test.cc).
struct DriveSizing {
  double torque_constant_Nm_A = 0.0;
  double shaft_inertia_kg_m2 = 0.0;
  double voltage_limit_V = 0.0;
  double motor_speed_rad_s = 0.0;     // at the given rope speed
  double back_emf_V = 0.0;            // p psi_f w_m at that speed
  double hover_torque_Nm = 0.0;       // m g r / (G eta)
  double hover_current_A = 0.0;       // magnitude of i_q holding the payload
  double hoist_voltage_V = 0.0;       // |u_dq| hoisting the payload at the rope speed
  double hoist_power_W = 0.0;         // electrical input then
  double hoist_copper_loss_W = 0.0;
  double rope_power_W = 0.0;          // m g v
  double peak_current_A = 0.0;        // hoisting with the given acceleration
  double peak_voltage_V = 0.0;        // that current at the rope speed (worst corner)
};
DriveSizing SizeDrive(const DriveParams& p, double payload_kg, double rope_speed_mps,
                      double acceleration_mps2, double g_mps2);

/// What the drive can do on a rope holding `tension_N` (the payload's weight): the
/// position loop's caps (control.speed_cap_mps, control.acceleration_cap_mps2) and the
/// "drive" column of `heavesim size` (scenarios/README.md, Sizing the drive).
struct DriveReach {
  double hover_current_A = 0.0;         // |i_q| holding the tension
  double rope_speed_mps = 0.0;          // hoisting with that current at the voltage limit
  double rope_acceleration_mps2 = 0.0;  // hoisting at the current limit, or the ramp if lower
  bool ramp_binds = false;              // drive.speed_loop.max_acceleration_mps2 is the lower
};
DriveReach ReachOfDrive(const DriveParams& p, double tension_N);

}  // namespace heavesim
