#include "hydro/natural_periods.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hydro/hydro_database.h"

namespace heavesim {
namespace {

// heave only: A(w) = A0 + a1 / (1 + w^2) (falls towards A(inf) = A0), B(w) = b w^2 / (1 + w^4)
HydroDatabase HeaveOnly(double a0, double a1, double b) {
  HydroDatabase db;
  db.source = "crafted";
  for (int i = 1; i <= 120; ++i) {
    const double w = 0.025 * i;
    db.omega_rad_s.push_back(w);
    Mat6 a = Mat6::Zero(), d = Mat6::Zero();
    a(2, 2) = a0 + a1 / (1 + w * w);
    d(2, 2) = b * w * w / (1 + w * w * w * w);
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(d);
  }
  db.added_mass_infinite(2, 2) = a0;
  return db;
}

TEST(NaturalPeriods, TheFixedPointSolvesTheFrequencyDependentBalance) {
  const double mass = 1e6, stiffness = 1.2e6, a0 = 4e5, a1 = 6e5;
  const HydroDatabase db = HeaveOnly(a0, a1, 1e5);
  const double period = NaturalPeriodOf(&db, 2, mass, 0.0, stiffness);
  const double w = 2 * kPi / period;
  // the balance at the database's own (interpolated) A(w), to the iteration's precision
  EXPECT_NEAR(w * w * (mass + AddedMassAt(db, w)(2, 2)) / stiffness, 1.0, 1e-9);
  // and not the A(inf) estimate, which here is about 11 % shorter
  const double from_a_inf = 2 * kPi * std::sqrt((mass + a0) / stiffness);
  EXPECT_GT(period / from_a_inf, 1.02);
  // without a database the constant added mass: the classic formula
  EXPECT_NEAR(NaturalPeriodOf(nullptr, 2, mass, a0, stiffness), from_a_inf, 1e-12 * from_a_inf);
  EXPECT_TRUE(std::isinf(NaturalPeriodOf(&db, 2, mass, 0.0, 0.0)));
}

TEST(NaturalPeriods, ASubmergedPendulumSwingsWithItsAddedMassAgainstItsWeightLessBuoyancy) {
  const double g = 9.81, length = 37.0;
  EXPECT_NEAR(PendulumPeriod(length, 1000.0, 0.0, 0.0, g), 2 * kPi * std::sqrt(length / g), 1e-12);
  // 10 t of which 2 t displaced and 1.5 t added: (m + m_a) / (m - rho V) = 11.5 / 8
  EXPECT_NEAR(PendulumPeriod(length, 1e4, 1.5e3, 2e3, g) / PendulumPeriod(length, 1e4, 0.0, 0.0, g),
              std::sqrt(11.5 / 8.0), 1e-12);
  EXPECT_TRUE(std::isinf(PendulumPeriod(length, 1e3, 0.0, 1.2e3, g)));  // it floats
}

TEST(DampingPassivity, AnIndefiniteBlockIsFoundWithItsEigenvalueAndFrequency) {
  HydroDatabase db = HeaveOnly(4e5, 6e5, 1e5);
  for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i) {
    Mat6& b = db.radiation_damping[i];
    b(1, 1) = 2e5;
    b(3, 3) = 5e7;
    b(1, 3) = b(3, 1) = 0.9 * std::sqrt(2e5 * 5e7);  // |rho| = 0.9 < 1: positive definite
  }
  DampingPassivity p = DampingPassivityOf(db);
  EXPECT_TRUE(p.passive());
  EXPECT_TRUE(DampingPassivityWarning(db, p).empty());
  // at 1.5 rad/s alone the sway-roll coupling exceeds what the diagonal allows:
  // scaled eigenvalues 1 -/+ 1.3, the worst -0.3 of 2.3
  const std::size_t k = 59;
  ASSERT_NEAR(db.omega_rad_s[k], 1.5, 1e-12);
  db.radiation_damping[k](1, 3) = db.radiation_damping[k](3, 1) = 1.3 * std::sqrt(2e5 * 5e7);
  p = DampingPassivityOf(db);
  EXPECT_FALSE(p.passive());
  EXPECT_EQ(p.indefinite_frequencies, 1);
  EXPECT_DOUBLE_EQ(p.omega_rad_s, 1.5);
  EXPECT_NEAR(p.relative, -0.3 / 2.3, 1e-9);
  EXPECT_LT(p.worst_eigenvalue, 0.0);
  const std::string warning = DampingPassivityWarning(db, p);
  EXPECT_NE(warning.find("crafted"), std::string::npos) << warning;
  EXPECT_NE(warning.find("1 of 120 frequencies"), std::string::npos) << warning;
  EXPECT_NE(warning.find("1.5 rad/s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("-0.13"), std::string::npos) << warning;
}

}  // namespace
}  // namespace heavesim
