#include "sim/fault_monitor.h"

#include <cmath>
#include <cstdio>


namespace heavesim {

FaultLimits FaultLimitsFor(const Scenario& s) {
  FaultLimits f;
  const double weight = s.payload.mass_kg * s.sea.gravity_mps2;
  f.max_tension_N = s.physics.max_tension_factor * weight;
  f.max_stretch_fraction = s.rope.max_stretch_fraction;
  // free fall from the boom tip to the water, ten times over: nothing real is faster
  f.max_load_speed_mps = 10.0 * std::sqrt(2.0 * s.sea.gravity_mps2 * std::max(s.crane.boom_tip_m.z(), 1.0));
  f.elastic_rope = s.rope.axial_stiffness_N > 0.0;
  f.mbl_N = s.rope.mbl_N;
  f.time_step_s = 1.0 / s.physics.rate_hz;
  return f;
}

std::optional<std::string> NonFiniteQuantity(const EngineState& e) {
  auto finite = [](const Vec3& v) { return v.allFinite(); };
  if (!finite(e.hull_cog.position_m)) return "hull position";
  if (!e.hull_cog.orientation.coeffs().allFinite()) return "hull orientation";
  if (!finite(e.hull_twist.linear_mps) || !finite(e.hull_twist.angular_rad_s)) return "hull velocity";
  if (!finite(e.load.position_m)) return "load position";
  if (!finite(e.load_twist.linear_mps)) return "load velocity";
  if (!std::isfinite(e.rope_length_m)) return "rope length";
  if (!std::isfinite(e.rope_tension_N)) return "rope tension";
  return std::nullopt;
}

std::optional<StateStop> CheckState(const EngineState& e, const FaultLimits& limits) {
  // every step passes through here: the messages are formatted only for a stop
  auto at = [&e](const std::string& what, StopKind kind = StopKind::kNumericalFault) {
    char where[96];
    std::snprintf(where, sizeof where, " at t = %.6g s (step %ld)", e.time_s, e.steps);
    return StateStop{kind, what + where, e.time_s, e.rope_tension_N};
  };
  if (const auto bad = NonFiniteQuantity(e)) return at(*bad + " became NaN or inf");
  char message[384];
  // a step that cannot resolve the rope's axial mode diverges: whatever tension that gives
  // is the integration's, not the rope's, so this comes before the breaking load
  if (e.rope_axial_step_ratio > 1.0) {
    std::snprintf(message, sizeof message,
                  "the rope's axial mode (%.4g rad/s on %.4g m of rope) is faster than the physics step resolves "
                  "(omega dt = %.3g, %.3g x the step's stability limit; physics.rate_Hz >= %.4g or a lower "
                  "rope.axial_stiffness_N resolves it)",
                  e.rope_axial_mode_rad_s, e.winch_length_m, e.rope_axial_mode_rad_s * limits.time_step_s,
                  e.rope_axial_step_ratio, std::ceil(e.rope_axial_step_ratio / limits.time_step_s));
    return at(message);
  }
  if (limits.mbl_N > 0.0 && e.rope_tension_N > limits.mbl_N) {
    std::snprintf(message, sizeof message, "rope parted: tension %.4g N above its minimum breaking load rope.mbl_N = %.4g N",
                  e.rope_tension_N, limits.mbl_N);
    return at(message, StopKind::kRopeParted);
  }
  if (e.rope_tension_N > limits.max_tension_N) {
    std::snprintf(message, sizeof message, "rope tension %.4g N exceeds %.4g N (physics.max_tension_factor x payload weight)",
                  e.rope_tension_N, limits.max_tension_N);
    std::string what = message;
    // the inextensible rope's tension is the step's impulse over dt: a snap that large
    // needs the rope's stiffness to have a force
    if (!limits.elastic_rope)
      what += "; on the inextensible rope a re-tautening is an impulse over one step, not a force: give "
              "rope.axial_stiffness_N (EA) for a finite snap load";
    return at(what);
  }
  if (limits.elastic_rope && e.winch_length_m > 0.0) {
    const double stretch = (e.rope_length_m - e.winch_length_m) / e.winch_length_m;
    if (stretch > limits.max_stretch_fraction) {
      std::snprintf(message, sizeof message, "rope stretched by %.3g %% of its length, past rope.max_stretch_fraction (%.3g %%)",
                    100.0 * stretch, 100.0 * limits.max_stretch_fraction);
      return at(message);
    }
  }
  const double speed = e.load_twist.linear_mps.norm();
  if (speed > limits.max_load_speed_mps) {
    std::snprintf(message, sizeof message, "load kinetic energy blew up: speed %.4g m/s above %.4g m/s", speed,
                  limits.max_load_speed_mps);
    return at(message);
  }
  return std::nullopt;
}

}  // namespace heavesim
