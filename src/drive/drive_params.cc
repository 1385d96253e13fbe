#include "drive/drive_params.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/field_error.h"

namespace heavesim {

namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& rule, double got) {
  std::ostringstream os;
  os.precision(10);
  os << "must be " << rule << ", got " << got;
  throw FieldErrorException({"drive." + field, os.str()});
}

void Positive(const std::string& field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) Fail(field, "> 0 and finite", v);
}

// true when a / b is an integer to within round-off, one the drive can hold in an int
bool IntegerRatio(double a, double b) {
  const double r = a / b;
  return r >= 1.0 - 1e-9 && r <= 2147483647.0 && std::abs(r - std::round(r)) < 1e-9 * r;
}

}  // namespace

PmsmChange Case8MotorChange() {
  PmsmChange c;
  c.at_s = 30.0;
  c.R_s_ohm = 5.0;
  c.L_d_H = 0.08e-3;
  c.L_q_H = 0.08e-3;
  return c;
}

void ValidateDriveParams(const DriveParams& p) {
  // motor
  Positive("motor.electrical.R_s_ohm", p.motor.electrical.R_s_ohm);
  Positive("motor.electrical.L_d_H", p.motor.electrical.L_d_H);
  Positive("motor.electrical.L_q_H", p.motor.electrical.L_q_H);
  Positive("motor.psi_f_Wb", p.motor.psi_f_Wb);
  if (p.motor.pole_pairs < 1) Fail("motor.pole_pairs", ">= 1", p.motor.pole_pairs);
  Positive("motor.rotor_inertia_kgm2", p.motor.rotor_inertia_kgm2);

  // winch
  Positive("winch.gear_ratio", p.winch.gear_ratio);
  Positive("winch.drum_radius_m", p.winch.drum_radius_m);
  if (!(p.winch.drum_inertia_kgm2 >= 0.0))
    Fail("winch.drum_inertia_kgm2", ">= 0", p.winch.drum_inertia_kgm2);
  if (!(p.winch.gear_efficiency > 0.0 && p.winch.gear_efficiency <= 1.0))
    Fail("winch.gear_efficiency", "in (0, 1]", p.winch.gear_efficiency);
  if (!(p.winch.viscous_friction_Nmsprad >= 0.0))
    Fail("winch.viscous_friction_Nmsprad", ">= 0", p.winch.viscous_friction_Nmsprad);

  // inverter and loops; the loop periods must be whole numbers of sub-steps
  Positive("inverter.dc_bus_V", p.inverter.dc_bus_V);
  Positive("inverter.current_limit_A", p.inverter.current_limit_A);
  Positive("current_loop.rate_Hz", p.current_loop.rate_Hz);
  if (p.current_loop.substeps_per_period < 1)
    Fail("current_loop.substeps_per_period", ">= 1", p.current_loop.substeps_per_period);
  Positive("current_loop.bandwidth_radps", p.current_loop.bandwidth_radps);
  Positive("speed_loop.rate_Hz", p.speed_loop.rate_Hz);
  if (!IntegerRatio(p.current_loop.rate_Hz, p.speed_loop.rate_Hz))
    Fail("speed_loop.rate_Hz", "current_loop.rate_Hz / an integer >= 1", p.speed_loop.rate_Hz);
  Positive("speed_loop.natural_frequency_radps", p.speed_loop.natural_frequency_radps);
  Positive("speed_loop.damping_ratio", p.speed_loop.damping_ratio);
  if (!(p.speed_loop.design_payload_kg >= 0.0))
    Fail("speed_loop.design_payload_kg", ">= 0", p.speed_loop.design_payload_kg);
  if (!(p.speed_loop.setpoint_weight >= 0.0 && p.speed_loop.setpoint_weight <= 1.0))
    Fail("speed_loop.setpoint_weight", "in [0, 1]", p.speed_loop.setpoint_weight);

  // the schedule: ordered in time, physical values
  for (size_t k = 0; k < p.schedule.size(); ++k) {
    const PmsmChange& c = p.schedule[k];
    const std::string at = "schedule[" + std::to_string(k) + "].";
    if (!(c.at_s >= 0.0) || !std::isfinite(c.at_s)) Fail(at + "at_s", ">= 0", c.at_s);
    if (k > 0 && c.at_s < p.schedule[k - 1].at_s)
      Fail(at + "at_s", ">= the previous change's at_s", c.at_s);
    if (c.R_s_ohm) Positive(at + "R_s_ohm", *c.R_s_ohm);
    if (c.L_d_H) Positive(at + "L_d_H", *c.L_d_H);
    if (c.L_q_H) Positive(at + "L_q_H", *c.L_q_H);
  }
}

DriveSizing SizeDrive(const DriveParams& p, double payload_kg, double rope_speed_mps,
                      double acceleration_mps2, double g_mps2) {
  DriveSizing s;
  const PmsmElectrical& e = p.motor.electrical;
  s.torque_constant_Nm_A = TorqueConstant(p.motor);
  s.shaft_inertia_kg_m2 = ShaftInertia(p.winch, p.motor.rotor_inertia_kgm2);
  s.voltage_limit_V = VoltageLimit(p);
  s.motor_speed_rad_s = MotorSpeedForRopeSpeed(p.winch, rope_speed_mps);
  const double w_e = p.motor.pole_pairs * s.motor_speed_rad_s;
  s.back_emf_V = w_e * p.motor.psi_f_Wb;

  // holding: K_t i_q balances T_L (i_d = 0, so the reluctance term of Formula 13 is 0)
  s.hover_torque_Nm = LoadTorqueAtMotor(p.winch, payload_kg * g_mps2);
  s.hover_current_A = s.hover_torque_Nm / s.torque_constant_Nm_A;

  // hoisting at constant speed: steady Formula 11 with i_d = 0
  const double i = s.hover_current_A;
  const double u_q = e.R_s_ohm * i + s.back_emf_V;
  s.hoist_voltage_V = SteadyStateVoltage(p, s.motor_speed_rad_s, i);
  s.hoist_power_W = 1.5 * u_q * i;
  s.hoist_copper_loss_W = 1.5 * e.R_s_ohm * i * i;
  s.rope_power_W = payload_kg * g_mps2 * rope_speed_mps;

  // accelerating the hoist: tension m (g + a) plus the shaft's own inertia
  const double accel_rad_s2 = MotorSpeedForRopeSpeed(p.winch, acceleration_mps2);
  const double torque = LoadTorqueAtMotor(p.winch, payload_kg * (g_mps2 + acceleration_mps2)) +
                        s.shaft_inertia_kg_m2 * accel_rad_s2;
  s.peak_current_A = torque / s.torque_constant_Nm_A;
  s.peak_voltage_V = SteadyStateVoltage(p, s.motor_speed_rad_s, s.peak_current_A);
  return s;
}

DriveReach ReachOfDrive(const DriveParams& p, double tension_N) {
  DriveReach r;
  const double kt = TorqueConstant(p.motor);
  const double load_torque = LoadTorqueAtMotor(p.winch, tension_N);
  r.hover_current_A = load_torque / kt;

  // hoisting (i_q < 0, w < 0) |u| grows monotonically with |w|: bisection on [0, a
  // speed far beyond the back-EMF's reach]
  const double limit = VoltageLimit(p), i = -r.hover_current_A;
  if (SteadyStateVoltage(p, 0.0, i) < limit) {
    double lo = 0.0, hi = limit / (p.motor.pole_pairs * p.motor.psi_f_Wb) * 4.0;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (SteadyStateVoltage(p, -mid, i) < limit ? lo : hi) = mid;
    }
    r.rope_speed_mps = lo * RopePerMotorRadian(p.winch);
  }

  // the torque left over the load accelerates the shaft's inertia (the load's own mass
  // is in the tension's change, which the sizing rule counts separately)
  const double spare = std::max(0.0, kt * p.inverter.current_limit_A - load_torque);
  const double j = ShaftInertia(p.winch, p.motor.rotor_inertia_kgm2);
  const double by_current = spare / j * RopePerMotorRadian(p.winch);
  const double ramp = p.speed_loop.max_acceleration_mps2;
  r.ramp_binds = ramp > 0.0 && ramp < by_current;
  r.rope_acceleration_mps2 = r.ramp_binds ? ramp : by_current;
  return r;
}

}  // namespace heavesim
