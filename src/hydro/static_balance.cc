#include "hydro/static_balance.h"

#include <Eigen/Dense>
#include <cmath>

#include "sea/wave_field.h"

namespace heavesim {

namespace {
Pose PoseOf(const Pose& base, const Eigen::Vector3d& x) {
  Pose p = base;
  p.position_m.z() = base.position_m.z() + x[0];
  p.orientation = Quat(Eigen::AngleAxisd(x[2], Vec3::UnitY()) * Eigen::AngleAxisd(x[1], Vec3::UnitX())) * base.orientation;
  return p;
}
}  // namespace

StaticBalance SolveStaticBalance(const HullParams& params, const HullModel& hull, const Vec3& tip_from_cog,
                                 double payload_mass_kg, double rho, double g) {
  const WaveField still = WaveField::FromComponents({}, rho, g);
  const auto forces = MakeHullForces(params, hull, still);
  const Pose base = EquilibriumPose(hull);
  const double moment_scale = std::max(hull.beam_m, 1.0);

  // residual: vertical force and roll/pitch moments about the CoG of buoyancy + weights
  auto residual = [&](const Eigen::Vector3d& x) {
    const Pose p = PoseOf(base, x);
    const Wrench w = forces->Compute(p, 0.0);
    const Vec3 payload_weight(0, 0, -payload_mass_kg * g);
    const Vec3 force = w.force_N + Vec3(0, 0, -hull.mass_kg * g) + payload_weight;
    const Vec3 moment = w.moment_Nm + (p.orientation * tip_from_cog).cross(payload_weight);
    return Eigen::Vector3d(force.z(), moment.x() / moment_scale, moment.y() / moment_scale);
  };

  StaticBalance out;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d r = residual(x);
  const Eigen::Vector3d step(1e-4, 1e-6, 1e-6);
  for (out.iterations = 0; out.iterations < 20 && r.norm() > 1e-6 * hull.mass_kg * g; ++out.iterations) {
    Eigen::Matrix3d jacobian;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d hi = x, lo = x;
      hi[i] += step[i];
      lo[i] -= step[i];
      jacobian.col(i) = (residual(hi) - residual(lo)) / (2.0 * step[i]);
    }
    x -= jacobian.fullPivLu().solve(r);
    r = residual(x);
  }
  out.hull_cog = PoseOf(base, x);
  out.residual_N = r.norm();
  return out;
}

Pose DisplacedPose(const Pose& rest, const HullParams& params) {
  return PoseOf(rest, Eigen::Vector3d(params.initial_heave_m, DegToRad(params.initial_roll_deg),
                                      DegToRad(params.initial_pitch_deg)));
}

}  // namespace heavesim
