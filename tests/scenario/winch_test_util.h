// Field-by-field comparison of the winch's parameter structs (drive, controller,
// predictor, sensors), which have no operator==.
#pragma once

#include <gtest/gtest.h>

#include "scenario/scenario.h"

namespace heavesim::testing_util {

inline void ExpectSameDrive(const DriveParams& a, const DriveParams& b) {
  EXPECT_EQ(a.motor.electrical.R_s_ohm, b.motor.electrical.R_s_ohm);
  EXPECT_EQ(a.motor.electrical.L_d_H, b.motor.electrical.L_d_H);
  EXPECT_EQ(a.motor.electrical.L_q_H, b.motor.electrical.L_q_H);
  EXPECT_EQ(a.motor.psi_f_Wb, b.motor.psi_f_Wb);
  EXPECT_EQ(a.motor.pole_pairs, b.motor.pole_pairs);
  EXPECT_EQ(a.motor.rotor_inertia_kg_m2, b.motor.rotor_inertia_kg_m2);
  EXPECT_EQ(a.winch.gear_ratio, b.winch.gear_ratio);
  EXPECT_EQ(a.winch.drum_radius_m, b.winch.drum_radius_m);
  EXPECT_EQ(a.winch.drum_inertia_kg_m2, b.winch.drum_inertia_kg_m2);
  EXPECT_EQ(a.winch.gear_efficiency, b.winch.gear_efficiency);
  EXPECT_EQ(a.winch.viscous_friction_Nm_s_rad, b.winch.viscous_friction_Nm_s_rad);
  EXPECT_EQ(a.inverter.dc_bus_V, b.inverter.dc_bus_V);
  EXPECT_EQ(a.inverter.current_limit_A, b.inverter.current_limit_A);
  EXPECT_EQ(a.current_loop.rate_Hz, b.current_loop.rate_Hz);
  EXPECT_EQ(a.current_loop.substeps_per_period, b.current_loop.substeps_per_period);
  EXPECT_EQ(a.current_loop.bandwidth_rad_s, b.current_loop.bandwidth_rad_s);
  EXPECT_EQ(a.speed_loop.rate_Hz, b.speed_loop.rate_Hz);
  EXPECT_EQ(a.speed_loop.natural_frequency_rad_s, b.speed_loop.natural_frequency_rad_s);
  EXPECT_EQ(a.speed_loop.damping_ratio, b.speed_loop.damping_ratio);
  EXPECT_EQ(a.speed_loop.design_payload_kg, b.speed_loop.design_payload_kg);
  ASSERT_EQ(a.schedule.size(), b.schedule.size());
  for (size_t i = 0; i < a.schedule.size(); ++i) {
    EXPECT_EQ(a.schedule[i].at_s, b.schedule[i].at_s) << i;
    EXPECT_EQ(a.schedule[i].R_s_ohm, b.schedule[i].R_s_ohm) << i;
    EXPECT_EQ(a.schedule[i].L_d_H, b.schedule[i].L_d_H) << i;
    EXPECT_EQ(a.schedule[i].L_q_H, b.schedule[i].L_q_H) << i;
  }
}

inline void ExpectSameController(const ControllerParams& a, const ControllerParams& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.limits.speed_max_rad_s, b.limits.speed_max_rad_s);
  EXPECT_EQ(a.limits.increment_max_rad_s, b.limits.increment_max_rad_s);
  EXPECT_EQ(a.pi.kp_1_s, b.pi.kp_1_s);
  EXPECT_EQ(a.pi.ki_1_s2, b.pi.ki_1_s2);
  EXPECT_EQ(a.adrc.b0, b.adrc.b0);
  EXPECT_EQ(a.adrc.controller_bandwidth_rad_s, b.adrc.controller_bandwidth_rad_s);
  EXPECT_EQ(a.adrc.observer_bandwidth_rad_s, b.adrc.observer_bandwidth_rad_s);
  EXPECT_EQ(a.mptp.prediction_horizon, b.mptp.prediction_horizon);
  EXPECT_EQ(a.mptp.control_horizon, b.mptp.control_horizon);
  EXPECT_EQ(a.mptp.q_weight, b.mptp.q_weight);
  EXPECT_EQ(a.mptp.r_weight, b.mptp.r_weight);
  EXPECT_EQ(a.mptp.form, b.mptp.form);
  EXPECT_EQ(a.qp.max_iterations, b.qp.max_iterations);
  EXPECT_EQ(a.qp.dual_tolerance, b.qp.dual_tolerance);
  EXPECT_EQ(a.pso.swarm_size, b.pso.swarm_size);
  EXPECT_EQ(a.pso.iterations, b.pso.iterations);
  EXPECT_EQ(a.pso.inertia, b.pso.inertia);
  EXPECT_EQ(a.pso.cognitive, b.pso.cognitive);
  EXPECT_EQ(a.pso.social, b.pso.social);
  EXPECT_EQ(a.pso.velocity_clamp, b.pso.velocity_clamp);
  EXPECT_EQ(a.pso.penalty_factor, b.pso.penalty_factor);
  EXPECT_EQ(a.seed, b.seed);
}

inline void ExpectSameControl(const ControlParams& a, const ControlParams& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.plugin_path, b.plugin_path);
  EXPECT_EQ(a.period_s, b.period_s);
  EXPECT_EQ(a.speed_max_mps, b.speed_max_mps);
  EXPECT_EQ(a.increment_max_mps, b.increment_max_mps);
  ExpectSameController(a.controller, b.controller);
}

inline void ExpectSamePredict(const PredictorParams& a, const PredictorParams& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.ar_order, b.ar_order);
  EXPECT_EQ(a.ar_forgetting, b.ar_forgetting);
  EXPECT_EQ(a.ar_decimation, b.ar_decimation);
}

inline void ExpectSameSensors(const SensorsParams& a, const SensorsParams& b) {
  EXPECT_EQ(a.noise_sigma_m, b.noise_sigma_m);
  EXPECT_EQ(a.noise_fraction, b.noise_fraction);
  EXPECT_EQ(a.angle_noise_sigma_deg, b.angle_noise_sigma_deg);
  EXPECT_EQ(a.delay_s, b.delay_s);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  ASSERT_EQ(a.dropouts.size(), b.dropouts.size());
  for (size_t i = 0; i < a.dropouts.size(); ++i) {
    EXPECT_EQ(a.dropouts[i].from_s, b.dropouts[i].from_s) << i;
    EXPECT_EQ(a.dropouts[i].to_s, b.dropouts[i].to_s) << i;
  }
  ASSERT_EQ(a.delay_changes.size(), b.delay_changes.size());
  for (size_t i = 0; i < a.delay_changes.size(); ++i) {
    EXPECT_EQ(a.delay_changes[i].at_s, b.delay_changes[i].at_s) << i;
    EXPECT_EQ(a.delay_changes[i].delay_s, b.delay_changes[i].delay_s) << i;
  }
}

}  // namespace heavesim::testing_util
