// Tests of the spectra, their discretisation, the seeded phases and the spreading.
#include "sea/spectra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
// difference, spreading included (exact to rounding); frequencies and phases are kept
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

// the sea of the shipped scenarios/irregular/jonswap_hs2.yaml (its sea section, copied)
SeaParams JonswapHs2() {
  SeaParams p;
  p.model = SeaModel::kJonswap;
  p.hs_m = 2.0;
  p.tp_s = 8.0;
  p.gamma = 3.3;
  p.components = 64;
  p.spreading_s = 10.0;
  p.directions = 8;
  p.heading_deg = 45.0;
  return p;
}

// a 3 h record of eta at (x, y) sampled at 2 Hz, from the end of the start-up ramp
std::vector<double> PointRecord(const WaveField& f, double x, double y) {
  std::vector<double> eta;
  for (int i = 0; i < 3 * 3600 * 2; ++i) eta.push_back(f.Elevation(x, y, 10.0 + 0.5 * i));
  return eta;
}

double FourStd(const std::vector<double>& v) {
  double s = 0.0, ss = 0.0;
  for (double x : v) s += x, ss += x * x;
  const double mean = s / v.size();
  return 4.0 * std::sqrt(ss / v.size() - mean * mean);
}

// oracle: every (frequency, direction) component of a spread sea has its own frequency,
// inside its frequency bin (one per sub-bin of width dw / m); the bin's energy is split
// over the directions by the cos-2s weights exactly (a_ij^2 / sum_j a_ij^2 = w_j, 1e-12)
TEST(Spectrum, SpreadComponentsHaveDistinctFrequencies) {
  const SeaParams p = JonswapHs2();
  const auto cs = WaveField::FromParams(p, 1).ComponentsAt(0.0);
  const auto bins = Cos2sSpreading(p.spreading_s, p.directions);
  const int n = p.components, m = p.directions;
  ASSERT_EQ(cs.size(), static_cast<std::size_t>(n * m));
  const double wp = 2.0 * kPi / p.tp_s, dw = 2.5 * wp / n;
  for (int i = 0; i < n; ++i) {
    std::vector<int> hits(m, 0);
    double band = 0.0;
    for (int j = 0; j < m; ++j) band += cs[i * m + j].amplitude_m * cs[i * m + j].amplitude_m;
    for (int j = 0; j < m; ++j) {
      const WaveComponent& c = cs[i * m + j];
      const double u = (c.omega_rad_s - 0.5 * wp - i * dw) / dw;  // position in the bin
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++hits[static_cast<int>(u * m)];
      EXPECT_NEAR(c.amplitude_m * c.amplitude_m / band, bins[j].weight, 1e-12);
      EXPECT_NEAR(c.direction_rad, DegToRad(45.0) + bins[j].offset_rad, 1e-15);
    }
    for (int h : hits) EXPECT_EQ(h, 1) << "bin " << i;
  }
}

// oracle: the point record has the Hs it claims. With distinct frequencies the sample
// variance over T is m0 plus cross terms a_i a_j sinc((w_i - w_j) T / 2), small for the
// component spacing (~dw / m = 4e-3 rad/s against 2 pi / 3 h = 6e-4 rad/s), so 4 std of a
// 3 h record at the origin (the hull's mean position) is within 3 % of Hs; seeds 1 to 6,
// the spread sea of jonswap_hs2 and the same sea long-crested. The check can fail: the
// same components with the 8 directions of each bin sharing one frequency (the old
// discretisation) add coherently at the point, and over the same seeds at least one
// record is more than 3 % off Hs.
TEST(PointRecord, FourStdIsHsWithinThreePercent) {
  for (const bool spread : {true, false}) {
    SeaParams p = JonswapHs2();
    if (!spread) p.spreading_s = 0.0, p.directions = 1;
    double worst_shared = 0.0, lo = 1e9, hi = 0.0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const WaveField f = WaveField::FromParams(p, seed);
      const double four_std = FourStd(PointRecord(f, 0.0, 0.0));
      EXPECT_NEAR(four_std, p.hs_m, 0.03 * p.hs_m) << "spread " << spread << " seed " << seed;
      lo = std::min(lo, four_std / p.hs_m), hi = std::max(hi, four_std / p.hs_m);
      if (!spread) continue;
      std::vector<WaveComponent> shared = f.ComponentsAt(0.0);
      for (std::size_t i = 0; i < shared.size(); ++i) {
        const WaveComponent& first = shared[i - i % p.directions];
        shared[i].omega_rad_s = first.omega_rad_s;
        shared[i].wavenumber_rad_m = first.wavenumber_rad_m;
      }
      const WaveField g = WaveField::FromComponents(shared, 1025.0, 9.81, 10.0);
      worst_shared = std::max(worst_shared, std::abs(FourStd(PointRecord(g, 0.0, 0.0)) / p.hs_m - 1.0));
    }
    if (spread) {
      EXPECT_GT(worst_shared, 0.03);
    }
    std::printf("[ info ] %s: 4 std / Hs from %.4f to %.4f over seeds 1-6\n", spread ? "spread" : "long-crested",
                lo, hi);
    if (spread) std::printf("[ info ] shared frequencies: worst |4 std / Hs - 1| %.4f\n", worst_shared);
  }
}

// oracle: long-crested (one direction), the discretisation is the one it always was,
// draw for draw: n jitters, then n phases from the stream "sea.spectrum", one frequency
// per equal bin, a_i = sqrt(2 S(w_i) dw) scaled to 4 sqrt(m0) = Hs, deep-water k. Written
// out here independently; exact (the same operations in the same order), so the
// long-crested seas of old runs are unchanged bit for bit
TEST(Spectrum, LongCrestedIsTheOldDiscretisationDrawForDraw) {
  SeaParams p = JonswapHs2();
  p.spreading_s = 0.0;
  p.directions = 1;
  const auto cs = WaveField::FromParams(p, 9).ComponentsAt(0.0);
  const int n = p.components;
  ASSERT_EQ(cs.size(), static_cast<std::size_t>(n));
  RandomStream rng = sea_internal::SeaGenerator(9);
  const double wp = 2.0 * kPi / p.tp_s, dw = 2.5 * wp / n;
  std::vector<double> omega(n), amp(n);
  double m0 = 0.0;
  for (int i = 0; i < n; ++i) {
    omega[i] = 0.5 * wp + (i + rng.Unit()) * dw;
    amp[i] = std::sqrt(2.0 * JonswapDensity(omega[i], p.hs_m, p.tp_s, p.gamma) * dw);
    m0 += 0.5 * amp[i] * amp[i];
  }
  const double scale = p.hs_m / (4.0 * std::sqrt(m0));
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(cs[i].omega_rad_s, omega[i]);
    EXPECT_EQ(cs[i].amplitude_m, amp[i] * scale);
    EXPECT_EQ(cs[i].wavenumber_rad_m, omega[i] * omega[i] / 9.81);
    EXPECT_EQ(cs[i].phase_rad, 2.0 * kPi * rng.Unit());
    EXPECT_EQ(cs[i].direction_rad, DegToRad(45.0));
  }
}

// oracle: the point spectrum peaks at Tp. Welch estimate of the 3 h record at the
// origin: 1024 s Hann segments, half overlapping, evaluated on a grid of 2 pi / 1024 s
// (6.1e-3 rad/s) from 0.3 to 2.5 rad/s, then smoothed by a boxcar of 15 grid points
// (0.092 rad/s, three frequency bins dw = 0.031 rad/s: the long-crested sea has one
// jittered component per bin, so an unsmoothed peak can sit a bin or two off wp). The
// same boxcar on the JONSWAP density itself peaks within two grid steps of
// wp = 0.785 rad/s, and the record's smoothed peak within one bin dw of that (Tp within
// 5 %); seeds 1 to 3, spread and long-crested
TEST(PointRecord, SpectrumPeaksAtTp) {
  for (const bool spread : {true, false}) {
    SeaParams p = JonswapHs2();
    if (!spread) p.spreading_s = 0.0, p.directions = 1;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const std::vector<double> eta = PointRecord(WaveField::FromParams(p, seed), 0.0, 0.0);
      const int seg = 2048;  // samples of 0.5 s
      const std::size_t kHalfWidth = 7;  // the boxcar: 15 grid points, 0.092 rad/s
      const double dt = 0.5, grid = 2.0 * kPi / (seg * dt);
      std::vector<double> window(seg);
      for (int i = 0; i < seg; ++i) window[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * i / seg));
      std::vector<double> omega, power;
      for (double w = 0.3; w < 2.5; w += grid) {
        double sum = 0.0;
        for (std::size_t start = 0; start + seg <= eta.size(); start += seg / 2) {
          double re = 0.0, im = 0.0;
          for (int i = 0; i < seg; ++i) {
            const double v = window[i] * eta[start + i];
            re += v * std::cos(w * i * dt);
            im += v * std::sin(w * i * dt);
          }
          sum += re * re + im * im;
        }
        omega.push_back(w);
        power.push_back(sum);
      }
      // the same boxcar over the same grid applied to the density itself gives the peak
      // the estimate should find (JONSWAP is skewed: smoothing moves its peak up a little)
      const auto peak_of = [&](const std::vector<double>& v) {
        std::size_t best = kHalfWidth;
        double best_sum = 0.0;
        for (std::size_t i = kHalfWidth; i + kHalfWidth < v.size(); ++i) {
          double sum = 0.0;
          for (std::size_t j = i - kHalfWidth; j <= i + kHalfWidth; ++j) sum += v[j];
          if (sum > best_sum) best_sum = sum, best = i;
        }
        return omega[best];
      };
      std::vector<double> density;
      for (double w : omega) density.push_back(JonswapDensity(w, p.hs_m, p.tp_s, p.gamma));
      const double wp = 2.0 * kPi / p.tp_s, dw = 2.5 * wp / p.components;
      const double expected = peak_of(density);
      EXPECT_NEAR(expected, wp, 2.0 * grid);
      EXPECT_NEAR(peak_of(power), expected, dw) << "spread " << spread << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace heavesim
