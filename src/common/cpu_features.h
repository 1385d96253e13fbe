// What the CPU can run, asked once: the vector kernels compiled for AVX2 + FMA
// (sea/pressure_sum_avx2.cc, hydro/separable_pressure_avx2.cc) are called only when it
// has both, and the plain C++ ones otherwise.
#pragma once

namespace heavesim {

inline bool CpuHasAvx2Fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

}  // namespace heavesim
