// Winch mechanics between the motor shaft and the rope: motor -> gearbox (ratio G,
// motor turns G times per drum turn) -> drum (radius r) -> rope.
//
//   inputs : rope_tension_N (from the engine), motor angle and speed
//   outputs: load torque at the motor, rope paid out and its rate
//
//   drum angle      theta_drum = theta_m / G
//   rope paid out   s = theta_drum r          (positive pays out, lowers the load;
//                                              Formula 15 read as theta = Delta Z / r in rad)
//   rope rate       s' = w_m r / G
//   load torque     T_L = F r / (G eta)       (acts in the pay-out sense, see pmsm.h)
//   shaft inertia   J = J_rotor + J_drum / G^2
//
// eta is a constant sizing margin, not a loss model: with eta < 1 the load looks
// heavier in both directions (a real gearbox loses power in the direction it flows).
// Keep eta = 1 (the default) when energy must balance. The payload's own inertia is
// not in J: the engine simulates the load and its inertia reaches the drive through
// the rope tension.
//
// Referred to the rope (the engine's drum joint, coordinate s): multiplying
// J w' = T_e + T_L - b w by G eta / r with w = s' G / r gives
//   eta J (G/r)^2 s'' = T_e G eta / r + F - eta b (G/r)^2 s'
// i.e. a mass eta J G^2 / r^2, a damper eta b G^2 / r^2 and the motor's force T_e G eta / r.
#pragma once

namespace heavesim {

struct WinchParams {
  double gear_ratio = 40.0;                  // G: 1528 rpm at the motor for 1 m/s of rope
  double drum_radius_m = 0.25;               // r, to the rope's centre (one layer)
  double drum_inertia_kgm2 = 20.0;          // drum shell + flanges + rope on it
  double gear_efficiency = 1.0;              // eta in (0, 1]
  double viscous_friction_Nmsprad = 0.004;  // b at the motor shaft: ~100 W at 1 m/s

  bool operator==(const WinchParams&) const = default;
};

inline double ShaftInertia(const WinchParams& w, double rotor_inertia_kgm2) {
  return rotor_inertia_kgm2 + w.drum_inertia_kgm2 / (w.gear_ratio * w.gear_ratio);
}

/// T_L at the motor; a rope cannot push, so a negative tension is taken as slack.
inline double LoadTorqueAtMotor(const WinchParams& w, double rope_tension_N) {
  const double tension = rope_tension_N > 0.0 ? rope_tension_N : 0.0;
  return tension * w.drum_radius_m / (w.gear_ratio * w.gear_efficiency);
}

/// The drive's mechanics on the rope coordinate (see above).
struct RopeReflection {
  double mass_kg = 0.0;
  double damping_Nspm = 0.0;
  double force_per_torque_pm = 0.0;  // N of rope force per N m of motor torque
};
inline RopeReflection ReflectOntoRope(const WinchParams& w, double shaft_inertia_kgm2) {
  const double k = w.gear_ratio / w.drum_radius_m;  // motor rad per rope metre
  return {w.gear_efficiency * shaft_inertia_kgm2 * k * k, w.gear_efficiency * w.viscous_friction_Nmsprad * k * k,
          w.gear_efficiency * k};
}

/// Rope metres per motor radian (r / G); rope speed = this * motor speed.
inline double RopePerMotorRadian(const WinchParams& w) {
  return w.drum_radius_m / w.gear_ratio;
}

/// Motor speed (rad/s) for a rope speed (m/s, positive pays out): the conversion a
/// position controller needs for its speed reference.
inline double MotorSpeedForRopeSpeed(const WinchParams& w, double rope_speed_mps) {
  return rope_speed_mps / RopePerMotorRadian(w);
}

}  // namespace heavesim
