// Cummins' equation in the whole loop (sea -> hydro -> engine) with a database made in
// code (tests/hydro/synthetic_database.h): decay tests against the natural periods and
// damping the database implies, small-wave RAOs against the frequency-domain solution
// of the same database, and a resumed run with the radiation memory bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <vector>

#include <Eigen/Eigenvalues>

#include "../hydro/synthetic_database.h"
#include "hydro/frequency_response.h"
#include "sim/simulation.h"
#include "still_water_barge.h"

namespace heavesim {
namespace {

// the still-water barge, hull.forces linear
Scenario LinearHull() {
  Scenario s = StillWaterBarge("cummins");
  s.hull.forces = HullForceModel::kLinear;
  // what the loader does with a database: no ratio damping unless given
  s.hull.heave_damping_ratio = s.hull.roll_damping_ratio = s.hull.pitch_damping_ratio = 0.0;
  // the frequency-domain oracles below are linear: no quadratic roll damping
  s.hull.roll_eddy_damping = RollEddyDamping::kNone;
  return s;
}

CompileOptions WithDatabase(const Scenario& s, testing_db::Synthetic* out = nullptr) {
  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  testing_db::Synthetic synthetic = testing_db::BoxDatabase(hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  if (out) *out = synthetic;
  CompileOptions o;
  o.hydro_database = std::make_shared<HydroDatabase>(synthetic.db);
  return o;
}

double RollOf(const Quat& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(2, 1), R(2, 2));
}
double PitchOf(const Quat& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::asin(-R(2, 0));
}

// the DOF's displacement from rest: heave m, roll and pitch rad
double Dof(const Simulation& sim, int dof) {
  const Pose& p = sim.engine_state().hull_cog;
  const Pose& r = sim.rest_pose();
  if (dof == 2) return p.position_m.z() - r.position_m.z();
  if (dof == 3) return RollOf(p.orientation) - RollOf(r.orientation);
  return PitchOf(p.orientation) - PitchOf(r.orientation);
}

struct Decay {
  double period_s = 0.0;
  double damping_ratio = 0.0;
};

// the damped period from the mean of the up-crossing intervals, the damping ratio from
// the logarithmic decrement of successive positive peaks (delta / sqrt(4 pi^2 + delta^2))
Decay MeasureDecay(Simulation& sim, int dof, double duration_s) {
  std::vector<double> crossings, peaks;
  double x0 = Dof(sim, dof), x1 = x0;
  while (sim.time_s() < duration_s) {
    sim.Step();
    const double x2 = Dof(sim, dof);
    if (x1 < 0.0 && x2 >= 0.0) crossings.push_back(sim.time_s() - sim.dt_s() * x2 / (x2 - x1));
    if (x1 > x0 && x1 >= x2 && x1 > 0.0) peaks.push_back(x1);
    x0 = x1;
    x1 = x2;
  }
  Decay d;
  const int n = std::min<int>(4, static_cast<int>(crossings.size()) - 1);
  if (n < 3 || peaks.size() < 5) return d;
  // from the second cycle on: the first still holds the radiation's own fast transient
  d.period_s = (crossings[n] - crossings[1]) / (n - 1);
  const double delta = std::log(peaks[1] / peaks[4]) / 3.0;
  d.damping_ratio = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  return d;
}

// what the database implies: w^2 (M + A(w)) = C by fixed-point iteration, then
// zeta = B(w_n) / (2 w_n (M + A(w_n)))
Decay Implied(const HydroDatabase& db, double rigid, double stiffness, int dof) {
  double w = std::sqrt(stiffness / (rigid + db.added_mass_infinite(dof, dof)));
  for (int i = 0; i < 100; ++i) w = std::sqrt(stiffness / (rigid + AddedMassAt(db, w)(dof, dof)));
  Decay d;
  const double m = rigid + AddedMassAt(db, w)(dof, dof);
  d.damping_ratio = RadiationDampingAt(db, w)(dof, dof) / (2 * w * m);
  d.period_s = 2 * kPi / (w * std::sqrt(1 - d.damping_ratio * d.damping_ratio));  // the damped period
  return d;
}

// the exact free decay of the synthetic database's one-mode radiation: with
// K^(s) = c s / (s^2 + a1 s + a0), Cummins' equation (M' s^2 + C) + s K^(s) = 0 is the
// quartic (M' s^2 + C)(s^2 + a1 s + a0) + c s^2 = 0; its lightly damped pair of roots
Decay ExactPole(const testing_db::Mode& mode, double rigid, double stiffness) {
  const double m = rigid + mode.a_inf, a1 = 2 * mode.z0 * mode.w0, a0 = mode.w0 * mode.w0;
  // monic coefficients of s^4 + p3 s^3 + p2 s^2 + p1 s + p0 and their companion matrix
  const double p3 = a1, p2 = (m * a0 + stiffness + mode.c) / m, p1 = stiffness * a1 / m, p0 = stiffness * a0 / m;
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion(0, 3) = -p0;
  companion(1, 3) = -p1;
  companion(2, 3) = -p2;
  companion(3, 3) = -p3;
  companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
  const Eigen::Vector4cd roots = companion.eigenvalues();
  std::complex<double> best = 0.0;
  for (int i = 0; i < 4; ++i)
    if (roots(i).imag() > 0 && (best == 0.0 || -roots(i).real() / std::abs(roots(i)) < -best.real() / std::abs(best)))
      best = roots(i);
  Decay d;
  d.period_s = 2 * kPi / best.imag();
  d.damping_ratio = -best.real() / std::abs(best);
  return d;
}

TEST(CumminsDecay, HeaveRollAndPitchGiveThePeriodsAndDampingTheDatabaseImplies) {
  struct Case {
    int dof;
    double heave_m, roll_deg, pitch_deg;
  };
  for (const Case c : {Case{2, 0.3, 0, 0}, Case{3, 0, 2.0, 0}, Case{4, 0, 0, 1.0}}) {
    Scenario s = LinearHull();
    s.hull.initial_heave_m = c.heave_m;
    s.hull.initial_roll_deg = c.roll_deg;
    s.hull.initial_pitch_deg = c.pitch_deg;
    testing_db::Synthetic synthetic;
    Simulation sim(s, WithDatabase(s, &synthetic));
    const HullModel& hull = sim.hull();
    const double rigid[] = {0, 0, hull.mass_kg, hull.inertia_kgm2.x(), hull.inertia_kgm2.y()};
    const double stiffness[] = {0, 0, hull.heave_stiffness_Npm, hull.roll_stiffness_Nmprad,
                                hull.pitch_stiffness_Nmprad};
    const Decay implied = Implied(sim.model().hull_database->database, rigid[c.dof], stiffness[c.dof], c.dof);
    const Decay exact = ExactPole(synthetic.modes[c.dof], rigid[c.dof], stiffness[c.dof]);
    const Decay got = MeasureDecay(sim, c.dof, 40.0);
    std::printf("dof %d: period %.4f s (database %.4f, exact %.4f), damping ratio %.4f (database %.4f, exact %.4f)\n",
                c.dof, got.period_s, implied.period_s, exact.period_s, got.damping_ratio, implied.damping_ratio,
                exact.damping_ratio);
    // against the exact root of the synthetic database's Cummins equation: what is left
    // is the time stepping (1 kHz, hydro at 50 Hz), the realisation's ~0.2 % and the
    // measurement over three cycles: 0.5 % in period, 5 % in damping
    EXPECT_NEAR(got.period_s / exact.period_s, 1.0, 0.005) << "dof " << c.dof;
    EXPECT_NEAR(got.damping_ratio / exact.damping_ratio, 1.0, 0.05) << "dof " << c.dof;
    // against what the database implies at the real w_n (A and B as constants there):
    // the decay's root is at the complex s = w_n (-zeta + i), where K^(s) differs from
    // K^(i w_n) by ~zeta w_n |dK^/ds|. On this database (A(0) - A(inf) ~0.4 (M + A(inf))
    // in heave) the exact roots above put that at 0.4 % in period and 9-23 % in damping
    // (heave 0.147 against 0.120): 1 % and 25 % are what the simple estimate is worth here
    EXPECT_NEAR(got.period_s / implied.period_s, 1.0, 0.01) << "dof " << c.dof;
    EXPECT_NEAR(got.damping_ratio / implied.damping_ratio, 1.0, 0.25) << "dof " << c.dof;
  }
}

// the complex amplitude of x(t) at w over whole periods: (2 / T) int x e^{-i w t} dt
struct Phasor {
  std::complex<double> sum = 0.0;
  double span_s = 0.0;
  void Add(double x, double t, double w, double dt) {
    sum += x * std::polar(1.0, -w * t) * dt;
    span_s += dt;
  }
  std::complex<double> Value() const { return 2.0 * sum / span_s; }
};

TEST(CumminsRao, SmallWavesMatchTheFrequencyDomainSolutionOfTheSameDatabase) {
  struct Case {
    double heading_deg;
    int dof;
  };
  for (const Case c : {Case{180.0, 2}, Case{180.0, 4}, Case{90.0, 3}}) {
    for (double w : {0.7, 1.1, 1.5, 1.9, 2.4}) {
      Scenario s = LinearHull();
      s.sea.amplitude_m = 0.05;
      s.sea.period_s = 2 * kPi / w;
      s.sea.heading_deg = c.heading_deg;
      s.sea.ramp_s = 10.0;
      Simulation sim(s, WithDatabase(s));
      const Model& m = sim.model();
      const double period = 2 * kPi / w;
      // the transients (slowest: tau = 1 / (zeta w_n) ~ 6 s) die out over 50 s; then
      // 12 whole periods are analysed
      const double start = 50.0, end = start + 12 * period;
      const double x0 = m.rest_pose.position_m.x(), y0 = m.rest_pose.position_m.y();
      Phasor response, elevation;
      while (sim.time_s() < end - 0.5 * sim.dt_s()) {
        sim.Step();
        const double t = sim.time_s();
        if (t <= start + 0.5 * sim.dt_s()) continue;
        response.Add(Dof(sim, c.dof), t, w, sim.dt_s());
        elevation.Add(m.waves.Elevation(x0, y0, t), t, w, sim.dt_s());
      }
      const std::complex<double> td = response.Value() / elevation.Value();
      const HullModel& hull = m.hull;
      const Vec6c fd = ResponseAmplitude(m.hull_database->database, RigidBodyMass(hull), LinearDampingMatrix(hull),
                                         RestoringMatrix(hull), w, DegToRad(c.heading_deg));
      const std::complex<double> expected = fd(c.dof);
      const double amplitude_ratio = std::abs(td) / std::abs(expected);
      const double phase_deg = RadToDeg(std::arg(td / expected));
      std::printf("dof %d heading %.0f w %.2f: |RAO| td %.5g fd %.5g (ratio %.4f), phase diff %.2f deg\n", c.dof,
                  c.heading_deg, w, std::abs(td), std::abs(expected), amplitude_ratio, phase_deg);
      // the tolerances: 2 % in amplitude and 3 degrees in phase
      EXPECT_NEAR(amplitude_ratio, 1.0, 0.02) << "dof " << c.dof << " w " << w;
      EXPECT_NEAR(phase_deg, 0.0, 3.0) << "dof " << c.dof << " w " << w;
    }
  }
}

TEST(CumminsCheckpoint, AResumedRunWithTheMemoryIsBitIdentical) {
  Scenario s = LinearHull();
  s.sea.amplitude_m = 0.5;
  s.sea.period_s = 6.0;
  s.sea.heading_deg = 150.0;
  s.sea.ramp_s = 2.0;
  s.hull.initial_roll_deg = 1.0;
  const auto model = CompileModel(s, WithDatabase(s));
  const long half = 4000, total = 8000;
  Data straight(*model);
  heavesim::Run(*model, straight, nullptr, total);
  Data first(*model);
  heavesim::Run(*model, first, nullptr, half);
  const std::vector<std::uint8_t> saved = SaveData(*model, first);
  Data resumed(*model);
  RestoreData(*model, resumed, saved);
  heavesim::Run(*model, resumed, nullptr, total);
  // the whole state, memory included, is the same bytes; and the hull's pose bit for bit
  EXPECT_EQ(SaveData(*model, resumed), SaveData(*model, straight));
  const Pose& a = straight.engine_state().hull_cog;
  const Pose& b = resumed.engine_state().hull_cog;
  EXPECT_EQ(std::memcmp(a.position_m.data(), b.position_m.data(), sizeof(double) * 3), 0);
  // and the memory did something: the same run without it differs
  const auto no_memory_model = CompileModel(s, [&] {
    CompileOptions o = WithDatabase(s);
    auto db = std::make_shared<HydroDatabase>(*o.hydro_database);
    for (Mat6& b : db->radiation_damping) b.setZero();
    o.hydro_database = db;
    return o;
  }());
  Data no_memory(*no_memory_model);
  heavesim::Run(*no_memory_model, no_memory, nullptr, total);
  EXPECT_GT((no_memory.engine_state().hull_cog.position_m - a.position_m).norm(), 1e-4);
}

}  // namespace
}  // namespace heavesim
