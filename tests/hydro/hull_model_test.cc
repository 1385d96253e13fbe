// Tests of BuildHullModel: mass, equilibrium, stiffness, damping, mooring; and of
// DampingAndMooring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hydro/hull_forces.h"

namespace heavesim {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;

HullParams Box() {
  HullParams p;  // 40 x 16 x 5, 2 m panels, draft 2 m by default
  // the ratio model, as `hull.database: none` loads it (the coefficients checked here)
  p.database = HullDatabaseSource::kNone;
  p.heave_damping_ratio = kRatioModelHeaveDamping;
  p.roll_damping_ratio = kRatioModelRollDamping;
  p.pitch_damping_ratio = kRatioModelPitchDamping;
  p.roll_eddy_damping = RollEddyDamping::kNone;
  return p;
}

// oracle: with the mass given, a box floats at d = m / (rho L B). The bisection stops
// at 1e-12 m and the clipped volume is exact for a box, so 1e-9 relative (the brief's
// 0.5 % is far looser than needed)
TEST(HullModel, EquilibriumDraftOfABox) {
  HullParams p = Box();
  p.mass_kg = 1.0e6;
  const HullModel h = BuildHullModel(p, kRho, kG);
  const double d = 1.0e6 / (kRho * 40 * 16);
  EXPECT_NEAR(h.equilibrium_draft_m, d, 1e-9 * d);
  EXPECT_NEAR(h.equilibrium_cog_z_m, 5.0 - d, 1e-9);
  EXPECT_EQ(EquilibriumPose(h).position_m, Vec3(0, 0, h.equilibrium_cog_z_m));
}

// oracle: without a mass the hull displaces its design draft, m = rho L B 2 m, and then
// floats at 2 m; defaults: CoG (0, 0, D), radii (0.35 B, 0.25 L, 0.26 L), added mass
// by the ratios (all exact but for rounding)
TEST(HullModel, DefaultsOfABox) {
  const HullModel h = BuildHullModel(Box(), kRho, kG);
  const double m = kRho * 40 * 16 * 2.0;
  EXPECT_NEAR(h.mass_kg, m, 1e-9 * m);
  EXPECT_NEAR(h.equilibrium_draft_m, 2.0, 1e-9);
  EXPECT_EQ(h.cog_in_hull_m, Vec3(0, 0, 5));
  EXPECT_NEAR(h.inertia_kgm2.x(), h.mass_kg * std::pow(0.35 * 16, 2), 1e-6 * h.inertia_kgm2.x());
  EXPECT_NEAR(h.inertia_kgm2.y(), h.mass_kg * std::pow(0.25 * 40, 2), 1e-6 * h.inertia_kgm2.y());
  EXPECT_NEAR(h.inertia_kgm2.z(), h.mass_kg * std::pow(0.26 * 40, 2), 1e-6 * h.inertia_kgm2.z());
  EXPECT_NEAR(h.added_mass_kg.z(), h.mass_kg, 1e-6);
  EXPECT_NEAR(h.added_inertia_kgm2.x(), 0.2 * h.inertia_kgm2.x(), 1e-6);
  EXPECT_EQ(h.length_m, 40.0);
  EXPECT_EQ(h.beam_m, 16.0);
  EXPECT_NEAR(h.mesh_body.vertices_m.front().z(), -5.0, 1e-12);  // relative to the CoG
}

// oracle: box hydrostatics. K33 = rho g L B (wall-sided: buoyancy linear in heave, the
// integration exact, so 1e-6); K44 = rho g V GM, GM = d/2 + B^2 / (12 d) - KG, and K55
// likewise with L (central differences of an odd function: O(h^2) ~ 1e-6, tolerance 1e-5)
TEST(HullModel, StiffnessOfABox) {
  const HullModel h = BuildHullModel(Box(), kRho, kG);
  const double d = 2.0, V = 40 * 16 * d, kg = 5.0;
  EXPECT_NEAR(h.heave_stiffness_Npm, kRho * kG * 40 * 16, 1e-6 * kRho * kG * 40 * 16);
  const double gm_t = d / 2 + 16.0 * 16.0 / (12 * d) - kg,
               gm_l = d / 2 + 40.0 * 40.0 / (12 * d) - kg;
  EXPECT_NEAR(h.roll_stiffness_Nmprad, kRho * kG * V * gm_t, 1e-5 * kRho * kG * V * gm_t);
  EXPECT_NEAR(h.pitch_stiffness_Nmprad, kRho * kG * V * gm_l, 1e-5 * kRho * kG * V * gm_l);
}

// oracle: the definitions, c = 2 zeta sqrt(K (M + A)) and the mooring's natural period
// sqrt((M + A) / K) = T / (2 pi) (exact but for rounding)
TEST(HullModel, DampingAndMooringCoefficients) {
  const HullParams p = Box();
  const HullModel h = BuildHullModel(p, kRho, kG);
  EXPECT_NEAR(h.heave_damping_Nspm,
              2 * kRatioModelHeaveDamping * std::sqrt(h.heave_stiffness_Npm * (h.mass_kg + h.added_mass_kg.z())),
              1e-9 * h.heave_damping_Nspm);
  EXPECT_NEAR(
      h.roll_damping_Nmsprad,
      2 * kRatioModelRollDamping *
          std::sqrt(h.roll_stiffness_Nmprad * (h.inertia_kgm2.x() + h.added_inertia_kgm2.x())),
      1e-9 * h.roll_damping_Nmsprad);
  const double m_eff = h.mass_kg + 0.5 * (h.added_mass_kg.x() + h.added_mass_kg.y());
  const double w = 2 * kPi / p.mooring_period_s;
  EXPECT_NEAR(h.mooring_stiffness_Npm / m_eff, w * w, 1e-12 * w * w);
  EXPECT_NEAR(h.mooring_damping_Nspm, 2 * 0.3 * m_eff * w, 1e-9 * h.mooring_damping_Nspm);
  const double i_eff = h.inertia_kgm2.z() + h.added_inertia_kgm2.z();
  EXPECT_NEAR(h.yaw_mooring_stiffness_Nmprad / i_eff, w * w, 1e-12 * w * w);
}

// oracle: the wrench by its definition, term by term
TEST(HullModel, DampingAndMooringWrench) {
  const HullModel h = BuildHullModel(Box(), kRho, kG);
  const Pose rest = EquilibriumPose(h);
  Pose pose = rest;
  pose.position_m += Vec3(1.0, -2.0, 0.3);
  pose.orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitZ()));
  Twist v;
  v.linear_mps = Vec3(0.5, 0.25, -0.2);
  v.angular_rad_s = Vec3(0.01, -0.02, 0.03);
  const Wrench w = DampingAndMooring(h, pose, v, rest);
  EXPECT_NEAR(w.force_N.x(), -h.mooring_stiffness_Npm * 1.0 - h.mooring_damping_Nspm * 0.5, 1e-6);
  EXPECT_NEAR(w.force_N.y(), h.mooring_stiffness_Npm * 2.0 - h.mooring_damping_Nspm * 0.25, 1e-6);
  EXPECT_NEAR(w.force_N.z(), h.heave_damping_Nspm * 0.2, 1e-6);
  EXPECT_NEAR(w.moment_Nm.z(),
              -h.yaw_mooring_stiffness_Nmprad * 0.1 - h.yaw_mooring_damping_Nmsprad * 0.03, 1e-3);
  // body-axis roll/pitch damping rotated back to the world
  const Vec3 wb = pose.orientation.inverse() * v.angular_rad_s;
  const Vec3 m = pose.orientation *
                 Vec3(-h.roll_damping_Nmsprad * wb.x(), -h.pitch_damping_Nmsprad * wb.y(), 0.0);
  EXPECT_NEAR(w.moment_Nm.x(), m.x(), 1e-6 * std::abs(m.x()));
  EXPECT_NEAR(w.moment_Nm.y(), m.y(), 1e-6 * std::abs(m.y()));
}

// oracle: a hull whose CoG is above its transverse metacentre (KM = 1 + 10.7 m) is
// refused with its numbers; so is one heavier than its full displacement
TEST(HullModel, RefusesUnstableOrSinkingHulls) {
  HullParams p = Box();
  p.cog_m = Vec3(0, 0, 15);
  EXPECT_THROW(BuildHullModel(p, kRho, kG), std::runtime_error);
  p = Box();
  p.mass_kg = kRho * 40 * 16 * 5 * 1.01;
  EXPECT_THROW(BuildHullModel(p, kRho, kG), std::runtime_error);
}

// oracle: a differential test, the same box as an OBJ mesh gives the same model
// (assimp keeps floats: 1e-6 relative)
TEST(HullModel, MeshHullEqualsBox) {
  const HullMesh box = MakeBoxHull(40, 16, 5, 2.0);
  const std::string path = ::testing::TempDir() + "heavesim_model_box.obj";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  for (const Vec3& v : box.vertices_m)
    std::fprintf(f, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
  for (const auto& t : box.triangles) std::fprintf(f, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  std::fclose(f);
  HullParams p = Box();
  p.mesh_path = path;
  const HullModel a = BuildHullModel(Box(), kRho, kG), b = BuildHullModel(p, kRho, kG);
  EXPECT_NEAR(b.mass_kg, a.mass_kg, 1e-6 * a.mass_kg);
  EXPECT_NEAR(b.equilibrium_draft_m, a.equilibrium_draft_m, 1e-6);
  EXPECT_NEAR((b.cog_in_hull_m - a.cog_in_hull_m).norm(), 0.0, 1e-6);
  EXPECT_NEAR(b.heave_stiffness_Npm, a.heave_stiffness_Npm, 1e-6 * a.heave_stiffness_Npm);
  EXPECT_NEAR(b.roll_stiffness_Nmprad, a.roll_stiffness_Nmprad, 1e-5 * a.roll_stiffness_Nmprad);
  EXPECT_NEAR(b.pitch_stiffness_Nmprad, a.pitch_stiffness_Nmprad, 1e-5 * a.pitch_stiffness_Nmprad);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace heavesim
