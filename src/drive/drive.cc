#include "drive/drive.h"

#include <cmath>
#include <utility>

namespace heavesim {

Drive::Drive(DriveParams params) : params_(std::move(params)) {
  ValidateDriveParams(params_);

  // rates: h is the electrical sub-step; the loop periods are whole numbers of it
  substeps_per_current_ = params_.current_loop.substeps_per_period;
  current_per_speed_ =
      static_cast<int>(std::lround(params_.current_loop.rate_Hz / params_.speed_loop.rate_Hz));
  substep_s_ = 1.0 / (params_.current_loop.rate_Hz * substeps_per_current_);
  voltage_limit_V_ = VoltageLimit(params_);

  // the shaft and the loop designs, from the nominal (unscheduled) motor
  load_.inertia_kg_m2 = ShaftInertia(params_.winch, params_.motor.rotor_inertia_kgm2);
  load_.viscous_Nm_s_rad = params_.winch.viscous_friction_Nmsprad;
  current_gains_ = DesignCurrentLoop(params_.motor, params_.current_loop);
  const double rope_per_rad = RopePerMotorRadian(params_.winch);
  const double design_inertia =
      load_.inertia_kg_m2 + params_.speed_loop.design_payload_kg * rope_per_rad * rope_per_rad;
  speed_gains_ = DesignSpeedLoop(design_inertia, TorqueConstant(params_.motor),
                                 params_.inverter.current_limit_A, params_.speed_loop);
  speed_gains_.max_acceleration_rad_s2 = params_.speed_loop.max_acceleration_mps2 / rope_per_rad;

  state_.electrical = params_.motor.electrical;
  RefreshStepConstants();
  ApplyDueChanges();
  UpdateOutput();
}

void Drive::RefreshStepConstants() {
  step_constants_ = PrecomputeSubStep(params_.motor, state_.electrical, load_, substep_s_);
}

void Drive::ApplyDueChanges() {
  // a change takes effect from the first sub-step that starts at or after at_s
  const double now = static_cast<double>(state_.tick) * substep_s_;
  const double eps = 1e-6 * substep_s_;
  const int n = static_cast<int>(params_.schedule.size());
  const int first = state_.next_change;
  while (state_.next_change < n && params_.schedule[state_.next_change].at_s <= now + eps) {
    const PmsmChange& c = params_.schedule[state_.next_change++];
    if (c.R_s_ohm) state_.electrical.R_s_ohm = *c.R_s_ohm;
    if (c.L_d_H) state_.electrical.L_d_H = *c.L_d_H;
    if (c.L_q_H) state_.electrical.L_q_H = *c.L_q_H;
  }
  if (state_.next_change > first && !(state_.electrical == step_constants_.electrical))
    RefreshStepConstants();
}

void Drive::SubStep(double speed_reference_rad_s) {
  ApplyDueChanges();
  DriveState& s = state_;

  // the loops, on their own rates; the speed loop first so the current loop sees the
  // new reference in the same instant (cascade order of Figure 7)
  if (s.tick % substeps_per_current_ == 0) {
    const std::int64_t pwm_period = s.tick / substeps_per_current_;
    if (pwm_period % current_per_speed_ == 0) {
      const SpeedLoopCommand sc =
          UpdateSpeedLoop(speed_gains_, speed_reference_rad_s, s.motor.speed_rad_s, &s.speed_loop, load_.load_torque_Nm);
      s.i_q_ref_A = sc.i_q_ref_A;
      s.current_limited = sc.current_limited;
      s.current_limit_count += sc.current_limited ? 1 : 0;
    }
    const double w_e = params_.motor.pole_pairs * s.motor.speed_rad_s;
    const CurrentLoopCommand cc =
        UpdateCurrentLoop(current_gains_, 0.0, s.i_q_ref_A, s.motor.i_d_A, s.motor.i_q_A, w_e,
                          voltage_limit_V_, &s.current_loop);
    s.u_d_V = cc.u_d_V;
    s.u_q_V = cc.u_q_V;
    s.voltage_limited = cc.voltage_limited;
    s.voltage_limit_count += cc.voltage_limited ? 1 : 0;
  }

  // the plant, Formulas 11-14, over one sub-step with the held voltage
  if (params_.electrical_step == ElectricalStep::kPrecomputed)
    torque_sum_Nm_ += PmsmSubStepPrecomputed(step_constants_, load_.load_torque_Nm, s.u_d_V, s.u_q_V, &s.motor);
  else
    torque_sum_Nm_ += PmsmSubStep(params_.motor, s.electrical, load_, s.u_d_V, s.u_q_V, substep_s_, &s.motor);
  ++s.tick;
}

void Drive::SyncShaft(double angle_rad, double speed_rad_s) {
  state_.motor.angle_rad = angle_rad;
  state_.motor.speed_rad_s = speed_rad_s;
  UpdateOutput();
}

const DriveOutput& Drive::Step(double speed_reference_rad_s, double rope_tension_N, double dt_s) {
  // the tension is held over the step (explicit coupling with the engine)
  load_.load_torque_Nm = LoadTorqueAtMotor(params_.winch, rope_tension_N);
  state_.load_torque_Nm = load_.load_torque_Nm;

  // whole sub-steps only; the rest waits for the next call
  state_.unsimulated_s += dt_s;
  const auto n = static_cast<std::int64_t>(std::floor(state_.unsimulated_s / substep_s_ + 1e-6));
  torque_sum_Nm_ = 0.0;
  for (std::int64_t k = 0; k < n; ++k) SubStep(speed_reference_rad_s);
  state_.unsimulated_s -= static_cast<double>(n) * substep_s_;
  // no whole sub-step this time: the torque the last one ended with holds
  state_.step_mean_torque_Nm =
      n > 0 ? torque_sum_Nm_ / static_cast<double>(n)
            : ElectromagneticTorque(params_.motor, state_.electrical, state_.motor.i_d_A, state_.motor.i_q_A);

  ApplyDueChanges();  // so the output at t shows the parameters in force from t on
  UpdateOutput();
  return output_;
}

void Drive::HoldLoad(double rope_tension_N) {
  // standstill: T_e = -T_L with i_d = 0, u_q = R i_q, u_d = 0 (w_e = 0)
  DriveState& s = state_;
  load_.load_torque_Nm = LoadTorqueAtMotor(params_.winch, rope_tension_N);
  s.load_torque_Nm = load_.load_torque_Nm;
  s.motor.speed_rad_s = 0.0;
  s.motor.i_d_A = 0.0;
  s.motor.i_q_A = -load_.load_torque_Nm / TorqueConstant(params_.motor);
  s.i_q_ref_A = s.motor.i_q_A;
  // zero error: the integral is what the feed-forward leaves
  s.speed_loop.integral_A = speed_gains_.tension_feedforward ? 0.0 : s.motor.i_q_A;
  s.speed_loop.reference_lag_rad_s = 0.0;
  s.speed_loop.ramped_reference_rad_s = 0.0;
  s.u_d_V = 0.0;
  s.u_q_V = s.electrical.R_s_ohm * s.motor.i_q_A;
  s.current_loop.integral_d_V = 0.0;
  s.current_loop.integral_q_V = s.u_q_V;  // no feed-forward at w_e = 0
  s.voltage_limited = false;
  s.current_limited = false;
  s.step_mean_torque_Nm = ElectromagneticTorque(params_.motor, s.electrical, s.motor.i_d_A, s.motor.i_q_A);
  UpdateOutput();
}

void Drive::set_state(const DriveState& s) {
  state_ = s;
  load_.load_torque_Nm = s.load_torque_Nm;
  if (!(state_.electrical == step_constants_.electrical)) RefreshStepConstants();
  UpdateOutput();
}

void Drive::UpdateOutput() {
  const DriveState& s = state_;
  const double rope_per_rad = RopePerMotorRadian(params_.winch);
  DriveOutput& o = output_;
  o.time_s = static_cast<double>(s.tick) * substep_s_;
  o.motor_speed_rad_s = s.motor.speed_rad_s;
  o.motor_angle_rad = s.motor.angle_rad;
  o.drum_angle_rad = s.motor.angle_rad / params_.winch.gear_ratio;
  o.rope_paid_out_m = s.motor.angle_rad * rope_per_rad;
  o.rope_rate_mps = s.motor.speed_rad_s * rope_per_rad;
  o.i_d_A = s.motor.i_d_A;
  o.i_q_A = s.motor.i_q_A;
  o.i_q_ref_A = s.i_q_ref_A;
  o.u_d_V = s.u_d_V;
  o.u_q_V = s.u_q_V;
  o.electromagnetic_torque_Nm =
      ElectromagneticTorque(params_.motor, s.electrical, s.motor.i_d_A, s.motor.i_q_A);
  o.mean_torque_Nm = s.step_mean_torque_Nm;
  o.load_torque_Nm = s.load_torque_Nm;
  o.electrical_power_W = ElectricalPower(s.u_d_V, s.u_q_V, s.motor.i_d_A, s.motor.i_q_A);
  o.voltage_limited = s.voltage_limited;
  o.current_limited = s.current_limited;
  o.voltage_limit_count = s.voltage_limit_count;
  o.current_limit_count = s.current_limit_count;
  o.electrical = s.electrical;
}

}  // namespace heavesim
