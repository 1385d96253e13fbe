// Tests of the spectra, their discretisation, the seeded phases and the spreading.
#include "sea/spectra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sea/wave_field.h"

namespace heavesim {
namespace {

double M0(const std::vector<WaveComponent>& cs) {
  double m0 = 0.0;
  for (const WaveComponent& c : cs) m0 += 0.5 * c.amplitude_m * c.amplitude_m;
  return m0;
}

SeaParams Irregular(SeaModel model) {
  SeaParams p;
  p.model = model;
  p.hs_m = 2.5;
  p.tp_s = 8.0;
  p.components = 64;
  return p;
}

// oracle: the discretisation is normalised so that 4 sqrt(m0) = Hs over the components;
// tolerance 1e-9: the sum of 64 squares rounds at 1e-15, nothing else enters
TEST(Spectrum, SignificantHeightIsExact) {
  for (SeaModel m : {SeaModel::kJonswap, SeaModel::kPiersonMoskowitz}) {
    SeaParams p = Irregular(m);
    const WaveField f = WaveField::FromParams(p, 7);
    EXPECT_NEAR(4.0 * std::sqrt(M0(f.ComponentsAt(0.0))), p.hs_m, 1e-9);
    EXPECT_EQ(f.ComponentsAt(0.0).size(), 64u);
    // with spreading the energy of each frequency is split, not changed
    p.spreading_s = 4.0;
    p.directions = 9;
    const WaveField g = WaveField::FromParams(p, 7);
    EXPECT_EQ(g.ComponentsAt(0.0).size(), 64u * 9u);
    EXPECT_NEAR(4.0 * std::sqrt(M0(g.ComponentsAt(0.0))), p.hs_m, 1e-9);
  }
}

// oracle: the densities peak at wp = 2 pi / Tp (d ln S / dw = 0 there, PM and the
// gamma factor alike); scanned on a 1e-4 wp grid, so tolerance 1e-4 wp
TEST(Spectrum, DensitiesPeakAtTp) {
  const double wp = 2.0 * kPi / 8.0;
  double best_j = 0, best_pm = 0, arg_j = 0, arg_pm = 0;
  for (int i = 1; i < 30000; ++i) {
    const double w = 1e-4 * wp * i;
    const double sj = JonswapDensity(w, 2.5, 8.0, 3.3), spm = PiersonMoskowitzDensity(w, 2.5, 8.0);
    if (sj > best_j) best_j = sj, arg_j = w;
    if (spm > best_pm) best_pm = spm, arg_pm = w;
  }
  EXPECT_NEAR(arg_j, wp, 1e-4 * wp);
  EXPECT_NEAR(arg_pm, wp, 1e-4 * wp);
  // gamma = 1 is PM
  EXPECT_DOUBLE_EQ(JonswapDensity(0.7, 2.5, 8.0, 1.0), PiersonMoskowitzDensity(0.7, 2.5, 8.0));
}

// oracle: the PM form's cumulative integral is Hs^2 / 16 exp(-5/4 (wp / W)^4) (it is
// the derivative of that), so the midpoint rule to W = 20 wp (2e5 steps) must give
// Hs^2 / 16 exp(-5/4 / 20^4) to 1e-6 relative; JONSWAP's A = 1 - 0.287 ln(gamma) is an
// approximation good to about 1 % for gamma = 3.3, so 2 %
TEST(Spectrum, AreaIsHsSquaredOverSixteen) {
  const double wp = 2.0 * kPi / 8.0, dw = 20.0 * wp / 2e5;
  double pm = 0.0, j = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double w = (i + 0.5) * dw;
    pm += PiersonMoskowitzDensity(w, 2.5, 8.0) * dw;
    j += JonswapDensity(w, 2.5, 8.0, 3.3) * dw;
  }
  const double pm_exact = 2.5 * 2.5 / 16.0 * std::exp(-1.25 / std::pow(20.0, 4));
  EXPECT_NEAR(pm, pm_exact, 1e-6 * pm);
  EXPECT_NEAR(j, 2.5 * 2.5 / 16.0, 0.02 * j);
}

// oracle: frequencies lie in [0.5 wp, 3 wp], one per equal bin; the largest component
// sits within two bins of wp (the jitter moves a sample by up to one bin, the spectrum's
// asymmetry another); deep-water dispersion for each component (1e-12 relative)
TEST(Spectrum, DiscreteComponentsBandPeakAndDispersion) {
  for (SeaModel m : {SeaModel::kJonswap, SeaModel::kPiersonMoskowitz}) {
    const SeaParams p = Irregular(m);
    const WaveField f = WaveField::FromParams(p, 11);
    const auto& cs = f.ComponentsAt(0.0);
    const double wp = 2.0 * kPi / p.tp_s, dw = 2.5 * wp / p.components;
    std::size_t imax = 0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const double lo = 0.5 * wp + i * dw;
      EXPECT_GE(cs[i].omega_rad_s, lo - 1e-12);
      EXPECT_LT(cs[i].omega_rad_s, lo + dw + 1e-12);
      EXPECT_NEAR(cs[i].omega_rad_s * cs[i].omega_rad_s, 9.81 * cs[i].wavenumber_rad_m,
                  1e-12 * cs[i].omega_rad_s * cs[i].omega_rad_s);
      EXPECT_NEAR(cs[i].direction_rad, DegToRad(45.0), 1e-15);
      if (cs[i].amplitude_m > cs[imax].amplitude_m) imax = i;
    }
    EXPECT_NEAR(cs[imax].omega_rad_s, wp, 2.0 * dw);
  }
}

// oracle: determinism, the same seed gives bit-identical components; another seed
// gives other phases (and other jitter); std::mt19937_64 is specified bit for bit
TEST(Spectrum, SeedDeterminesThePhases) {
  const SeaParams p = Irregular(SeaModel::kJonswap);
  const auto a = WaveField::FromParams(p, 42).ComponentsAt(0.0);
  const auto b = WaveField::FromParams(p, 42).ComponentsAt(0.0);
  const auto c = WaveField::FromParams(p, 43).ComponentsAt(0.0);
  ASSERT_EQ(a.size(), b.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].phase_rad, b[i].phase_rad);
    EXPECT_EQ(a[i].omega_rad_s, b[i].omega_rad_s);
    EXPECT_EQ(a[i].amplitude_m, b[i].amplitude_m);
    EXPECT_GE(a[i].phase_rad, 0.0);
    EXPECT_LT(a[i].phase_rad, 2.0 * kPi);
    if (a[i].phase_rad != c[i].phase_rad) ++differing;
  }
  EXPECT_EQ(differing, static_cast<int>(a.size()));
  // the first draw of seed 42, as a golden value of the portable transform
  std::mt19937_64 rng(42 ^ 0x5EA0'5EA0'5EA0'5EA0ull);  // the stream "sea.spectrum" of seed 42
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  EXPECT_EQ(a[0].omega_rad_s, 0.5 * 2.0 * kPi / 8.0 + u * 2.5 * 2.0 * kPi / 8.0 / 64.0);
}

// oracle: the weights are normalised (sum 1 to rounding), symmetric about the heading,
// largest at the centre, and the bins span heading +/- 90 deg
TEST(Spreading, WeightsSumToOne) {
  for (double s : {1.0, 4.0, 15.0}) {
    for (int n : {2, 7, 12}) {
      const auto bins = Cos2sSpreading(s, n);
      ASSERT_EQ(bins.size(), static_cast<std::size_t>(n));
      double sum = 0.0;
      for (std::size_t j = 0; j < bins.size(); ++j) {
        sum += bins[j].weight;
        EXPECT_NEAR(bins[j].weight, bins[n - 1 - j].weight, 1e-15);
        EXPECT_NEAR(bins[j].offset_rad, -bins[n - 1 - j].offset_rad, 1e-15);
        EXPECT_LT(std::abs(bins[j].offset_rad), 0.5 * kPi);
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      if (n % 2 == 1) {
        EXPECT_NEAR(bins[n / 2].offset_rad, 0.0, 1e-15);
      }
    }
  }
  EXPECT_EQ(Cos2sSpreading(0.0, 9).size(), 1u);
  EXPECT_EQ(Cos2sSpreading(4.0, 1).front().weight, 1.0);
}

// oracle: a heading change rotates every component of an irregular sea by the same
// difference, spreading included (exact to rounding)
TEST(ScheduledChange, IrregularSeaRotates) {
  SeaParams p = Irregular(SeaModel::kPiersonMoskowitz);
  p.spreading_s = 2.0;
  p.directions = 5;
  p.changes.push_back(SeaChange{30.0, 60.0, std::nullopt, std::nullopt});
  const WaveField f = WaveField::FromParams(p, 5);
  const auto& before = f.ComponentsAt(0.0);
  const auto& after = f.ComponentsAt(30.0);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_NEAR(after[i].direction_rad - before[i].direction_rad, DegToRad(15.0), 1e-12);
    EXPECT_EQ(after[i].phase_rad, before[i].phase_rad);
  }
}

}  // namespace
}  // namespace heavesim
