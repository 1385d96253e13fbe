// The pressure sum four components at a time with SLEEF's vector exp (1 ulp,
// Sleef_expd4_u10avx2) and cos (3.5 ulp, Sleef_cosd4_u35avx2: a quarter faster than the
// 1-ulp one; 3.5 ulp of one term is ~1e-15 of the sum). Compiled with -mavx2 -mfma (CMakeLists.txt) and called only where
// CpuHasAvx2Fma(); hence no C++ headers with inline code here (pressure_sum.h).
#include <immintrin.h>
#include <sleef.h>

#include "sea/pressure_sum.h"

namespace heavesim::sea_internal {

void AddPressureSumAvx2(const PressureTerms& t, const double* xyz, std::size_t n, double* out) {
  double* profile = t.profile_scratch;
  const __m256d zero = _mm256_setzero_pd();
  const __m256d floor = _mm256_set1_pd(-t.depth_m);
  const __m256d all_lanes = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  for (std::size_t j = 0; j < n; ++j) {
    const double z = xyz[3 * j + 2];
    const __m256d x = _mm256_set1_pd(xyz[3 * j]), y = _mm256_set1_pd(xyz[3 * j + 1]);
    if (t.finite_depth) {
      const __m256d zc = _mm256_min_pd(_mm256_max_pd(_mm256_set1_pd(z), floor), zero);
      for (std::size_t u = 0; u < t.k_count; u += 4) {
        const __m256d e = Sleef_expd4_u10avx2(_mm256_mul_pd(_mm256_loadu_pd(t.k + u), zc));
        const __m256d image = _mm256_div_pd(_mm256_loadu_pd(t.q + u), e);
        _mm256_storeu_pd(profile + u, _mm256_mul_pd(_mm256_add_pd(e, image), _mm256_loadu_pd(t.inv_1pq + u)));
      }
    } else {
      const __m256d zc = _mm256_min_pd(_mm256_set1_pd(z), zero);
      for (std::size_t u = 0; u < t.k_count; u += 4)
        _mm256_storeu_pd(profile + u, Sleef_expd4_u10avx2(_mm256_mul_pd(_mm256_loadu_pd(t.k + u), zc)));
    }
    __m256d sum = zero;
    for (std::size_t c = 0; c < t.count; c += 4) {
      const __m256d arg = _mm256_fmadd_pd(_mm256_loadu_pd(t.kx + c), x,
                                          _mm256_fmadd_pd(_mm256_loadu_pd(t.ky + c), y, _mm256_loadu_pd(t.phase + c)));
      const __m128i idx = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t.k_index + c));
      const __m256d p = _mm256_mask_i32gather_pd(zero, profile, idx, all_lanes, 8);
      sum = _mm256_fmadd_pd(_mm256_mul_pd(_mm256_loadu_pd(t.amp + c), p), Sleef_cosd4_u35avx2(arg), sum);
    }
    // the four lanes added in a fixed order: the same bytes every run
    alignas(32) double lane[4];
    _mm256_store_pd(lane, sum);
    out[j] += (lane[0] + lane[1]) + (lane[2] + lane[3]);
  }
}

}  // namespace heavesim::sea_internal
