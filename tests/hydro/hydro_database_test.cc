// HydroDatabase: interpolation, the symmetric-hull mirror and the change of reference
// point, against values computed here by hand.
#include "hydro/hydro_database.h"

#include <gtest/gtest.h>

#include <cmath>

namespace heavesim {
namespace {

HydroDatabase TwoFrequencies() {
  HydroDatabase db;
  db.omega_rad_s = {0.5, 1.0};
  db.added_mass = {Mat6::Identity() * 2.0, Mat6::Identity() * 4.0};
  db.radiation_damping = {Mat6::Identity(), Mat6::Identity() * 3.0};
  db.heading_rad = {0.0, kPi / 2.0, kPi};
  for (int h = 0; h < 3; ++h) {
    std::vector<Vec6c> row(2);
    for (int i = 0; i < 2; ++i)
      for (int d = 0; d < 6; ++d) row[i](d) = std::complex<double>(h + 10.0 * i + d, -d);
    db.excitation.push_back(row);
  }
  return db;
}

TEST(HydroDatabase, InterpolatesLinearlyHoldsTheFirstAndFallsToTheAsymptotesPastTheLast) {
  HydroDatabase db = TwoFrequencies();
  db.added_mass_infinite = Mat6::Identity() * 1.5;
  ValidateHydroDatabase(db);
  EXPECT_DOUBLE_EQ(AddedMassAt(db, 0.75)(2, 2), 3.0);
  EXPECT_DOUBLE_EQ(AddedMassAt(db, 0.1)(2, 2), 2.0);
  // past the last frequency (1 rad/s): B_N (w_N / w)^2 and A(inf) + (A_N - A(inf)) (w_N / w)^2
  EXPECT_DOUBLE_EQ(RadiationDampingAt(db, 1.0)(4, 4), 3.0);
  EXPECT_DOUBLE_EQ(RadiationDampingAt(db, 5.0)(4, 4), 3.0 / 25.0);
  EXPECT_DOUBLE_EQ(AddedMassAt(db, 2.0)(2, 2), 1.5 + 2.5 / 4.0);
  EXPECT_NEAR(AddedMassAt(db, 1e4)(2, 2), 1.5, 1e-7);
  // halfway in heading and frequency: mean of the four corners
  const Vec6c x = ExcitationAt(db, 0.75, kPi / 4.0);
  EXPECT_NEAR(x(2).real(), 0.5 + 5.0 + 2.0, 1e-12);
  EXPECT_NEAR(x(2).imag(), -2.0, 1e-12);
}

TEST(HydroDatabase, NegativeHeadingsMirrorASymmetricHull) {
  const HydroDatabase db = TwoFrequencies();
  const Vec6c plus = ExcitationAt(db, 0.6, 0.3);
  const Vec6c minus = ExcitationAt(db, 0.6, -0.3);
  for (int d = 0; d < 6; ++d) {
    const double sign = (d == 1 || d == 3 || d == 5) ? -1.0 : 1.0;
    EXPECT_NEAR(std::abs(minus(d) - sign * plus(d)), 0.0, 1e-12) << "dof " << d;
  }
}

TEST(HydroDatabase, MovingTheReferencePointKeepsPowerAndMoments) {
  HydroDatabase db = TwoFrequencies();
  Mat6 b = Mat6::Zero();
  b.diagonal() << 1e5, 2e5, 3e6, 4e7, 5e8, 6e7;
  b(1, 3) = b(3, 1) = 1e6;
  db.radiation_damping = {b, b};
  db.reference_point_m = Vec3(0, 0, 2.0);
  const Vec3 to(1.0, -0.5, 6.0);
  const HydroDatabase moved = MovedTo(db, to);
  // the same rigid motion described at either point dissipates the same power
  Vec6 u_new;
  u_new << 0.3, -0.2, 0.5, 0.01, -0.02, 0.03;
  const Vec3 r = db.reference_point_m - to;
  Vec6 u_old = u_new;
  u_old.head<3>() += u_new.tail<3>().cross(r);
  EXPECT_NEAR(u_new.dot(moved.radiation_damping[0] * u_new), u_old.dot(b * u_old), 1e-6);
  // a force at the old point: the same force, and its moment picks up r x F
  const Vec6c x_old = db.excitation[0][0];
  const Vec6c x_new = moved.excitation[0][0];
  const double k = 0.25 / 9.81;
  const std::complex<double> shift = std::polar(1.0, -k * r.x());  // heading 0: along x
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(std::abs(x_new(d) - x_old(d) * shift), 0.0, 1e-12);
  // r x F written out (Eigen's cross() of complex vectors conjugates)
  const Eigen::Vector3cd f = x_old.head<3>(), m = x_old.tail<3>();
  const Eigen::Vector3cd r_cross_f(r.y() * f.z() - r.z() * f.y(), r.z() * f.x() - r.x() * f.z(),
                                   r.x() * f.y() - r.y() * f.x());
  const Eigen::Vector3cd m_new = (m + r_cross_f) * shift;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(std::abs(x_new(3 + d) - m_new(d)), 0.0, 1e-12);
}

TEST(HydroDatabase, ValidationNamesTheProblem) {
  HydroDatabase db = TwoFrequencies();
  db.omega_rad_s = {1.0, 0.5};
  EXPECT_THROW(ValidateHydroDatabase(db), std::invalid_argument);
  db = TwoFrequencies();
  db.excitation.pop_back();
  try {
    ValidateHydroDatabase(db);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("excitation"), std::string::npos);
  }
}

}  // namespace
}  // namespace heavesim
