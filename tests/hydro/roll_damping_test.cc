// Tests of the viscous roll damping (hydro/roll_damping.h): Ikeda's barge formula summed
// over the hull's sections against its closed form for the box, the quadratic law's
// energy per cycle against the equivalent linear damping's, and the moment
// DampingAndMooring applies.
#include <gtest/gtest.h>

#include <cmath>

#include "hydro/hull_forces.h"
#include "hydro/roll_damping.h"

namespace heavesim {
namespace {

constexpr double kRho = 1025.0, kG = 9.81;

// The default barge: 40 x 16 m, 2 m draught, CoG at the deck (5 m above the keel), so the
// roll axis is 3 m above the waterline, OG = -3 m. By hand: H0 = 4, OG/d = -1.5,
// (16 + 1 + 1.5)(16 + 2.5^2) = 411.625, B_q = 0.75 rho L d^4 411.625 = 2.0252e8 N m s^2.
// The strips cut from the mesh are exact boxes, so only rounding is left: 1e-9.
TEST(RollEddyDamping, TheBoxSectionsSumToIkedasClosedForm) {
  const HullModel hull = BuildHullModel(HullParams{}, kRho, kG);
  EXPECT_NEAR(hull.roll_eddy_damping_Nms2, 0.75 * kRho * 40 * 16 * 411.625, 1e-9 * 2.0252e8);
  // the closed form's equivalent linear damping at two amplitudes and frequencies,
  // converted to B_q, is the same number: B_q does not depend on either
  for (const auto& [phi_a, w] : {std::pair{0.05, 1.04}, std::pair{0.2, 0.6}}) {
    const double b_e = IkedaBargeEddyDamping(kRho, 40.0, 16.0, 2.0, -3.0, phi_a, w);
    EXPECT_NEAR(3 * kPi * b_e / (8 * w * phi_a), hull.roll_eddy_damping_Nms2, 1e-9 * hull.roll_eddy_damping_Nms2);
  }
  // strips of any width give the box's total
  HullMesh mesh = hull.mesh_body;
  for (Vec3& v : mesh.vertices_m) v += hull.cog_in_hull_m;
  EXPECT_NEAR(EddyRollDampingQuadratic(mesh, 2.0, 5.0, kRho, 7), hull.roll_eddy_damping_Nms2,
              1e-9 * hull.roll_eddy_damping_Nms2);
}

// A deeper roll axis shortens the lever to the bilge and damps less; a CoG at the
// waterline (OG = 0) gives (H0^2 + 1)^2 by hand
TEST(RollEddyDamping, TheRollAxisHeightEntersAsTheFormulaSays) {
  HullParams p;
  p.cog_m = Vec3(0.0, 0.0, 2.0);  // at the waterline of the 2 m draught
  const HullModel at_waterline = BuildHullModel(p, kRho, kG);
  EXPECT_NEAR(at_waterline.roll_eddy_damping_Nms2, 0.75 * kRho * 40 * 16 * 17.0 * 17.0, 1e-9 * 1e8);
  EXPECT_LT(at_waterline.roll_eddy_damping_Nms2, BuildHullModel(HullParams{}, kRho, kG).roll_eddy_damping_Nms2);
}

// -B_q |p| p over a cycle of phi = phi_a sin(w t) does the work that -B_E p does, which is
// what "equivalent linear damping" means; midpoint quadrature over 1e5 points is exact
// to ~1e-9 for these smooth integrands
TEST(RollEddyDamping, TheQuadraticLawDissipatesWhatTheEquivalentLinearDampingDoes) {
  const double phi_a = 0.1, w = 1.04;
  const double b_e = IkedaBargeEddyDamping(kRho, 40.0, 16.0, 2.0, -3.0, phi_a, w);
  const double b_q = 3 * kPi * b_e / (8 * w * phi_a);
  const int n = 100000;
  const double dt = 2 * kPi / w / n;
  double work_q = 0.0, work_e = 0.0;
  for (int i = 0; i < n; ++i) {
    const double p = phi_a * w * std::cos(w * (i + 0.5) * dt);
    work_q += b_q * std::abs(p) * p * p * dt;
    work_e += b_e * p * p * dt;
  }
  EXPECT_NEAR(work_q / work_e, 1.0, 1e-6);
}

// the moment is about the body x axis and quadratic in the body roll rate; a pitch rate
// gets none of it
TEST(RollEddyDamping, DampingAndMooringAppliesItOnTheBodyRollRate) {
  HullParams p;
  const HullModel hull = BuildHullModel(p, kRho, kG);
  ASSERT_GT(hull.roll_eddy_damping_Nms2, 0.0);
  Pose pose = EquilibriumPose(hull);
  pose.orientation = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));  // headed 0.5 rad
  const Vec3 body_x = pose.orientation * Vec3::UnitX(), body_y = pose.orientation * Vec3::UnitY();
  Twist twist;
  twist.angular_rad_s = -0.2 * body_x;
  const Wrench rolled = DampingAndMooring(hull, pose, twist, pose);
  const double expected = -(hull.roll_damping_Nmsprad + hull.roll_eddy_damping_Nms2 * 0.2) * -0.2;
  EXPECT_NEAR(rolled.moment_Nm.dot(body_x), expected, 1e-9 * std::abs(expected));
  EXPECT_NEAR(rolled.moment_Nm.dot(body_y), 0.0, 1e-9 * std::abs(expected));
  twist.angular_rad_s = 0.2 * body_y;
  const Wrench pitched = DampingAndMooring(hull, pose, twist, pose);
  EXPECT_NEAR(pitched.moment_Nm.dot(body_y), -hull.pitch_damping_Nmsprad * 0.2, 1e-6);
  EXPECT_NEAR(pitched.moment_Nm.dot(body_x), 0.0, 1e-6);
}

}  // namespace
}  // namespace heavesim
