// Internal to src/sea: the dynamic pressure of many wave components at many points, the
// hot loop of the pressure integration (hull.forces: pressure), written once for plain
// C++ and once with SLEEF's vectorised exp and cos (AVX2 + FMA, used where the CPU has them).
//
// Per point x, with the components' constants in arrays:
//   sum_c amp_c P_k(c)(z) cos(kx_c x + ky_c y + phase_c)
// where P is the vertical profile of the component's wavenumber: e^{k min(z, 0)} in deep
// water, (e + q / e) / (1 + q) with e = e^{k clamp(z, -h, 0)} and q = e^{-2 k h} at finite
// depth. Components of one frequency share their wavenumber, so P is evaluated once per
// distinct wavenumber and point (64 exps instead of 512 for 64 frequencies x 8
// directions), and per component only the cos remains.
//
// This header is included by a file compiled with -mavx2 -mfma: it must hold plain
// declarations only, no inline C++ (a copy of an inline function compiled for AVX2 could be
// the one the linker keeps for every caller).
#pragma once

#include <cstddef>

namespace heavesim::sea_internal {

/// Arrays are padded to a multiple of kPressureSumPad with inert entries (amp 0, k 0).
inline constexpr std::size_t kPressureSumPad = 8;

struct PressureTerms {
  // per component (count entries, padded)
  const double* kx = nullptr;
  const double* ky = nullptr;
  const double* amp = nullptr;    // rho g a times the field's weight, Pa
  const double* phase = nullptr;  // the time phase at this call, wrapped, rad
  const int* k_index = nullptr;   // into the wavenumber arrays
  std::size_t count = 0;
  // per distinct wavenumber (k_count entries, padded)
  const double* k = nullptr;
  const double* q = nullptr;        // e^{-2 k h}; finite depth only
  const double* inv_1pq = nullptr;  // 1 / (1 + q); finite depth only
  std::size_t k_count = 0;
  bool finite_depth = false;
  double depth_m = 0.0;
  // scratch of k_count doubles for the profiles at one point
  double* profile_scratch = nullptr;
};

/// out[j] += the sum above at point j; xyz holds n points as x, y, z triples.
void AddPressureSum(const PressureTerms& terms, const double* xyz, std::size_t n, double* out);

/// The two implementations behind AddPressureSum (tests compare them); the AVX2 one only
/// where CpuHasAvx2Fma() (common/cpu_features.h).
void AddPressureSumScalar(const PressureTerms& terms, const double* xyz, std::size_t n,
                          double* out);
void AddPressureSumAvx2(const PressureTerms& terms, const double* xyz, std::size_t n, double* out);

}  // namespace heavesim::sea_internal
