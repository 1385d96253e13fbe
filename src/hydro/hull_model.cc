// HullModel from HullParams: mesh, mass properties, still-water equilibrium, hydrostatic
// stiffness, radiation damping and the soft mooring; and the damping/mooring wrench.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/format_number.h"
#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"
#include "hydro/roll_damping.h"

namespace heavesim {
namespace {

// volume below the plane z = h of a mesh in its own frame, level: the still-water
// buoyancy per unit rho g with the waterline at h (the cap at z = h carries p = 0, so
// the open clipped surface gives the closed solid's volume)
double VolumeBelow(const HullMesh& mesh, const std::vector<hydro_internal::IntegrationTriangle>& triangles,
                   double h, std::vector<double>& p) {
  Pose pose;
  pose.position_m = Vec3(0, 0, -h);
  return hydro_internal::StillWaterWrench(mesh, triangles, pose, 1.0, p).force_N.z();
}

std::string Num(double x) { return PrintfNumber("%.6g", x); }

// linear damping (a fraction of critical, with the hull's added mass) and the soft
// mooring; remade when a database replaces the added mass
void SetDampingAndMooring(const HullParams& params, HullModel& hull) {
  // linear radiation damping: a fraction of critical, 2 zeta sqrt(K (M + A)) per DOF
  const auto critical = [](double k, double m) { return 2.0 * std::sqrt(k * m); };
  hull.heave_damping_Nspm =
      params.heave_damping_ratio *
      critical(hull.heave_stiffness_Npm, hull.mass_kg + hull.added_mass_kg.z());
  hull.roll_damping_Nmsprad =
      params.roll_damping_ratio *
      critical(hull.roll_stiffness_Nmprad, hull.inertia_kgm2.x() + hull.added_inertia_kgm2.x());
  hull.pitch_damping_Nmsprad =
      params.pitch_damping_ratio *
      critical(hull.pitch_stiffness_Nmprad, hull.inertia_kgm2.y() + hull.added_inertia_kgm2.y());

  // soft mooring with natural period T: K = M_eff (2 pi / T)^2, c = 2 zeta M_eff (2 pi / T).
  // One stiffness serves surge and sway, so M_eff is the mass plus the mean of the surge
  // and sway added masses; yaw uses the yaw inertia plus its added inertia. T <= 0: none.
  if (params.mooring_period_s > 0.0) {
    const double w = 2.0 * kPi / params.mooring_period_s;
    const double m_eff = hull.mass_kg + 0.5 * (hull.added_mass_kg.x() + hull.added_mass_kg.y());
    const double i_eff = hull.inertia_kgm2.z() + hull.added_inertia_kgm2.z();
    hull.mooring_stiffness_Npm = m_eff * w * w;
    hull.mooring_damping_Nspm = 2.0 * params.mooring_damping_ratio * m_eff * w;
    hull.yaw_mooring_stiffness_Nmprad = i_eff * w * w;
    hull.yaw_mooring_damping_Nmsprad = 2.0 * params.mooring_damping_ratio * i_eff * w;
  }
}

}  // namespace

HullModel BuildHullModel(const HullParams& params, double rho_kgpm3, double g_mps2) {
  HullModel hull;
  const HullMesh mesh =
      params.mesh_path.empty()
          ? MakeBoxHull(params.length_m, params.beam_m, params.depth_m, params.panel_size_m)
          : LoadHullMesh(params.mesh_path, params.panel_size_m);
  const std::string where = params.mesh_path.empty() ? std::string("hull (box)") : params.mesh_path;
  const Bounds bounds = ComputeBounds(mesh);
  const Vec3 extent = bounds.max_m - bounds.min_m;
  const std::vector<hydro_internal::IntegrationTriangle> triangles = hydro_internal::MakeIntegrationTriangles(mesh);
  std::vector<double> p;
  const double total_volume = VolumeBelow(mesh, triangles, bounds.max_m.z(), p);
  if (!(total_volume > 0.0)) {
    throw std::runtime_error(where + ": the mesh encloses no volume (is it closed?)");
  }

  // mass: given, or what the hull displaces at the design draft (2 m by default),
  // from the clipped mesh so that a mesh hull gets its own displacement
  if (params.mass_kg) {
    hull.mass_kg = *params.mass_kg;
  } else {
    const double draft = params.draft_m.value_or(2.0);
    hull.mass_kg = rho_kgpm3 * VolumeBelow(mesh, triangles, bounds.min_m.z() + draft, p);
  }
  if (!(hull.mass_kg > 0.0) || hull.mass_kg >= rho_kgpm3 * total_volume) {
    throw std::runtime_error(where + ": mass " + Num(hull.mass_kg) + " kg must be > 0 and below " +
                             "the full displacement " + Num(rho_kgpm3 * total_volume) + " kg");
  }

  // centre of gravity: given, or the centre of the deck (bounds centre x, y at max z):
  // deck cargo and the crane raise KG; for the box that is (0, 0, depth)
  const Vec3 cog =
      params.cog_m.value_or(Vec3(0.5 * (bounds.min_m.x() + bounds.max_m.x()),
                                 0.5 * (bounds.min_m.y() + bounds.max_m.y()), bounds.max_m.z()));
  hull.cog_in_hull_m = cog;
  hull.length_m = extent.x();
  hull.beam_m = extent.y();

  // inertia from radii of gyration, default (0.35 B, 0.25 L, 0.26 L) of the bounds
  const Vec3 radii = params.radii_of_gyration_m.value_or(
      Vec3(0.35 * extent.y(), 0.25 * extent.x(), 0.26 * extent.x()));
  hull.inertia_kgm2 = hull.mass_kg * radii.cwiseProduct(radii);
  hull.added_mass_kg = hull.mass_kg * params.added_mass_ratio;
  hull.added_inertia_kgm2 = hull.inertia_kgm2.cwiseProduct(params.added_inertia_ratio);

  hull.mesh_body = mesh;
  for (Vec3& v : hull.mesh_body.vertices_m) v -= cog;
  const std::vector<hydro_internal::IntegrationTriangle> body_triangles =
      hydro_internal::MakeIntegrationTriangles(hull.mesh_body);

  // equilibrium waterline h (hull frame): buoyancy = weight for the level hull. The
  // volume is monotone in h, so bisection always converges; 1e-12 m is far below any
  // effect and takes ~45 evaluations of a few microseconds each
  const double target = hull.mass_kg / rho_kgpm3;
  double lo = bounds.min_m.z(), hi = bounds.max_m.z();
  while (hi - lo > 1e-12 * std::max(1.0, extent.z())) {
    const double mid = 0.5 * (lo + hi);
    (VolumeBelow(mesh, triangles, mid, p) < target ? lo : hi) = mid;
  }
  const double waterline = 0.5 * (lo + hi);
  hull.equilibrium_draft_m = waterline - bounds.min_m.z();
  hull.equilibrium_cog_z_m = cog.z() - waterline;

  // hydrostatic stiffness by central differences of the still-water wrench about the
  // CoG at the equilibrium pose, so any shape works. The box's wrench is linear in heave
  // and odd in roll and pitch, so the O(h^2) error is ~1e-6 relative or less.
  const double rho_g = rho_kgpm3 * g_mps2;
  const Pose rest = EquilibriumPose(hull);
  const auto wrench = [&](const Vec3& dz, const Quat& q) {
    Pose pose = rest;
    pose.position_m += dz;
    pose.orientation = q;
    return hydro_internal::StillWaterWrench(hull.mesh_body, body_triangles, pose, rho_g, p);
  };
  const double hz = 1e-3 * extent.z(), ha = 1e-3;
  hull.heave_stiffness_Npm = -(wrench(Vec3(0, 0, hz), Quat::Identity()).force_N.z() -
                               wrench(Vec3(0, 0, -hz), Quat::Identity()).force_N.z()) /
                             (2 * hz);
  const auto tilt = [&](const Vec3& axis, double angle) {
    return wrench(Vec3::Zero(), Quat(Eigen::AngleAxisd(angle, axis))).moment_Nm;
  };
  hull.roll_stiffness_Nmprad =
      -(tilt(Vec3::UnitX(), ha).x() - tilt(Vec3::UnitX(), -ha).x()) / (2 * ha);
  hull.pitch_stiffness_Nmprad =
      -(tilt(Vec3::UnitY(), ha).y() - tilt(Vec3::UnitY(), -ha).y()) / (2 * ha);
  if (!(hull.heave_stiffness_Npm > 0) || !(hull.roll_stiffness_Nmprad > 0) ||
      !(hull.pitch_stiffness_Nmprad > 0)) {
    throw std::runtime_error(
        where + ": the hull is not stable at its equilibrium: stiffness heave " +
        Num(hull.heave_stiffness_Npm) + " N/m, roll " + Num(hull.roll_stiffness_Nmprad) +
        " N m/rad, pitch " + Num(hull.pitch_stiffness_Nmprad) + " N m/rad (centre of gravity " +
        "too high?)");
  }

  if (params.roll_eddy_damping == RollEddyDamping::kIkedaBarge)
    hull.roll_eddy_damping_Nms2 = EddyRollDampingQuadratic(mesh, waterline, cog.z(), rho_kgpm3);
  SetDampingAndMooring(params, hull);
  return hull;
}

void UseDatabaseAddedMass(const HullParams& params, const Vec6& added_mass_diagonal, HullModel& hull) {
  hull.added_mass_kg = added_mass_diagonal.head<3>();
  hull.added_inertia_kgm2 = added_mass_diagonal.tail<3>();
  SetDampingAndMooring(params, hull);
}

Pose EquilibriumPose(const HullModel& hull) {
  Pose pose;
  pose.position_m = Vec3(0.0, 0.0, hull.equilibrium_cog_z_m);
  return pose;
}

Wrench DampingAndMooring(const HullModel& hull, const Pose& cog_pose, const Twist& cog_twist,
                         const Pose& rest) {
  Wrench w;
  const Eigen::Matrix3d R = cog_pose.orientation.toRotationMatrix();
  // heave damping on the world vertical velocity; roll and pitch damping on the body-axis
  // rates (the stiffness and inertia they derive from are body-axis quantities)
  w.force_N.z() = -hull.heave_damping_Nspm * cog_twist.linear_mps.z();
  const Vec3 omega_body = R.transpose() * cog_twist.angular_rad_s;
  const double roll_rate = omega_body.x();
  w.moment_Nm = R * Vec3(-(hull.roll_damping_Nmsprad + hull.roll_eddy_damping_Nms2 * std::abs(roll_rate)) * roll_rate,
                         -hull.pitch_damping_Nmsprad * omega_body.y(), 0.0);
  // mooring: horizontal spring-damper to the rest position, world axes
  const Vec3 offset = cog_pose.position_m - rest.position_m;
  w.force_N.x() += -hull.mooring_stiffness_Npm * offset.x() -
                   hull.mooring_damping_Nspm * cog_twist.linear_mps.x();
  w.force_N.y() += -hull.mooring_stiffness_Npm * offset.y() -
                   hull.mooring_damping_Nspm * cog_twist.linear_mps.y();
  // yaw: heading of the body x axis in the horizontal plane, against the rest heading
  const Eigen::Matrix3d R0 = rest.orientation.toRotationMatrix();
  const double yaw_error =
      std::remainder(std::atan2(R(1, 0), R(0, 0)) - std::atan2(R0(1, 0), R0(0, 0)), 2.0 * kPi);
  w.moment_Nm.z() += -hull.yaw_mooring_stiffness_Nmprad * yaw_error -
                     hull.yaw_mooring_damping_Nmsprad * cog_twist.angular_rad_s.z();
  return w;
}

std::unique_ptr<HullForceModelBase> MakeHullForces(const HullParams& params, const HullModel& hull,
                                                   const WaveField& waves) {
  if (params.forces == HullForceModel::kLinear) return std::make_unique<LinearHullForces>(hull, waves.gravity_mps2());
  if (params.forces == HullForceModel::kPaper) {
    return std::make_unique<PaperHullForces>(hull, waves, params.paper_reading);
  }
  return std::make_unique<PressureHullForces>(hull, waves);
}

}  // namespace heavesim
