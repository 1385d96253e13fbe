// Internal to src/hydro: the waves' dynamic pressure at the vertices of a rigid mesh from
// tables along the body's three axes, instead of one exp and one cos per vertex and
// component.
//
// A linear component's dynamic pressure at a world point is Re[A e^{k z} e^{i (k.x + th)}]
// (deep water; at finite depth the sum of that and a mirror term in e^{-k z}). On a rigid
// hull the world point is x = c + R v with v fixed in the body, so the exponent is
// affine in v:  k z + i k.x = const + sum_a s_a v_a,  s_a = k R_{2a} + i (R^T k)_a. The term
// therefore factors over the body axes:
//   b e^{s_x v_x} e^{s_y v_y} e^{s_z v_z},  b = A e^{k c_z + i (k.c + th)}.
// A meshed hull has few distinct body coordinates per axis (a 40 x 16 x 5 m box at 2 m
// panels: 21, 9 and 4 against ~500 vertices), so the tables e^{s_a v_a} cost a few complex
// exponentials per component; the products of two axes' tables at the (y, z) pairs the
// vertices use (at most 36 there) leave one complex product per vertex and component.
// The identity is exact; it holds where the profile is the exponential (below still
// water), and with s_a = i (R^T k)_a for the held profile above it (PressureHullForces
// picks the set per vertex).
//
// This header is included by a file compiled with -mavx2 -mfma: plain declarations only
// (see sea/pressure_sum.h).
#pragma once

#include <cstddef>

namespace heavesim::hydro_internal {

/// Term arrays are padded to a multiple of kSeparablePad with zeros (inert: base 0): two
/// vectors of four, so that the sums run four independent chains of FMAs.
inline constexpr std::size_t kSeparablePad = 8;

/// The three sets of terms a component gives, by the profile they carry:
enum SeparableSet {
  kAboveWater = 0,  // held at 1 above still water: rates i (R^T k)_a
  kBelowWater = 1,  // e^{k z}: rates k R_{2a} + i (R^T k)_a
  kSeabedImage = 2  // finite depth's mirror term in e^{-k z}: rates -k R_{2a} + i (R^T k)_a
};

struct SeparableTerms {
  // per component (count entries, padded) and slot (body axis): the real part k R_{2a}
  // and the imaginary part (R^T k)_a of the below-water rate, from which all three follow
  const double* rate_re[3] = {nullptr, nullptr, nullptr};
  const double* rate_im[3] = {nullptr, nullptr, nullptr};
  // per set (SeparableSet): the bases b, or null where the set is not wanted
  const double* base_re[3] = {nullptr, nullptr, nullptr};
  const double* base_im[3] = {nullptr, nullptr, nullptr};
  std::size_t count = 0;
  // the distinct body coordinates of each slot, m
  const double* coord[3] = {nullptr, nullptr, nullptr};
  std::size_t coord_count[3] = {0, 0, 0};
  // a slot's spacing where its coordinates are evenly spaced (coord[0] + i step within
  // kEvenSpacingTolerance_m), else 0. Evenly spaced entries follow from their neighbour by
  // one complex product with e^{s step}, reseeded exactly every kReseedEntries.
  double step[3] = {0.0, 0.0, 0.0};
  // scratch of 6 * count doubles (the steps' factors of the three sets)
  double* scratch = nullptr;
};

/// How far an evenly spaced slot's coordinates may stray from coord[0] + i step: the
/// phase error k * 1e-12 rad is ~1e-12 of a term (a box mesh strays by ~1e-14 m).
inline constexpr double kEvenSpacingTolerance_m = 1e-12;
inline constexpr std::size_t kReseedEntries = 8;

/// One set's tables. Slot a, entry (i, j) at [i * count + j]: e^{s_{j,a} coord_a[i]}, times
/// b_j in slot 0; real and imaginary parts in separate arrays of coord_count[a] * count.
struct SeparableTables {
  double* re[3] = {nullptr, nullptr, nullptr};
  double* im[3] = {nullptr, nullptr, nullptr};
};

/// Fills the tables of the wanted sets (out[set], for the sets with a base). The sets
/// share the cos and sin of the imaginary part and the exp of the real one: one sincos
/// and at most one exp per component and coordinate.
void BuildSeparableTables(const SeparableTerms& terms, const SeparableTables out[3]);

/// The products of axes 1 and 2 at the coordinate pairs the vertices use: entry (p, j) at
/// [p * count + j] is table 1 at pairs[2p] times table 2 at pairs[2p + 1]. A vertex then
/// costs one complex product per term: Re(X Y Z) = Re(X (Y Z)).
void BuildPairTable(const SeparableTables& tables, std::size_t count, const int* pairs,
                    std::size_t pair_count, double* pair_re, double* pair_im);

/// out[v] += Re sum_j X[i][j] P[p][j] for n vertices given as (i, p): the index of their
/// axis-0 coordinate and of their pair. Runs of four vertices with the same pair, one
/// after the other, are summed together (one load of the pair's row for the four).
void AddSeparableSum(const SeparableTables& tables, const double* pair_re, const double* pair_im,
                     std::size_t count, const int* index, std::size_t n, double* out);

/// s[i] = sin x[i], c[i] = cos x[i], e[i] = exp y[i] for n entries, n a multiple of
/// kSeparablePad (the bases' phases and profile factors, one per component).
void SinCosExp(const double* x, const double* y, std::size_t n, double* s, double* c, double* e);

/// The implementations behind the four (tests compare them); the AVX2 ones only where
/// CpuHasAvx2Fma() (common/cpu_features.h).
void SinCosExpScalar(const double* x, const double* y, std::size_t n, double* s, double* c, double* e);
void SinCosExpAvx2(const double* x, const double* y, std::size_t n, double* s, double* c, double* e);
void BuildSeparableTablesScalar(const SeparableTerms& terms, const SeparableTables out[3]);
void BuildSeparableTablesAvx2(const SeparableTerms& terms, const SeparableTables out[3]);
void BuildPairTableScalar(const SeparableTables& tables, std::size_t count, const int* pairs,
                          std::size_t pair_count, double* pair_re, double* pair_im);
void BuildPairTableAvx2(const SeparableTables& tables, std::size_t count, const int* pairs,
                        std::size_t pair_count, double* pair_re, double* pair_im);
void AddSeparableSumScalar(const SeparableTables& tables, const double* pair_re,
                           const double* pair_im, std::size_t count, const int* index,
                           std::size_t n, double* out);
void AddSeparableSumAvx2(const SeparableTables& tables, const double* pair_re,
                         const double* pair_im, std::size_t count, const int* index,
                         std::size_t n, double* out);

}  // namespace heavesim::hydro_internal
