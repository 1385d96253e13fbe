// The plain C++ pressure sum and the choice between it and the AVX2 one.
#include "sea/pressure_sum.h"

#include <algorithm>
#include <cmath>

#include "common/cpu_features.h"

namespace heavesim::sea_internal {

void AddPressureSumScalar(const PressureTerms& t, const double* xyz, std::size_t n, double* out) {
  double* profile = t.profile_scratch;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = xyz[3 * j], y = xyz[3 * j + 1], z = xyz[3 * j + 2];
    if (t.finite_depth) {
      const double zc = std::clamp(z, -t.depth_m, 0.0);
      for (std::size_t u = 0; u < t.k_count; ++u) {
        const double e = std::exp(t.k[u] * zc);
        profile[u] = (e + t.q[u] / e) * t.inv_1pq[u];
      }
    } else {
      // constant stretching: the profile is held at 1 above still water
      const double zc = std::min(z, 0.0);
      for (std::size_t u = 0; u < t.k_count; ++u) profile[u] = std::exp(t.k[u] * zc);
    }
    double sum = 0.0;
    for (std::size_t c = 0; c < t.count; ++c)
      sum += t.amp[c] * profile[t.k_index[c]] * std::cos(t.kx[c] * x + t.ky[c] * y + t.phase[c]);
    out[j] += sum;
  }
}

void AddPressureSum(const PressureTerms& t, const double* xyz, std::size_t n, double* out) {
  if (CpuHasAvx2Fma())
    AddPressureSumAvx2(t, xyz, n, out);
  else
    AddPressureSumScalar(t, xyz, n, out);
}

}  // namespace heavesim::sea_internal
