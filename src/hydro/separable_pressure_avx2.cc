// The separable tables and sums four terms at a time: SLEEF's vector exp (1 ulp) and
// sincos (3.5 ulp) for the tables, FMA for the products. Compiled with -mavx2 -mfma
// (CMakeLists.txt) and called only where CpuHasAvx2Fma(); hence no C++ headers with
// inline code here (separable_pressure.h).
#include <immintrin.h>
#include <sleef.h>

#include "hydro/separable_pressure.h"

namespace heavesim::hydro_internal {

void SinCosExpAvx2(const double* x, const double* y, std::size_t n, double* s, double* c, double* e) {
  for (std::size_t i = 0; i < n; i += 4) {
    const Sleef___m256d_2 sc = Sleef_sincosd4_u35avx2(_mm256_loadu_pd(x + i));
    _mm256_storeu_pd(s + i, sc.x);
    _mm256_storeu_pd(c + i, sc.y);
    _mm256_storeu_pd(e + i, Sleef_expd4_u10avx2(_mm256_loadu_pd(y + i)));
  }
}

void BuildSeparableTablesAvx2(const SeparableTerms& t, const SeparableTables out[3]) {
  const bool need_exp = t.base_re[kBelowWater] || t.base_re[kSeabedImage];
  const __m256d one = _mm256_set1_pd(1.0);
  // e^{s v} of each set (without the base): (cos, sin) times 1, e or 1 / e
  const auto factors = [&](int a, std::size_t j, __m256d v, __m256d re[3], __m256d im[3]) {
    const Sleef___m256d_2 sc = Sleef_sincosd4_u35avx2(_mm256_mul_pd(_mm256_loadu_pd(t.rate_im[a] + j), v));
    const __m256d e = need_exp ? Sleef_expd4_u10avx2(_mm256_mul_pd(_mm256_loadu_pd(t.rate_re[a] + j), v)) : one;
    const __m256d scale[3] = {one, e, t.base_re[kSeabedImage] ? _mm256_div_pd(one, e) : one};
    for (int set = 0; set < 3; ++set) {
      re[set] = _mm256_mul_pd(scale[set], sc.y);  // sc.x: sin, sc.y: cos
      im[set] = _mm256_mul_pd(scale[set], sc.x);
    }
  };
  // row by row, so that the recurrences of the components run side by side
  double* step_re[3] = {t.scratch, t.scratch + t.count, t.scratch + 2 * t.count};
  double* step_im[3] = {t.scratch + 3 * t.count, t.scratch + 4 * t.count, t.scratch + 5 * t.count};
  for (int a = 0; a < 3; ++a) {
    if (t.step[a] != 0.0) {
      for (std::size_t j = 0; j < t.count; j += 4) {
        __m256d re[3], im[3];
        factors(a, j, _mm256_set1_pd(t.step[a]), re, im);
        for (int set = 0; set < 3; ++set) {
          _mm256_storeu_pd(step_re[set] + j, re[set]);
          _mm256_storeu_pd(step_im[set] + j, im[set]);
        }
      }
    }
    for (std::size_t i = 0; i < t.coord_count[a]; ++i) {
      const bool from_neighbour = t.step[a] != 0.0 && i % kReseedEntries != 0;
      const double v = t.step[a] != 0.0 ? t.coord[a][0] + static_cast<double>(i) * t.step[a] : t.coord[a][i];
      for (std::size_t j = 0; j < t.count; j += 4) {
        const std::size_t at = i * t.count + j;
        if (from_neighbour) {
          // the neighbour's entry times e^{s step} (the base, if any, rides along)
          for (int set = 0; set < 3; ++set) {
            if (!t.base_re[set]) continue;
            const __m256d r0 = _mm256_loadu_pd(out[set].re[a] + at - t.count);
            const __m256d q0 = _mm256_loadu_pd(out[set].im[a] + at - t.count);
            const __m256d sr = _mm256_loadu_pd(step_re[set] + j), si = _mm256_loadu_pd(step_im[set] + j);
            _mm256_storeu_pd(out[set].re[a] + at, _mm256_fmsub_pd(r0, sr, _mm256_mul_pd(q0, si)));
            _mm256_storeu_pd(out[set].im[a] + at, _mm256_fmadd_pd(r0, si, _mm256_mul_pd(q0, sr)));
          }
          continue;
        }
        __m256d re[3], im[3];
        factors(a, j, _mm256_set1_pd(v), re, im);
        for (int set = 0; set < 3; ++set) {
          if (!t.base_re[set]) continue;
          __m256d r = re[set], q = im[set];
          if (a == 0) {
            const __m256d br = _mm256_loadu_pd(t.base_re[set] + j), bi = _mm256_loadu_pd(t.base_im[set] + j);
            r = _mm256_fmsub_pd(br, re[set], _mm256_mul_pd(bi, im[set]));
            q = _mm256_fmadd_pd(br, im[set], _mm256_mul_pd(bi, re[set]));
          }
          _mm256_storeu_pd(out[set].re[a] + at, r);
          _mm256_storeu_pd(out[set].im[a] + at, q);
        }
      }
    }
  }
}

void BuildPairTableAvx2(const SeparableTables& t, std::size_t count, const int* pairs,
                        std::size_t pair_count, double* pair_re, double* pair_im) {
  for (std::size_t p = 0; p < pair_count; ++p) {
    const double *ar = t.re[1] + pairs[2 * p] * count, *ai = t.im[1] + pairs[2 * p] * count;
    const double *br = t.re[2] + pairs[2 * p + 1] * count, *bi = t.im[2] + pairs[2 * p + 1] * count;
    double* re = pair_re + p * count;
    double* im = pair_im + p * count;
    for (std::size_t j = 0; j < count; j += 4) {
      const __m256d xr = _mm256_loadu_pd(ar + j), xi = _mm256_loadu_pd(ai + j);
      const __m256d yr = _mm256_loadu_pd(br + j), yi = _mm256_loadu_pd(bi + j);
      _mm256_storeu_pd(re + j, _mm256_fmsub_pd(xr, yr, _mm256_mul_pd(xi, yi)));
      _mm256_storeu_pd(im + j, _mm256_fmadd_pd(xr, yi, _mm256_mul_pd(xi, yr)));
    }
  }
}

namespace {

// Re sum_j x_j p_j of one vertex on four accumulators (count is a multiple of 8): four
// independent chains of FMAs, so that their latency does not bound the loop
double SumOne(const double* xr, const double* xi, const double* pr, const double* pi,
              std::size_t count) {
  __m256d rr0 = _mm256_setzero_pd(), ii0 = rr0, rr1 = rr0, ii1 = rr0;
  for (std::size_t j = 0; j < count; j += 8) {
    rr0 = _mm256_fmadd_pd(_mm256_loadu_pd(xr + j), _mm256_loadu_pd(pr + j), rr0);
    ii0 = _mm256_fmadd_pd(_mm256_loadu_pd(xi + j), _mm256_loadu_pd(pi + j), ii0);
    rr1 = _mm256_fmadd_pd(_mm256_loadu_pd(xr + j + 4), _mm256_loadu_pd(pr + j + 4), rr1);
    ii1 = _mm256_fmadd_pd(_mm256_loadu_pd(xi + j + 4), _mm256_loadu_pd(pi + j + 4), ii1);
  }
  // the lanes added in a fixed order: the same bytes every run
  alignas(32) double lane[4];
  _mm256_store_pd(lane, _mm256_add_pd(_mm256_sub_pd(rr0, ii0), _mm256_sub_pd(rr1, ii1)));
  return (lane[0] + lane[1]) + (lane[2] + lane[3]);
}

// the same for four vertices that share their pair row: the row is loaded once for the
// four, 10 loads per 4 terms instead of 16 (the sum is bound by the loads)
void SumFour(const SeparableTables& t, const double* pr, const double* pi, std::size_t count,
             const int* index, double* out) {
  const double* xr[4];
  const double* xi[4];
  for (int k = 0; k < 4; ++k) {
    xr[k] = t.re[0] + index[2 * k] * count;
    xi[k] = t.im[0] + index[2 * k] * count;
  }
  __m256d rr[4], ii[4];
  for (int k = 0; k < 4; ++k) rr[k] = ii[k] = _mm256_setzero_pd();
  for (std::size_t j = 0; j < count; j += 4) {
    const __m256d p_re = _mm256_loadu_pd(pr + j), p_im = _mm256_loadu_pd(pi + j);
    for (int k = 0; k < 4; ++k) {
      rr[k] = _mm256_fmadd_pd(_mm256_loadu_pd(xr[k] + j), p_re, rr[k]);
      ii[k] = _mm256_fmadd_pd(_mm256_loadu_pd(xi[k] + j), p_im, ii[k]);
    }
  }
  for (int k = 0; k < 4; ++k) {
    alignas(32) double lane[4];
    _mm256_store_pd(lane, _mm256_sub_pd(rr[k], ii[k]));
    out[k] += (lane[0] + lane[1]) + (lane[2] + lane[3]);
  }
}

}  // namespace

void AddSeparableSumAvx2(const SeparableTables& t, const double* pair_re, const double* pair_im,
                         std::size_t count, const int* index, std::size_t n, double* out) {
  std::size_t v = 0;
  while (v < n) {
    const int pair = index[2 * v + 1];
    const double *pr = pair_re + pair * count, *pi = pair_im + pair * count;
    if (v + 4 <= n && index[2 * v + 3] == pair && index[2 * v + 5] == pair && index[2 * v + 7] == pair) {
      SumFour(t, pr, pi, count, index + 2 * v, out + v);
      v += 4;
      continue;
    }
    const std::size_t ox = index[2 * v] * count;
    out[v] += SumOne(t.re[0] + ox, t.im[0] + ox, pr, pi, count);
    ++v;
  }
}

}  // namespace heavesim::hydro_internal
