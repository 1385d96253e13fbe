// Cummins' equation's pieces: the radiation kernel from B(w) against the one-mode form's
// closed-form kernel, the realisation's fit error, and the excitation's phase against the
// wave field's own elevation at the reference point.
#include "hydro/cummins.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hydro/frequency_response.h"
#include "synthetic_database.h"

namespace heavesim {
namespace {

HullModel Box() {
  HullParams p;  // the default 40 x 16 x 5 m barge at 2 m
  return BuildHullModel(p, 1025.0, 9.81);
}

TEST(RadiationKernel, MatchesTheClosedFormKernelOfTheOneModeDatabase) {
  const HullModel hull = Box();
  const testing_db::Synthetic s = testing_db::BoxDatabase(hull);
  for (int d : {2, 3, 4}) {
    const testing_db::Mode& mode = s.modes[d];
    double worst = 0.0;
    for (double t = 0.0; t <= 20.0; t += 0.05)
      worst = std::max(worst, std::abs(RadiationKernelAt(s.db, t)(d, d) - mode.K(t)));
    // oracle: K(t) of K^(s) = c s / (s^2 + 2 z0 w0 s + w0^2). The database stops at 6 rad/s
    // and its tail is taken as b_N (w_N / w)^2, the mode's own high-frequency form to
    // O((w0 / w_N)^2) (8.5 % for pitch's 1.75 rad/s) of a tail worth (2 / pi) b_N w_N ~
    // 0.2 K(0): 2 % of K(0) bounds what is left
    EXPECT_LT(worst, 0.02 * mode.c) << "dof " << d;
  }
}

TEST(RadiationKernel, TheRealisationReproducesTheDatabase) {
  const HullModel hull = Box();
  const testing_db::Synthetic s = testing_db::BoxDatabase(hull);
  const RadiationKernel k = MakeRadiationKernel(s.db, 0.02, 20.0);
  const RadiationFitError e = FitErrorOf(s.db, k);
  // the discrete convolution at 50 Hz over 20 s: trapezoid error ~ dt^2 K'(0) / 12 and a
  // kernel decayed to e^{-z0 w0 20 s} < 1e-4 at the window's end (w0 >= 1 rad/s); with the
  // tail's error the realised B and A(w) - A(inf) stay within 2 % of their largest values
  for (int d = 0; d < 6; ++d) {
    EXPECT_LT(e.damping(d), 0.02) << "dof " << d;
    EXPECT_LT(e.added_mass(d), 0.02) << "dof " << d;
  }
  // a window far too short for the heave mode (0.3 s) shows up in the error
  const RadiationFitError short_window = FitErrorOf(s.db, MakeRadiationKernel(s.db, 0.02, 0.3));
  EXPECT_GT(short_window.damping(2), 0.1);
  std::printf("kernel fit: B %.4f, A %.4f (max relative error)\n", e.damping_max, e.added_mass_max);
}

// FitErrorOf sums only the diagonals; the full realised matrices are the reference, and
// the two sum the same terms in the same order, so they agree exactly
TEST(RadiationKernel, TheFitErrorIsTheRealisedMatricesDiagonal) {
  const HullModel hull = Box();
  const testing_db::Synthetic s = testing_db::BoxDatabase(hull);
  const RadiationKernel k = MakeRadiationKernel(s.db, 0.02, 20.0);
  const RadiationFitError e = FitErrorOf(s.db, k);
  Vec6 b_scale = Vec6::Zero(), a_scale = Vec6::Zero(), b_err = Vec6::Zero(), a_err = Vec6::Zero();
  for (std::size_t i = 0; i < s.db.omega_rad_s.size(); ++i) {
    const double w = s.db.omega_rad_s[i];
    const Mat6 b = RealisedDampingAt(k, w), a = RealisedAddedMassAt(k, s.db.added_mass_infinite, w);
    for (int d = 0; d < 6; ++d) {
      b_scale(d) = std::max(b_scale(d), std::abs(s.db.radiation_damping[i](d, d)));
      a_scale(d) = std::max(a_scale(d), std::abs(s.db.added_mass[i](d, d) - s.db.added_mass_infinite(d, d)));
      b_err(d) = std::max(b_err(d), std::abs(b(d, d) - s.db.radiation_damping[i](d, d)));
      a_err(d) = std::max(a_err(d), std::abs(a(d, d) - s.db.added_mass[i](d, d)));
    }
  }
  for (int d = 0; d < 6; ++d) {
    EXPECT_EQ(e.damping(d), b_scale(d) > 0.0 ? b_err(d) / b_scale(d) : 0.0) << "dof " << d;
    EXPECT_EQ(e.added_mass(d), a_scale(d) > 0.0 ? a_err(d) / a_scale(d) : 0.0) << "dof " << d;
  }
}

TEST(WaveExcitation, PhaseIsTheElevationsAtTheReferencePoint) {
  const HullModel hull = Box();
  HydroDatabase db = testing_db::BoxDatabase(hull).db;
  // heave X = r (real) and pitch X = i r at every frequency and heading
  const double r = 1e6;
  for (auto* table : {&db.excitation, &db.froude_krylov})
    for (auto& row : *table)
      for (Vec6c& x : row) {
        x.setZero();
        x(2) = r;
        x(4) = std::complex<double>(0.0, r);
      }
  std::vector<WaveComponent> comps(2);
  comps[0] = {0.7, 0.8, 0.8 * 0.8 / 9.81, 0.4, 1.1};
  comps[1] = {0.3, 1.3, 1.3 * 1.3 / 9.81, -2.0, -0.6};
  const WaveField waves = WaveField::FromComponents(comps);
  Pose rest;
  rest.position_m = Vec3(3.0, -2.0, 1.0);
  const WaveExcitation x(db, DatabaseExcitation::kTotal, waves, rest);
  for (double t = 0.0; t < 20.0; t += 0.37) {
    const Vec6 f = x.At(t);
    // oracle: the field's elevation at the reference point; i X: Re{i a e^{-i th}} = a sin th
    EXPECT_NEAR(f(2), r * waves.Elevation(3.0, -2.0, t), 1e-9 * r);
    double quadrature = 0.0;
    for (const WaveComponent& c : comps)
      quadrature += c.amplitude_m * std::sin(c.wavenumber_rad_m * (3.0 * std::cos(c.direction_rad) -
                                                                   2.0 * std::sin(c.direction_rad)) -
                                             c.omega_rad_s * t + c.phase_rad);
    EXPECT_NEAR(f(4), r * quadrature, 1e-9 * r);
  }
  // the diffraction part is what is left of X without its Froude-Krylov part: none here
  const WaveExcitation diffraction(db, DatabaseExcitation::kDiffraction, waves, rest);
  EXPECT_EQ(diffraction.At(3.0).norm(), 0.0);
}

// oracle, as above: a heave X = r (real) at every frequency and heading makes the heave
// excitation r times the field's elevation at the reference point, whatever the field
// holds; here it holds scheduled changes that cross-fade (sea/wave_field.h): a spread
// JONSWAP sea turning 45 -> 80 deg at 30 s, and a regular sea changing amplitude and
// period at 20 s, through their 10 s ramps and after, at finite depth (25 m: the
// excitation's phases take the field's wavenumbers). Tolerance 1e-9 r: rounding of sums
// of up to 512 terms of order r
TEST(WaveExcitation, FollowsTheFieldThroughAChangesCrossFade) {
  const HullModel hull = Box();
  HydroDatabase db = testing_db::BoxDatabase(hull).db;
  const double r = 1e6;
  for (auto* table : {&db.excitation, &db.froude_krylov})
    for (auto& row : *table)
      for (Vec6c& x : row) {
        x.setZero();
        x(2) = r;
      }
  SeaParams irregular;
  irregular.model = SeaModel::kJonswap;
  irregular.spreading_s = 10.0;
  irregular.directions = 8;
  irregular.depth_m = 25.0;
  irregular.changes.push_back(SeaChange{30.0, 80.0, std::nullopt, std::nullopt});
  SeaParams regular;
  regular.model = SeaModel::kRegular;
  regular.depth_m = 25.0;
  regular.changes.push_back(SeaChange{20.0, std::nullopt, 0.8, 5.0});
  Pose rest;
  rest.position_m = Vec3(14.0, -6.0, 1.0);
  for (const SeaParams& p : {irregular, regular}) {
    const WaveField waves = WaveField::FromParams(p, 4);
    const double at = p.changes.front().at_s;
    const WaveExcitation x(db, DatabaseExcitation::kTotal, waves, rest);
    for (double t = at - 3.0; t < at + 14.0; t += 0.23)
      EXPECT_NEAR(x.At(t)(2), r * waves.Elevation(14.0, -6.0, t), 1e-9 * r) << "t " << t;
  }
}

// The recurrence on the update grid against the phases evaluated exactly (an excitation
// made without an update interval), over 5000 updates of 20 ms through a heading change's
// cross-fade of a spread sea (512 components). Tolerance 1e-9 of the largest force: the
// recurrence's rounding stays near 1e-13 of each term between its reseeds (every 1000
// updates), the sum's near 1e-12. Then a second excitation asked first at update 3456,
// as a resumed run asks, gives the first's value there bit for bit.
TEST(WaveExcitation, TheRecurrenceOnTheUpdateGridIsTheExactPhaseAndAFunctionOfTimeAlone) {
  const HullModel hull = Box();
  const HydroDatabase db = testing_db::BoxDatabase(hull).db;
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.spreading_s = 10.0;
  p.directions = 8;
  p.changes.push_back(SeaChange{40.0, 80.0, std::nullopt, std::nullopt});
  const WaveField waves = WaveField::FromParams(p, 3);
  Pose rest;
  rest.position_m = Vec3(0.0, 0.0, 3.0);
  const double h = 0.02;
  const WaveExcitation fast(db, DatabaseExcitation::kTotal, waves, rest, h);
  const WaveExcitation exact(db, DatabaseExcitation::kTotal, waves, rest);
  double worst = 0.0, largest = 0.0;
  Vec6 at_3456 = Vec6::Zero();
  for (long n = 0; n <= 5000; ++n) {
    const double t = static_cast<double>(n) * h;
    const Vec6 f = fast.At(t), e = exact.At(t);
    worst = std::max(worst, (f - e).cwiseAbs().maxCoeff());
    largest = std::max(largest, e.cwiseAbs().maxCoeff());
    if (n == 3456) at_3456 = f;
  }
  ASSERT_GT(largest, 1e5);  // the sea excites the barge: the comparison means something
  EXPECT_LT(worst, 1e-9 * largest);
  const WaveExcitation resumed(db, DatabaseExcitation::kTotal, waves, rest, h);
  const Vec6 again = resumed.At(3456 * h);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(again(i), at_3456(i)) << "dof " << i;
  // off the grid it evaluates exactly
  EXPECT_NEAR(fast.At(12.345)(2), exact.At(12.345)(2), 1e-9 * largest);
}

TEST(HullDatabaseModel, PressureForcesNeedTheFroudeKrylovPart) {
  const HullModel hull = Box();
  HydroDatabase db = testing_db::BoxDatabase(hull).db;
  EXPECT_NO_THROW(MakeHullDatabaseModel(db, hull, HullForceModel::kPressure, 0.02, 5.0));
  db.froude_krylov.clear();
  EXPECT_THROW(MakeHullDatabaseModel(db, hull, HullForceModel::kPressure, 0.02, 5.0), std::invalid_argument);
  const HullDatabaseModel linear = MakeHullDatabaseModel(db, hull, HullForceModel::kLinear, 0.02, 5.0);
  EXPECT_EQ(linear.excitation, DatabaseExcitation::kTotal);
  // the synthetic A(inf) is diagonal: nothing is left out of the engine's mass
  EXPECT_EQ(linear.added_mass_coupling_left_out, 0.0);
}

TEST(FrequencyResponse, OneDofIsTheMassSpringDamper) {
  const HullModel hull = Box();
  const testing_db::Synthetic s = testing_db::BoxDatabase(hull);
  const double w = 1.2;
  const Vec6c xi = ResponseAmplitude(s.db, RigidBodyMass(hull), Mat6::Zero(), RestoringMatrix(hull), w, kPi);
  // oracle: heave decouples in the synthetic database: X / (C - w^2 (m + A) + i w B)
  const std::complex<double> z(hull.heave_stiffness_Npm - w * w * (hull.mass_kg + AddedMassAt(s.db, w)(2, 2)),
                               w * RadiationDampingAt(s.db, w)(2, 2));
  EXPECT_NEAR(std::abs(xi(2) - ExcitationAt(s.db, w, kPi)(2) / z), 0.0, 1e-9 * std::abs(xi(2)));
}

}  // namespace
}  // namespace heavesim
