// The viscous roll damping (hydro/roll_damping.h) in the whole loop: a free roll decay of
// the barge with only the bilge eddies damping it, against an independent integration of
// the one-degree-of-freedom equation (I + A44) phi'' + B_q |phi'| phi' + C44 phi = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/simulation.h"
#include "still_water_barge.h"

namespace heavesim {
namespace {

double RollOf(const Quat& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(2, 1), R(2, 2));
}

// the still-water barge with linear hydrostatics (the paper force model, no waves), the
// ratio model's added inertia and no linear roll damping, so that roll is the one-DOF
// equation above
Scenario RollDecay(double initial_roll_deg) {
  Scenario s = StillWaterBarge("roll_eddy");
  s.hull.database = HullDatabaseSource::kNone;
  s.hull.forces = HullForceModel::kPaper;
  s.hull.roll_damping_ratio = 0.0;
  s.hull.roll_eddy_damping = RollEddyDamping::kIkedaBarge;
  s.hull.initial_roll_deg = initial_roll_deg;
  return s;
}

// RK4 at 1 ms of the one-DOF equation: an independent solution of the same physics
struct OneDof {
  double inertia, damping_q, stiffness;
  double Accel(double x, double v) const { return -(damping_q * std::abs(v) * v + stiffness * x) / inertia; }
  void Step(double& x, double& v, double h) const {
    const double k1x = v, k1v = Accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = Accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = Accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = Accel(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
};

// Tolerance: the engine steps at 1 kHz with the damping held over each step, and its
// hydrostatics restore with the tilt of the body axis (sin phi, 0.2 % softer at 6 deg);
// over three roll periods the two stay within 0.1 % of the initial angle, bounded here
// at 1 %. Without the eddy damping the angle would not decay (the gap would then be the
// whole decay, ~70 % of the initial angle), so the bound tells the two apart.
TEST(RollEddyDecay, TheBargeDecaysAsTheOneDofQuadraticEquationSays) {
  const double phi0_deg = 6.0;
  Simulation sim(RollDecay(phi0_deg));
  const HullModel& hull = sim.hull();
  ASSERT_GT(hull.roll_eddy_damping_Nms2, 0.0);
  const OneDof ode{hull.inertia_kgm2.x() + hull.added_inertia_kgm2.x(), hull.roll_eddy_damping_Nms2,
                   hull.roll_stiffness_Nmprad};
  const double phi0 = DegToRad(phi0_deg), period = 2 * kPi * std::sqrt(ode.inertia / ode.stiffness);
  double x = phi0, v = 0.0, worst = 0.0, ode_peak_last = 0.0, sim_peak_last = 0.0;
  double prev_x = x, prev_prev_x = x, prev_s = phi0, prev_prev_s = phi0;
  const double rest = RollOf(sim.rest_pose().orientation);
  while (sim.time_s() < 3 * period) {
    const double h = sim.dt_s();
    sim.Step();
    ode.Step(x, v, h);
    const double s = RollOf(sim.engine_state().hull_cog.orientation) - rest;
    worst = std::max(worst, std::abs(s - x));
    if (prev_x > prev_prev_x && prev_x >= x && prev_x > 0) ode_peak_last = prev_x;
    if (prev_s > prev_prev_s && prev_s >= s && prev_s > 0) sim_peak_last = prev_s;
    prev_prev_x = prev_x;
    prev_x = x;
    prev_prev_s = prev_s;
    prev_s = s;
  }
  std::printf("period %.3f s, B_q %.4g N m s^2; after 3 periods: engine %.3f deg, one-DOF %.3f deg; worst gap %.4f deg\n",
              period, ode.damping_q, RadToDeg(sim_peak_last), RadToDeg(ode_peak_last), RadToDeg(worst));
  ASSERT_GT(ode_peak_last, 0.0);
  EXPECT_LT(ode_peak_last, 0.8 * phi0);  // the physics decays (a check of the test itself)
  EXPECT_LT(worst, 0.01 * phi0);
  EXPECT_NEAR(sim_peak_last, ode_peak_last, 0.01 * phi0);
}

}  // namespace
}  // namespace heavesim
