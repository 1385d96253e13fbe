// The plain C++ separable tables and sums, and the choice between them and the AVX2 ones.
#include "hydro/separable_pressure.h"

#include <cmath>

#include "common/cpu_features.h"

namespace heavesim::hydro_internal {

void SinCosExpScalar(const double* x, const double* y, std::size_t n, double* s, double* c, double* e) {
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
    e[i] = std::exp(y[i]);
  }
}

void BuildSeparableTablesScalar(const SeparableTerms& t, const SeparableTables out[3]) {
  const bool need_exp = t.base_re[kBelowWater] || t.base_re[kSeabedImage];
  // e^{s v} of each set (without the base): (c, s) times 1, e or 1 / e
  const auto factors = [&](int a, std::size_t j, double v, double re[3], double im[3]) {
    const double phi = t.rate_im[a][j] * v;
    const double c = std::cos(phi), s = std::sin(phi);
    const double e = need_exp ? std::exp(t.rate_re[a][j] * v) : 1.0;
    const double scale[3] = {1.0, e, 1.0 / e};
    for (int set = 0; set < 3; ++set) {
      re[set] = scale[set] * c;
      im[set] = scale[set] * s;
    }
  };
  for (int a = 0; a < 3; ++a) {
    for (std::size_t j = 0; j < t.count; ++j) {
      double step_re[3], step_im[3];
      if (t.step[a] != 0.0) factors(a, j, t.step[a], step_re, step_im);
      for (std::size_t i = 0; i < t.coord_count[a]; ++i) {
        const std::size_t at = i * t.count + j;
        if (t.step[a] != 0.0 && i % kReseedEntries != 0) {
          // the neighbour's entry times e^{s step} (the base, if any, rides along)
          for (int set = 0; set < 3; ++set) {
            if (!t.base_re[set]) continue;
            const double r0 = out[set].re[a][at - t.count], q0 = out[set].im[a][at - t.count];
            out[set].re[a][at] = r0 * step_re[set] - q0 * step_im[set];
            out[set].im[a][at] = r0 * step_im[set] + q0 * step_re[set];
          }
          continue;
        }
        const double v = t.step[a] != 0.0 ? t.coord[a][0] + static_cast<double>(i) * t.step[a] : t.coord[a][i];
        double re[3], im[3];
        factors(a, j, v, re, im);
        for (int set = 0; set < 3; ++set) {
          if (!t.base_re[set]) continue;
          double r = re[set], q = im[set];
          if (a == 0) {
            const double br = t.base_re[set][j], bi = t.base_im[set][j];
            r = br * re[set] - bi * im[set];
            q = br * im[set] + bi * re[set];
          }
          out[set].re[a][at] = r;
          out[set].im[a][at] = q;
        }
      }
    }
  }
}

void BuildPairTableScalar(const SeparableTables& t, std::size_t count, const int* pairs,
                          std::size_t pair_count, double* pair_re, double* pair_im) {
  for (std::size_t p = 0; p < pair_count; ++p) {
    const double *ar = t.re[1] + pairs[2 * p] * count, *ai = t.im[1] + pairs[2 * p] * count;
    const double *br = t.re[2] + pairs[2 * p + 1] * count, *bi = t.im[2] + pairs[2 * p + 1] * count;
    double* re = pair_re + p * count;
    double* im = pair_im + p * count;
    for (std::size_t j = 0; j < count; ++j) {
      re[j] = ar[j] * br[j] - ai[j] * bi[j];
      im[j] = ar[j] * bi[j] + ai[j] * br[j];
    }
  }
}

void AddSeparableSumScalar(const SeparableTables& t, const double* pair_re, const double* pair_im,
                           std::size_t count, const int* index, std::size_t n, double* out) {
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t ox = index[2 * v] * count, op = index[2 * v + 1] * count;
    const double *xr = t.re[0] + ox, *xi = t.im[0] + ox;
    const double *pr = pair_re + op, *pi = pair_im + op;
    double sum = 0.0;
    for (std::size_t j = 0; j < count; ++j) sum += xr[j] * pr[j] - xi[j] * pi[j];
    out[v] += sum;
  }
}

void SinCosExp(const double* x, const double* y, std::size_t n, double* s, double* c, double* e) {
  if (CpuHasAvx2Fma())
    SinCosExpAvx2(x, y, n, s, c, e);
  else
    SinCosExpScalar(x, y, n, s, c, e);
}

void BuildSeparableTables(const SeparableTerms& terms, const SeparableTables out[3]) {
  if (CpuHasAvx2Fma())
    BuildSeparableTablesAvx2(terms, out);
  else
    BuildSeparableTablesScalar(terms, out);
}

void BuildPairTable(const SeparableTables& tables, std::size_t count, const int* pairs,
                    std::size_t pair_count, double* pair_re, double* pair_im) {
  if (CpuHasAvx2Fma())
    BuildPairTableAvx2(tables, count, pairs, pair_count, pair_re, pair_im);
  else
    BuildPairTableScalar(tables, count, pairs, pair_count, pair_re, pair_im);
}

void AddSeparableSum(const SeparableTables& tables, const double* pair_re, const double* pair_im,
                     std::size_t count, const int* index, std::size_t n, double* out) {
  if (CpuHasAvx2Fma())
    AddSeparableSumAvx2(tables, pair_re, pair_im, count, index, n, out);
  else
    AddSeparableSumScalar(tables, pair_re, pair_im, count, index, n, out);
}

}  // namespace heavesim::hydro_internal
