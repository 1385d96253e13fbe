// Tests of the scheduled changes of the sea (sea.changes): the abrupt switch
// (sea.change_ramp_s = 0) and the cross-fade over sea.change_ramp_s. Each test names its
// oracle and why its tolerance is what it is.
#include "sea/wave_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "regular_sea.h"

namespace heavesim {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.81;

using testing_sea::RegularSea;

// oracle: Case 7 of the paper, heading 45 -> 60 deg at 30 s, with change_ramp_s = 0: the
// direction switches at exactly at_s ("from at_s on"), eta at the origin is continuous (exact: the heading
// does not enter the phase there), and the bound covers both epochs
TEST(ScheduledChange, HeadingSwitchesAtAtS) {
  SeaParams p = RegularSea();
  p.change_ramp_s = 0.0;  // the abrupt switch; the cross-fade is tested below
  p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
  const WaveField f = WaveField::FromParams(p, 1);
  EXPECT_NEAR(f.ComponentsAt(29.999).front().direction_rad, DegToRad(45.0), 1e-15);
  EXPECT_NEAR(f.ComponentsAt(30.0).front().direction_rad, DegToRad(60.0), 1e-15);
  EXPECT_NEAR(f.HeadingAt(29.999), DegToRad(45.0), 1e-15);
  EXPECT_NEAR(f.HeadingAt(31.0), DegToRad(60.0), 1e-15);
  EXPECT_NEAR(f.Elevation(0, 0, 30.0 - 1e-9), f.Elevation(0, 0, 30.0), 1e-8);
  // away from the origin the field itself changes
  EXPECT_GT(std::abs(f.Elevation(40, 0, 29.999999) - f.Elevation(40, 0, 30.0)), 1e-3);
  EXPECT_NEAR(f.MaxElevationBound(), 2.46, 1e-12);
}

// oracle: a period change keeps eta(0, 0, t) continuous (phase re-referenced at at_s,
// tolerance: the 1e-9 s step times a w) and takes the new period and amplitude
TEST(ScheduledChange, PeriodAndAmplitudeOfARegularSea) {
  SeaParams p = RegularSea();
  p.change_ramp_s = 0.0;  // the abrupt switch; the cross-fade is tested below
  p.changes.push_back(SeaChange{12.3, std::nullopt, 1.0, 5.0});
  const WaveField f = WaveField::FromParams(p, 1);
  const WaveComponent after = f.ComponentsAt(13.0).front();
  EXPECT_EQ(after.amplitude_m, 1.0);
  EXPECT_NEAR(after.omega_rad_s, 2.0 * kPi / 5.0, 1e-15);
  EXPECT_NEAR(after.wavenumber_rad_m, after.omega_rad_s * after.omega_rad_s / kG, 1e-15);
  // phase continuity: the cosine's argument at the origin is continuous, so the new
  // amplitude times the old cosine is what we see just after
  const WaveComponent before = f.ComponentsAt(0.0).front();
  const double c_before = std::cos(-before.omega_rad_s * 12.3 + before.phase_rad);
  EXPECT_NEAR(f.Elevation(0, 0, 12.3), 1.0 * c_before, 1e-9);
  EXPECT_NEAR(f.MaxElevationBound(), 2.46, 1e-12);
  // amplitude and period changes are for regular seas only
  SeaParams q;
  q.model = SeaModel::kJonswap;
  q.changes.push_back(SeaChange{5.0, std::nullopt, 1.0, std::nullopt});
  EXPECT_THROW(WaveField::FromParams(q, 1), std::invalid_argument);
}

// the largest step of eta between samples dt apart that a cross-faded field can take at
// (x, y): |d eta / dt| <= sum a w (each set) + |dr / dt| |eta_new - eta_old|, with
// |dr / dt| <= pi / (2 T_ramp) and |eta_new - eta_old| <= 2 sum a
double MaxStep(const WaveField& f, double t_s, double dt_s, double change_ramp_s) {
  double rate = 0.0, sum_a = 0.0;
  for (const WaveComponent& c : f.ComponentsAt(t_s)) {
    rate += std::abs(c.amplitude_m) * c.omega_rad_s;
    sum_a += std::abs(c.amplitude_m);
  }
  if (change_ramp_s > 0.0) rate += kPi / (2.0 * change_ramp_s) * 2.0 * sum_a;
  return rate * dt_s;
}

// oracle: Case 7's heading change 45 -> 60 deg at 30 s, 20 m from the origin along x
// (the bow of the 40 m barge), sampled every 10 ms through the change:
// - cross-faded (change_ramp_s = 10 s): no step exceeds MaxStep, the bound of a
//   continuous field (its own rate times dt); the abrupt switch does exceed it there (the
//   0.29 rad phase jump at the bow of a regular wave), so the check can fail
// - mid-ramp the field is exactly half the old and half the new (1e-12: two sums of
//   cosines added in another order)
// - from at_s + change_ramp_s on it is the new components' field, bit for bit (same
//   operations in the same order as a field made of those components alone)
TEST(ChangeRamp, HeadingChangeIsContinuousAndEndsOnTheNewField) {
  for (const bool regular : {true, false}) {
    SeaParams p = RegularSea();
    if (!regular) {  // the shipped scenarios/irregular/jonswap_hs2.yaml sea
      p.model = SeaModel::kJonswap;
      p.hs_m = 2.0;
      p.tp_s = 8.0;
      p.spreading_s = 10.0;
      p.directions = 8;
    }
    p.ramp_s = 10.0;
    p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
    SeaParams abrupt = p;
    abrupt.change_ramp_s = 0.0;
    ASSERT_EQ(p.change_ramp_s, 10.0);  // the default
    const WaveField f = WaveField::FromParams(p, 1), g = WaveField::FromParams(abrupt, 1);
    const double dt = 0.01, x = 20.0, y = 0.0;
    const double bound = MaxStep(f, 30.0, dt, 10.0);
    double largest = 0.0, largest_abrupt = 0.0;
    for (double t = 25.0; t < 45.0; t += dt) {
      largest = std::max(largest, std::abs(f.Elevation(x, y, t + dt) - f.Elevation(x, y, t)));
      largest_abrupt =
          std::max(largest_abrupt, std::abs(g.Elevation(x, y, t + dt) - g.Elevation(x, y, t)));
    }
    EXPECT_LE(largest, bound) << "regular " << regular;
    if (regular) {
      EXPECT_GT(largest_abrupt, 5.0 * MaxStep(g, 30.0, dt, 0.0));
    }

    const WaveField old_set = WaveField::FromComponents(f.ComponentsAt(29.0));
    const WaveField new_set = WaveField::FromComponents(f.ComponentsAt(30.0));
    EXPECT_NEAR(f.Elevation(x, y, 35.0),
                0.5 * old_set.Elevation(x, y, 35.0) + 0.5 * new_set.Elevation(x, y, 35.0), 1e-12);
    WaveField::WeightedSet sets[2];
    ASSERT_EQ(f.SetsAt(35.0, sets), 2);
    EXPECT_NEAR(sets[0].weight, 0.5, 1e-15);
    EXPECT_NEAR(sets[1].heading_rad, DegToRad(60.0), 1e-15);
    ASSERT_EQ(f.SetsAt(40.0, sets), 1);
    for (double t : {40.0, 41.7, 300.0}) {
      const Vec3 pt(x, 3.0, -2.0);
      EXPECT_EQ(f.Elevation(x, y, t), new_set.Elevation(x, y, t));
      EXPECT_EQ(f.Pressure(pt, t), new_set.Pressure(pt, t));
      EXPECT_EQ(f.KinematicsAt(pt, t).acceleration_mps2, new_set.KinematicsAt(pt, t).acceleration_mps2);
    }
  }
}

// oracle: a regular sea's amplitude and period change, cross-faded: eta at the origin
// steps by no more than the continuous field's bound, and after the ramp the sea is the
// new wave alone (amplitude 1, period 5 s: eta = cos(w t + ph) with the re-referenced phase)
TEST(ChangeRamp, PeriodChangeOfARegularSea) {
  SeaParams p = RegularSea();
  p.changes.push_back(SeaChange{12.3, std::nullopt, 1.0, 5.0});
  const WaveField f = WaveField::FromParams(p, 1);
  const double dt = 0.01;
  double largest = 0.0;
  for (double t = 10.0; t < 25.0; t += dt)
    largest = std::max(largest, std::abs(f.Elevation(0, 0, t + dt) - f.Elevation(0, 0, t)));
  EXPECT_LE(largest, MaxStep(f, 0.0, dt, 10.0));  // the larger (old) wave's bound
  const WaveComponent c = f.ComponentsAt(30.0).front();
  EXPECT_NEAR(f.Elevation(0, 0, 30.0), std::cos(-c.omega_rad_s * 30.0 + c.phase_rad), 1e-9);
}

// oracle: the cross-fade's raised cosine r(t) has a continuous rate (r' = 0 at both
// ends), so the elevation's rate is continuous too; its second difference over dt is
// then bounded by dt^2 times |eta''| <= sum a w^2 + 2 |r'| (sum a w, both sets) +
// |r''| (sum a, both sets), |r'| <= pi / (2 T), |r''| <= pi^2 / (2 T^2). The abrupt
// switch jumps (0.29 rad of phase at the bow) and exceeds that bound a hundredfold.
// The ramp starts at at_s exactly: up to and at at_s the field is the old one bit for bit
// (weights 1 and 0). The pressure cross-fades like the elevation (half and half at
// mid-ramp, 1e-9 of rho g: rounding of sums of ~1e4 Pa), so do the kinematics, and the
// batch path is the single-point path there too (exact).
TEST(ChangeRamp, RateIsContinuousAndTheRampStartsAtAtS) {
  SeaParams p = RegularSea();
  p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
  SeaParams abrupt = p;
  abrupt.change_ramp_s = 0.0;
  const WaveField f = WaveField::FromParams(p, 1), g = WaveField::FromParams(abrupt, 1);
  const double T = p.change_ramp_s, dt = 0.01, x = 20.0, y = 0.0;
  double aw2 = 0.0, aw = 0.0, a = 0.0;
  for (double t : {29.0, 31.0}) {
    for (const WaveComponent& c : f.ComponentsAt(t)) {
      aw2 = std::max(aw2, std::abs(c.amplitude_m) * c.omega_rad_s * c.omega_rad_s);
      aw += std::abs(c.amplitude_m) * c.omega_rad_s;
      a += std::abs(c.amplitude_m);
    }
  }
  const double bound = (aw2 + 2.0 * kPi / (2.0 * T) * aw + kPi * kPi / (2.0 * T * T) * a) * dt * dt;
  double largest = 0.0, largest_abrupt = 0.0;
  for (double t = 25.0; t < 45.0; t += dt) {
    const auto second = [&](const WaveField& w) {
      return std::abs(w.Elevation(x, y, t + dt) - 2.0 * w.Elevation(x, y, t) + w.Elevation(x, y, t - dt));
    };
    largest = std::max(largest, second(f));
    largest_abrupt = std::max(largest_abrupt, second(g));
  }
  EXPECT_LE(largest, bound);
  EXPECT_GT(largest_abrupt, 100.0 * bound);

  const WaveField old_set = WaveField::FromComponents(f.ComponentsAt(29.0));
  const WaveField new_set = WaveField::FromComponents(f.ComponentsAt(30.0));
  for (double t : {29.0, 29.9999, 30.0}) EXPECT_EQ(f.Elevation(x, y, t), old_set.Elevation(x, y, t)) << t;
  EXPECT_NE(f.Elevation(x, y, 30.5), old_set.Elevation(x, y, 30.5));
  const Vec3 pt(x, 3.0, -2.0);
  EXPECT_NEAR(f.Pressure(pt, 35.0), 0.5 * old_set.Pressure(pt, 35.0) + 0.5 * new_set.Pressure(pt, 35.0),
              1e-9 * kRho * kG);
  // and so do the kinematics the load's wave forces read (1e-12 m/s, m/s^2: rounding)
  const WaveField::Kinematics mid = f.KinematicsAt(pt, 35.0), k0 = old_set.KinematicsAt(pt, 35.0),
                              k1 = new_set.KinematicsAt(pt, 35.0);
  EXPECT_NEAR((mid.velocity_mps - 0.5 * (k0.velocity_mps + k1.velocity_mps)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((mid.acceleration_mps2 - 0.5 * (k0.acceleration_mps2 + k1.acceleration_mps2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(mid.velocity_mps, f.ParticleVelocity(pt, 35.0));
  const std::vector<Vec3> pts = {pt, Vec3(-15.0, 4.0, -1.0), Vec3(3.0, -8.0, 0.5)};
  std::vector<double> out;
  for (double t : {31.0, 35.0, 39.9}) {
    f.PressureAt(pts, t, out);
    for (std::size_t j = 0; j < pts.size(); ++j) EXPECT_EQ(out[j], f.Pressure(pts[j], t)) << t;
  }
}

// oracle: one cross-fade at a time; changes closer than change_ramp_s are refused
TEST(ChangeRamp, ChangesCloserThanTheRampAreRefused) {
  SeaParams p = RegularSea();
  p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
  p.changes.push_back(SeaChange{35.0, 90.0, std::nullopt, std::nullopt});
  EXPECT_THROW(WaveField::FromParams(p, 1), std::invalid_argument);
  p.change_ramp_s = 5.0;
  EXPECT_NO_THROW(WaveField::FromParams(p, 1));
}

}  // namespace
}  // namespace heavesim
