// The winch drive: PMSM + current loop + speed loop + gearbox and drum, i.e. the two
// inner loops of the paper's Figure 7 and the plant they act on. The position loop
// (Figure 7's outer loop: PI, ADRC, MPTP, PSO-MPTP) lives in src/control/ and gives
// this block its speed reference.
//
//   inputs : speed_reference_rad_s (motor shaft, positive pays out),
//            rope_tension_N (from the engine, held over the step), dt_s; with the
//            drum in the engine, the shaft's angle and speed it measured (SyncShaft)
//   outputs: DriveOutput: rope paid out and its rate (to the engine's winch joint),
//            motor and drum angles (to the position loop, Formula 15), currents,
//            voltages, torques, electrical power, limit flags and counters
//
// One Step(dt) runs the three rates in order, on the drive's own clock t = tick * h:
//   every speed-loop period (default 2 kHz):   i_q_ref = SpeedPI(w_ref - w_m)
//   every PWM period (default 10 kHz):         (u_d, u_q) = CurrentPI(0, i_q_ref, i, w_e)
//   every electrical sub-step h (default 10 kHz, one per PWM period): scheduled
//     parameter changes due by t, then the exact electrical step and the mechanical
//     step with the held voltage and T_L = F r / (G eta): PmsmSubStepPrecomputed
//     with the speed-free terms built once per parameter change (the default), or the
//     reference PmsmSubStep (DriveParams::electrical_step); equal to round-off.
// dt need not be a multiple of h: the remainder is carried to the next Step.
// Where the engine simulates the drum (its joint carries the reflected inertia and the
// motor's force), the drive's own mechanical step only predicts the shaft speed within
// one engine step for the loops and the back-EMF; SyncShaft replaces it with the
// engine's at the start of the next, and mean_torque_Nm is the torque the engine applies.
// Step allocates nothing and uses no globals; the same inputs give the same bits.
// DriveState holds everything that evolves, so a predictor can copy it, run ahead on
// another Drive built from the same DriveParams, and throw the copy away.
#pragma once

#include <cstdint>

#include "drive/drive_params.h"

namespace heavesim {

struct DriveState {
  PmsmState motor;
  PmsmElectrical electrical;       // the plant's present values (scheduled changes applied)
  int next_change = 0;             // index of the next due entry of DriveParams::schedule
  CurrentLoopState current_loop;
  SpeedLoopState speed_loop;
  double u_d_V = 0.0, u_q_V = 0.0;  // voltage held over the present PWM period
  double i_q_ref_A = 0.0;           // held until the next speed-loop update
  double load_torque_Nm = 0.0;      // T_L of the last step
  double step_mean_torque_Nm = 0.0; // mean T_e over the last Step's sub-steps
  std::int64_t tick = 0;            // electrical sub-steps done; drive time = tick * h
  double unsimulated_s = 0.0;       // requested time short of a whole sub-step
  bool voltage_limited = false;     // at the last current-loop update
  bool current_limited = false;     // at the last speed-loop update
  std::int64_t voltage_limit_count = 0;  // current-loop updates with |u| clipped
  std::int64_t current_limit_count = 0;  // speed-loop updates with i_q_ref clipped
};

/// A snapshot at the end of a Step; voltages are those applied over the last sub-step.
struct DriveOutput {
  double time_s = 0.0;
  double motor_speed_rad_s = 0.0;
  double motor_angle_rad = 0.0;
  double drum_angle_rad = 0.0;          // motor angle / G
  double rope_paid_out_m = 0.0;         // drum angle * r, positive lowers the load
  double rope_rate_mps = 0.0;           // motor speed * r / G
  double i_d_A = 0.0, i_q_A = 0.0;
  double i_q_ref_A = 0.0;
  double u_d_V = 0.0, u_q_V = 0.0;
  double electromagnetic_torque_Nm = 0.0;  // Formula 13, present currents
  double mean_torque_Nm = 0.0;             // mean T_e over the last Step (the engine's drum force)
  double load_torque_Nm = 0.0;             // F r / (G eta), pay-out sense
  double electrical_power_W = 0.0;         // 1.5 (u_d i_d + u_q i_q); < 0 regenerates
  bool voltage_limited = false;
  bool current_limited = false;
  std::int64_t voltage_limit_count = 0;
  std::int64_t current_limit_count = 0;
  PmsmElectrical electrical;               // the plant's present R_s, L_d, L_q
};

class Drive {
 public:
  /// Validates (std::invalid_argument on bad values) and designs both loops from the
  /// nominal parameters. Starts at rest, currents zero, drive time 0.
  explicit Drive(DriveParams params);

  /// Advances the drive by dt_s >= 0 and returns the new output.
  const DriveOutput& Step(double speed_reference_rad_s, double rope_tension_N, double dt_s);

  /// The shaft as the engine's drum joint left it (drum in the engine), before Step.
  void SyncShaft(double angle_rad, double speed_rad_s);

  /// Puts the drive at standstill holding rope_tension_N in steady state: currents,
  /// held voltage and both integrators as the loops would settle them. Time, angle and
  /// counters are kept. Use it to start a run with the load already hanging.
  void HoldLoad(double rope_tension_N);

  const DriveOutput& output() const { return output_; }
  const DriveState& state() const { return state_; }
  void set_state(const DriveState& s);

  const DriveParams& params() const { return params_; }
  const CurrentLoopGains& current_gains() const { return current_gains_; }
  const SpeedLoopGains& speed_gains() const { return speed_gains_; }
  double substep_s() const { return substep_s_; }
  double shaft_inertia_kg_m2() const { return load_.inertia_kg_m2; }

 private:
  void ApplyDueChanges();
  void RefreshStepConstants();
  void SubStep(double speed_reference_rad_s);
  void UpdateOutput();

  DriveParams params_;
  CurrentLoopGains current_gains_;
  SpeedLoopGains speed_gains_;
  ShaftLoad load_;           // inertia and friction fixed; load_torque_Nm set per Step
  double substep_s_ = 0.0;
  double voltage_limit_V_ = 0.0;
  int substeps_per_current_ = 1;
  int current_per_speed_ = 1;
  double torque_sum_Nm_ = 0.0;  // scratch of one Step
  PmsmStepConstants step_constants_;  // for state_.electrical; rebuilt when it changes
  DriveState state_;
  DriveOutput output_;
};

}  // namespace heavesim
