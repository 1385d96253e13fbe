// Tests of the body-axis tables of the wave pressure (hydro/separable_pressure.h): the
// kernels against a direct complex evaluation, and the hull's wrench from the tables
// against the same integral of the wave field's own per-vertex pressure.
#include "hydro/separable_pressure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <random>
#include <vector>

#include "common/cpu_features.h"
#include "hydro/hull_forces.h"
#include "hydro/pressure_integration.h"
#include "field_pressure_integral.h"

namespace heavesim {
namespace {

using cd = std::complex<double>;
constexpr double kRho = 1025.0, kG = 9.81;

struct RandomTerms {
  std::vector<double> base_re[3], base_im[3], rate_re[3], rate_im[3], coord[3], scratch;
  hydro_internal::SeparableTerms terms;
};

// 37 components padded to 40 with zeros, rates and coordinates of a hull's size, bases
// for the three sets; even: evenly spaced coordinates (the tables by recurrence)
RandomTerms MakeTerms(std::mt19937_64& rng, bool even) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomTerms r;
  const std::size_t used = 37, count = 40;
  for (std::size_t j = 0; j < count; ++j) {
    const bool pad = j >= used;
    for (int a = 0; a < 3; ++a) {
      r.base_re[a].push_back(pad ? 0.0 : 1e4 * u(rng));
      r.base_im[a].push_back(pad ? 0.0 : 1e4 * u(rng));
      r.rate_re[a].push_back(pad ? 0.0 : 0.05 * u(rng));
      r.rate_im[a].push_back(pad ? 0.0 : 0.5 * u(rng));
    }
  }
  const int sizes[3] = {21, 9, 4};
  for (int a = 0; a < 3; ++a) {
    const double step = 40.0 / sizes[a];
    for (int i = 0; i < sizes[a]; ++i) r.coord[a].push_back(-20.0 + step * i + (even ? 0.0 : 0.1 * u(rng)));
    if (even) r.terms.step[a] = step;
  }
  r.terms.count = count;
  r.scratch.resize(6 * count);
  r.terms.scratch = r.scratch.data();
  for (int a = 0; a < 3; ++a) {
    r.terms.base_re[a] = r.base_re[a].data();
    r.terms.base_im[a] = r.base_im[a].data();
    r.terms.rate_re[a] = r.rate_re[a].data();
    r.terms.rate_im[a] = r.rate_im[a].data();
    r.terms.coord[a] = r.coord[a].data();
    r.terms.coord_count[a] = r.coord[a].size();
  }
  return r;
}

struct Kernels {
  void (*build)(const hydro_internal::SeparableTerms&, const hydro_internal::SeparableTables[3]);
  void (*pair)(const hydro_internal::SeparableTables&, std::size_t, const int*, std::size_t, double*, double*);
  void (*sum)(const hydro_internal::SeparableTables&, const double*, const double*, std::size_t,
              const int*, std::size_t, double*);
};

// oracle: Re sum_j b_j exp(sum_a s_ja v_a) with std::complex, term by term, for each set's
// rates (above: i Im s, below: s, image: -Re s + i Im s). Tolerance 1e-13 of
// sum_j |b_j e^{s.v}|: each term is a few roundings (the vector exp is 1 ulp, sincos
// 3.5 ulp) of a value no larger than its own magnitude, and the recurrence of evenly
// spaced coordinates adds two roundings a step for at most 7 steps. only_above: the
// tables of the set above still water alone (no exp asked for).
void ExpectMatchesDirect(const Kernels& k, bool only_above, bool even) {
  std::mt19937_64 rng(7);
  RandomTerms r = MakeTerms(rng, even);
  if (only_above)
    for (int set : {1, 2}) r.terms.base_re[set] = r.terms.base_im[set] = nullptr;
  std::vector<double> tre[3][3], tim[3][3];
  hydro_internal::SeparableTables tables[3];
  for (int set = 0; set < 3; ++set)
    for (int a = 0; a < 3; ++a) {
      tre[set][a].resize(r.terms.count * r.coord[a].size());
      tim[set][a].resize(tre[set][a].size());
      tables[set].re[a] = tre[set][a].data();
      tables[set].im[a] = tim[set][a].data();
    }
  k.build(r.terms, tables);
  // 50 vertices on scattered (x, y, z) index triples, then 22 that share one (y, z) pair
  // (the sum takes those four at a time); pairs in first-use order
  constexpr int kVertices = 72;
  std::vector<int> triple, pairs, index;
  for (int v = 0; v < kVertices; ++v) {
    const bool shared = v >= 50;
    const int ix = (v * 7) % 21, iy = shared ? 3 : (v * 5) % 9, iz = shared ? 1 : v % 4;
    triple.insert(triple.end(), {ix, iy, iz});
    int p = 0;
    while (p < static_cast<int>(pairs.size()) / 2 && !(pairs[2 * p] == iy && pairs[2 * p + 1] == iz)) ++p;
    if (p == static_cast<int>(pairs.size()) / 2) pairs.insert(pairs.end(), {iy, iz});
    index.insert(index.end(), {ix, p});
  }
  const std::size_t pair_count = pairs.size() / 2;
  for (int set = 0; set < (only_above ? 1 : 3); ++set) {
    std::vector<double> pre(pair_count * r.terms.count), pim(pre.size());
    k.pair(tables[set], r.terms.count, pairs.data(), pair_count, pre.data(), pim.data());
    std::vector<double> out(kVertices, 1.5);  // the sum is added
    k.sum(tables[set], pre.data(), pim.data(), r.terms.count, index.data(), kVertices, out.data());
    const double re_sign[3] = {0.0, 1.0, -1.0};
    for (int v = 0; v < kVertices; ++v) {
      cd expected = 0.0;
      double scale = 0.0;
      for (std::size_t j = 0; j < r.terms.count; ++j) {
        cd exponent = 0.0;
        for (int a = 0; a < 3; ++a)
          exponent += cd(re_sign[set] * r.rate_re[a][j], r.rate_im[a][j]) * r.coord[a][triple[3 * v + a]];
        const cd term = cd(r.base_re[set][j], r.base_im[set][j]) * std::exp(exponent);
        expected += term;
        scale += std::abs(term);
      }
      EXPECT_NEAR(out[v], 1.5 + expected.real(), 1e-13 * scale)
          << "set " << set << ", vertex " << v << (even ? ", evenly spaced" : "");
    }
  }
}

TEST(SeparablePressure, ScalarKernelsMatchTheDirectSum) {
  const Kernels scalar{hydro_internal::BuildSeparableTablesScalar, hydro_internal::BuildPairTableScalar,
                       hydro_internal::AddSeparableSumScalar};
  for (bool even : {false, true}) {
    ExpectMatchesDirect(scalar, false, even);
    ExpectMatchesDirect(scalar, true, even);
  }
}

TEST(SeparablePressure, VectorKernelsMatchTheDirectSum) {
  // the kernels a run uses on this CPU (AVX2 where it has it)
  const Kernels chosen{hydro_internal::BuildSeparableTables, hydro_internal::BuildPairTable,
                       hydro_internal::AddSeparableSum};
  for (bool even : {false, true}) {
    ExpectMatchesDirect(chosen, false, even);
    ExpectMatchesDirect(chosen, true, even);
  }
  if (CpuHasAvx2Fma()) {
    const Kernels avx2{hydro_internal::BuildSeparableTablesAvx2, hydro_internal::BuildPairTableAvx2,
                       hydro_internal::AddSeparableSumAvx2};
    for (bool even : {false, true}) {
      ExpectMatchesDirect(avx2, false, even);
      ExpectMatchesDirect(avx2, true, even);
    }
  }
}

SeaParams Jonswap(double heading_deg) {
  SeaParams s;
  s.model = SeaModel::kJonswap;
  s.hs_m = 2.0;
  s.tp_s = 8.0;
  s.components = 64;
  s.spreading_s = 10.0;
  s.directions = 8;
  s.heading_deg = heading_deg;
  s.ramp_s = 0.0;
  return s;
}

// oracle: the same exact integral over every triangle of the wave field's own pressure at
// every vertex (WaveField::PressureAt, one exp and one cos per vertex and component).
// Tolerance 1e-11 of the hull's weight: the pressures differ by round-off, ~1e-14 of
// rho g sum|a| per vertex, and the clipped integral is continuous in them.
void ExpectTablesMatchTheField(const SeaParams& sea_params, const std::vector<double>& times) {
  const HullModel h = BuildHullModel(HullParams{}, kRho, kG);
  const WaveField sea = WaveField::FromParams(sea_params, 3);
  const PressureHullForces forces(h, sea);
  ASSERT_TRUE(forces.uses_axis_tables());
  const double weight_N = h.mass_kg * kG;
  int pose_index = 0;
  for (double t : times) {
    for (const Vec3& axis : {Vec3(1, 2, 0.5), Vec3(-0.3, 1, 0.2), Vec3(0, 0, 1)}) {
      Pose pose = EquilibriumPose(h);
      pose.position_m += Vec3(3.0 * std::sin(t), -2.0, 0.6 * std::cos(1.3 * t + pose_index));
      pose.orientation = Quat(Eigen::AngleAxisd(0.08, axis.normalized()));
      ++pose_index;
      const Wrench w = forces.Compute(pose, t);
      const auto all = testing::FieldPressureIntegral(h, sea, pose, t);
      EXPECT_NEAR((w.force_N - all.force_N).norm(), 0.0, 1e-11 * weight_N) << t;
      EXPECT_NEAR((w.moment_Nm - all.moment_Nm).norm(), 0.0, 1e-11 * weight_N * h.length_m) << t;
    }
  }
}

TEST(SeparablePressure, HullWrenchMatchesTheFieldInDeepWater) {
  ExpectTablesMatchTheField(Jonswap(45.0), {0.0, 7.3, 21.9, 3600.4});
}

TEST(SeparablePressure, HullWrenchMatchesTheFieldAtFiniteDepth) {
  // 25 m: every component on the finite-depth profiles (two terms each)
  SeaParams s = Jonswap(120.0);
  s.depth_m = 25.0;
  ExpectTablesMatchTheField(s, {0.0, 7.3, 21.9});
}

TEST(SeparablePressure, HullWrenchMatchesTheFieldInACrossFade) {
  // two weighted sets during a change of heading, and the start-up ramp
  SeaParams s = Jonswap(0.0);
  s.ramp_s = 5.0;
  s.change_ramp_s = 20.0;
  s.changes.push_back(SeaChange{10.0, 90.0, std::nullopt, std::nullopt});
  ExpectTablesMatchTheField(s, {2.5, 15.0, 29.0});
}

}  // namespace
}  // namespace heavesim
