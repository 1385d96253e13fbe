#include "sim/simulation.h"

#include <cmath>

#include "pendulum/spherical_pendulum.h"
#include "hydro/static_balance.h"

namespace heavesim {

namespace {
Wrench Lerp(const Wrench& a, const Wrench& b, double w) {
  return {a.force_N + w * (b.force_N - a.force_N), a.moment_Nm + w * (b.moment_Nm - a.moment_Nm)};
}
}  // namespace

EngineDef Simulation::MakeEngineDef(const Scenario& s, const HullModel& hull, const Pose& hull_pose) {
  EngineDef def;
  def.hull_mass_kg = hull.mass_kg;
  def.hull_inertia_kgm2 = hull.inertia_kgm2;
  def.hull_added_mass_kg = hull.added_mass_kg;
  def.hull_added_inertia_kgm2 = hull.added_inertia_kgm2;
  def.hull_initial_pose = hull_pose;
  def.hull_fixed = s.physics.fixed_hull;
  def.boom_tip_from_cog_m = s.crane.boom_tip_m - hull.cog_in_hull_m;
  def.payload_mass_kg = s.payload.mass_kg;
  def.payload_size_m = s.payload.size_m;
  def.rope_length_m = s.rope.length_m;
  def.rope_axial_stiffness_N = s.rope.axial_stiffness_N;
  def.rope_axial_damping_ratio = s.rope.axial_damping_ratio;
  def.initial_alpha_rad = DegToRad(s.rope.initial_alpha_deg);
  def.initial_beta_rad = DegToRad(s.rope.initial_beta_deg);
  def.gravity_mps2 = s.sea.gravity_mps2;
  def.time_step_s = 1.0 / s.physics.rate_hz;
  return def;
}

Simulation::Simulation(const Scenario& scenario, const SimulationOptions& options)
    : scenario_(scenario),
      dt_(1.0 / scenario.physics.rate_hz),
      waves_(WaveField::FromParams(scenario.sea, scenario.seed)),
      hull_(BuildHullModel(scenario.hull, scenario.sea.water_density_kgpm3, scenario.sea.gravity_mps2)),
      payout_(scenario.rope) {
  const Vec3 tip_from_cog = scenario.crane.boom_tip_m - hull_.cog_in_hull_m;
  rest_pose_ = SolveStaticBalance(scenario.hull, hull_, tip_from_cog, scenario.payload.mass_kg,
                                  scenario.sea.water_density_kgpm3, scenario.sea.gravity_mps2)
                   .hull_cog;
  forces_ = MakeHullForces(scenario_.hull, hull_, waves_);
  engine_ = std::make_unique<Engine>(MakeEngineDef(scenario_, hull_, DisplacedPose(rest_pose_, scenario.hull)));
  hydro_every_ = std::max(1, static_cast<int>(std::lround(scenario.physics.rate_hz / scenario.hull.hydro_rate_hz)));
  steps_since_hydro_ = hydro_every_;  // update on the first step
  load_z0_ = engine_->state().load.position_m.z();
  tip_z0_ = engine_->state().boom_tip_m.z();
  initial_length_m_ = scenario.rope.length_m;
  if (scenario.control.mode != WinchMode::kPassive && !options.force_passive) {
    winch_loop_ = std::make_unique<WinchLoop>(scenario_, options.plugin_config, options.passive,
                                              engine_->state(), dt_);
  }
}

double Simulation::SetpointZ(double payout_length_m) const {
  // the load is to follow the pay-out profile alone: down by what has been paid out
  return load_z0_ - (payout_length_m - initial_length_m_);
}

Simulation::~Simulation() = default;

Wrench Simulation::HydroWrench() {
  // pressure integration is the expensive part: run it at hull.hydro_rate_hz and
  // extrapolate linearly in between (second-order accurate, no lag)
  const EngineState& s = engine_->state();
  if (steps_since_hydro_ >= hydro_every_) {
    hydro_previous_ = hydro_last_;
    hydro_has_previous_ = hydro_updates_++ > 0;
    hydro_last_ = forces_->Compute(s.hull_cog, s.time_s);
    steps_since_hydro_ = 0;
  }
  Wrench w = hydro_last_;
  if (hydro_has_previous_) {
    w = Lerp(hydro_previous_, hydro_last_, 1.0 + double(steps_since_hydro_) / hydro_every_);
  }
  ++steps_since_hydro_;
  w += DampingAndMooring(hull_, s.hull_cog, s.hull_twist, rest_pose_);
  return w;
}

void Simulation::Step() {
  const double t = engine_->state().time_s;
  if (!scenario_.physics.fixed_hull) {
    applied_ = HydroWrench();
    engine_->SetHullWrench(applied_);
  }
  const double setpoint = SetpointZ(payout_.state().length_m);
  const PayoutState profile = payout_.Advance(t, dt_);
  if (winch_loop_) {
    const hs_winch_command cmd = winch_loop_->Command(engine_->state(), profile, setpoint);
    engine_->SetWinch(cmd.winch_length_m, cmd.winch_rate_mps);
  } else {
    engine_->SetWinch(profile.length_m, profile.rate_mps);
  }
  engine_->Step();
}

SimSample Simulation::Sample() const {
  SimSample out;
  const EngineState& s = engine_->state();
  out.time_s = s.time_s;
  out.engine = s;
  out.swing = SwingAnglesFromRope(s.load.position_m - s.boom_tip_m);
  out.wave_elevation_m = waves_.Elevation(s.hull_cog.position_m.x(), s.hull_cog.position_m.y(), s.time_s);
  out.load_heave_m = s.load.position_m.z() - load_z0_;
  out.boom_tip_heave_m = s.boom_tip_m.z() - tip_z0_;
  out.hull_heave_m = s.hull_cog.position_m.z() - rest_pose_.position_m.z();
  out.swing_heave_m = SwingHeave(s.rope_length_m, out.swing.alpha_rad, out.swing.beta_rad);
  out.setpoint_z_m = SetpointZ(payout_.state().length_m);
  out.load_error_m = s.load.position_m.z() - out.setpoint_z_m;
  out.reference_m = TrueReference(s, out.setpoint_z_m, StaticStretchFactor(scenario_));
  if (winch_loop_) {
    out.measured_reference_m = winch_loop_->measured_reference_m();
    out.predicted_reference_m = winch_loop_->predicted_reference_m();
  }
  return out;
}

}  // namespace heavesim
