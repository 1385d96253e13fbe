// Tests of the vectorised pressure sum (sea/pressure_sum.h) against the plain one and
// against a term-by-term evaluation of the profiles.
#include "sea/pressure_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/cpu_features.h"

namespace heavesim {
namespace {

struct RandomComponents {
  std::vector<double> kx, ky, amp, phase, k, q, inv_1pq, scratch;
  std::vector<int> k_index;
  sea_internal::PressureTerms terms;
};

// 8 wavenumbers x 5 directions padded to 40 components; finite depth 25 m or deep water
RandomComponents MakeComponents(bool finite_depth) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomComponents r;
  const double h = 25.0;
  for (int f = 0; f < 8; ++f) {
    const double k = 0.02 + 0.06 * f;
    r.k.push_back(k);
    const double q = finite_depth ? std::exp(-2.0 * k * h) : 0.0;
    r.q.push_back(q);
    r.inv_1pq.push_back(1.0 / (1.0 + q));
    for (int d = 0; d < 5; ++d) {
      const double dir = 0.3 * d + 0.1 * u(rng);
      r.kx.push_back(k * std::cos(dir));
      r.ky.push_back(k * std::sin(dir));
      r.amp.push_back(1e4 * u(rng));
      r.phase.push_back(3.0 * u(rng));
      r.k_index.push_back(f);
    }
  }
  r.scratch.resize(r.k.size());
  r.terms = {r.kx.data(), r.ky.data(), r.amp.data(), r.phase.data(), r.k_index.data(), r.kx.size(),
             r.k.data(), r.q.data(), r.inv_1pq.data(), r.k.size(), finite_depth, h, r.scratch.data()};
  return r;
}

using SumFn = void (*)(const sea_internal::PressureTerms&, const double*, std::size_t, double*);

// oracle: each component's profile and cos written out (deep: e^{k min(z, 0)}; finite
// depth: cosh k(z + h) / cosh k h on z held in [-h, 0]). Tolerance 1e-13 of sum |amp|:
// a few roundings per term (vector exp 1 ulp, cos 3.5 ulp), profiles <= 1.
void ExpectMatchesTermByTerm(SumFn sum, bool finite_depth) {
  RandomComponents r = MakeComponents(finite_depth);
  std::vector<double> xyz;
  for (int j = 0; j < 30; ++j) xyz.insert(xyz.end(), {-20.0 + 1.4 * j, 8.0 - 0.5 * j, 3.0 - 1.1 * j});
  std::vector<double> out(30, -7.0);
  sum(r.terms, xyz.data(), 30, out.data());
  double scale = 0.0;
  for (double a : r.amp) scale += std::abs(a);
  for (int j = 0; j < 30; ++j) {
    const double x = xyz[3 * j], y = xyz[3 * j + 1], z = xyz[3 * j + 2];
    double expected = -7.0;
    for (std::size_t c = 0; c < r.kx.size(); ++c) {
      const double k = r.k[r.k_index[c]];
      const double profile = finite_depth
                                 ? std::cosh(k * (std::clamp(z, -25.0, 0.0) + 25.0)) / std::cosh(k * 25.0)
                                 : std::exp(k * std::min(z, 0.0));
      expected += r.amp[c] * profile * std::cos(r.kx[c] * x + r.ky[c] * y + r.phase[c]);
    }
    EXPECT_NEAR(out[j], expected, 1e-13 * scale) << "z = " << z;
  }
}

TEST(PressureSum, ScalarMatchesTermByTerm) {
  ExpectMatchesTermByTerm(sea_internal::AddPressureSumScalar, false);
  ExpectMatchesTermByTerm(sea_internal::AddPressureSumScalar, true);
}

TEST(PressureSum, VectorMatchesTermByTerm) {
  // the sum a run uses on this CPU (AVX2 where it has it)
  ExpectMatchesTermByTerm(sea_internal::AddPressureSum, false);
  ExpectMatchesTermByTerm(sea_internal::AddPressureSum, true);
  if (CpuHasAvx2Fma()) {
    ExpectMatchesTermByTerm(sea_internal::AddPressureSumAvx2, false);
    ExpectMatchesTermByTerm(sea_internal::AddPressureSumAvx2, true);
  }
}

}  // namespace
}  // namespace heavesim
