// The re-derived Formula (9) against closed forms and an independent Cartesian model.
#include "pendulum/spherical_pendulum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace heavesim {
namespace {

constexpr double kG = 9.81;

SuspensionInput Fixed(double length) { return {Vec3::Zero(), length, 0.0}; }

TEST(SphericalPendulumTest, SmallAnglePeriodOfFixedSuspension) {
  // oracle: 2 pi sqrt(L/g); at 0.5 deg the amplitude correction theta^2/16 is 5e-6
  const double length = 25.0, dt = 1e-3;
  PendulumState s{DegToRad(0.5), 0.0, 0.0, 0.0};
  double t = 0.0, previous = s.alpha_rad;
  std::vector<double> crossings;
  while (t < 60.0) {
    s = PendulumRk4Step(s, Fixed(length), Fixed(length), dt, kG);
    t += dt;
    if (previous < 0.0 && s.alpha_rad >= 0.0) crossings.push_back(t - dt * s.alpha_rad / (s.alpha_rad - previous));
    previous = s.alpha_rad;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(period / (2.0 * kPi * std::sqrt(length / kG)), 1.0, 2e-5);
}

TEST(SphericalPendulumTest, ConicalPendulumKeepsItsCone) {
  // oracle: steady conical motion at Omega = sqrt(g / (L cos(theta))) keeps the cone
  // angle theta; it exercises every coupling term of both equations
  const double length = 25.0, theta = DegToRad(20.0), dt = 1e-3;
  const double omega = std::sqrt(kG / (length * std::cos(theta)));
  PendulumState s{theta, 0.0, 0.0, std::sin(theta) * omega};
  double worst = 0.0;
  for (int k = 0; k < 30000; ++k) {
    s = PendulumRk4Step(s, Fixed(length), Fixed(length), dt, kG);
    worst = std::max(worst, std::abs(std::acos(std::cos(s.alpha_rad) * std::cos(s.beta_rad)) - theta));
  }
  EXPECT_LT(worst, 1e-8);
}

// Independent model: a particle on a rope of prescribed length L(t) in Cartesian
// coordinates, the rope force as a Lagrange multiplier, r'' = f + lambda r.
struct Cartesian {
  Vec3 r, v;
};

TEST(SphericalPendulumTest, AgreesWithCartesianModelForMovingSuspensionAndVaryingLength) {
  const double dt = 1e-3, duration = 30.0;
  auto accel = [](double t) { return Vec3(0.6 * std::sin(0.83 * t), 0.3 * std::cos(0.5 * t), 1.5 * std::sin(0.83 * t)); };
  auto length = [](double t) { return 25.0 + 0.2 * t + 0.5 * std::sin(0.4 * t); };
  auto length_rate = [](double t) { return 0.2 + 0.2 * std::cos(0.4 * t); };
  auto length_acc = [](double t) { return -0.08 * std::sin(0.4 * t); };
  auto input = [&](double t) { return SuspensionInput{accel(t), length(t), length_rate(t)}; };

  PendulumState s{DegToRad(5.0), DegToRad(-3.0), 0.02, 0.01};
  Cartesian c;
  {
    const double ca = std::cos(s.alpha_rad), sa = std::sin(s.alpha_rad);
    const double cb = std::cos(s.beta_rad), sb = std::sin(s.beta_rad);
    const Vec3 u(sa * cb, -sb, -ca * cb);
    const Vec3 e_a(ca, 0, sa), e_b(-sa * sb, -cb, ca * sb);
    const double L = length(0);
    c.r = L * u;
    c.v = length_rate(0) * u + L * (cb * s.alpha_rate_rad_s * e_a + s.beta_rate_rad_s * e_b);
  }
  auto cart_deriv = [&](const Cartesian& x, double t) {
    const Vec3 f = Vec3(0, 0, -kG) - accel(t);
    const double L = length(t);
    const double lambda = (length_rate(t) * length_rate(t) + L * length_acc(t) - x.v.squaredNorm() - x.r.dot(f)) / x.r.squaredNorm();
    return Cartesian{x.v, f + lambda * x.r};
  };
  double t = 0.0, worst = 0.0;
  while (t < duration - 1e-9) {
    s = PendulumRk4Step(s, input(t), input(t + dt), dt, kG);
    // RK4 on the Cartesian model
    const Cartesian k1 = cart_deriv(c, t);
    const Cartesian k2 = cart_deriv({c.r + 0.5 * dt * k1.r, c.v + 0.5 * dt * k1.v}, t + 0.5 * dt);
    const Cartesian k3 = cart_deriv({c.r + 0.5 * dt * k2.r, c.v + 0.5 * dt * k2.v}, t + 0.5 * dt);
    const Cartesian k4 = cart_deriv({c.r + dt * k3.r, c.v + dt * k3.v}, t + dt);
    c.r += dt / 6.0 * (k1.r + 2.0 * k2.r + 2.0 * k3.r + k4.r);
    c.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
    t += dt;
    const double L = c.r.norm();
    const double beta = std::asin(-c.r.y() / L), alpha = std::atan2(c.r.x(), -c.r.z());
    worst = std::max({worst, std::abs(alpha - s.alpha_rad), std::abs(beta - s.beta_rad)});
  }
  // the RK4 interpolation of the input is second order in dt: 1e-6 rad is ample
  EXPECT_LT(worst, 1e-6);
}

TEST(SphericalPendulumTest, TrackAccelerationsFromSecondDifferences) {
  // a boom tip on a parabola has a constant acceleration, recovered exactly
  const double dt = 0.01;
  std::vector<Vec3> tip;
  std::vector<double> len;
  for (int k = 0; k < 10; ++k) {
    const double t = k * dt;
    tip.push_back(Vec3(0.5 * 2.0 * t * t, 0.0, 0.5 * -3.0 * t * t));
    len.push_back(25.0 + 0.2 * t);
  }
  SuspensionTrack track(dt, tip, len);
  for (int k = 0; k < track.samples(); ++k) {
    EXPECT_NEAR(track.At(k).acceleration_mps2.x(), 2.0, 1e-9);
    EXPECT_NEAR(track.At(k).acceleration_mps2.z(), -3.0, 1e-9);
    EXPECT_NEAR(track.At(k).length_rate_mps, 0.2, 1e-9);
  }
}

TEST(SphericalPendulumTest, SwingHeaveFormula10) {
  EXPECT_DOUBLE_EQ(SwingHeave(25.0, 0.0, 0.0), 0.0);
  EXPECT_NEAR(SwingHeave(25.0, 0.1, 0.05), 25.0 * (std::cos(0.1) * std::cos(0.05) - 1.0), 1e-12);
}

}  // namespace
}  // namespace heavesim
