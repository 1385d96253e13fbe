// A seeded Gaussian source that gives the same bits on every standard library.
// std::normal_distribution is not specified bit for bit (libstdc++, libc++ and MSVC
// draw differently), so the generator and the transform are ours:
//   splitmix64 (Steele, Lea, Flood 2014): one 64-bit word of state, full period 2^64,
//     any seed (0 included) is fine, which suits "seed from the scenario";
//   doubles from the top 53 bits (exact on [0, 1) in steps of 2^-53);
//   Box-Muller, cosine branch only: z = sqrt(-2 ln u1) cos(2 pi u2).
// Dropping the sine branch costs a second draw per value but keeps the whole state in
// the one word, so a copied channel or a reseed needs nothing else. The remaining
// portability assumption is that std::log and std::cos round the same way (true of
// glibc's correctly rounded versions; other libms may differ in the last bit).
#pragma once

#include <cmath>
#include <cstdint>

namespace heavesim {

/// Advances the splitmix64 state and returns the next 64-bit output.
inline std::uint64_t SplitMix64Next(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Uniform on [0, 1) from the top 53 bits of one draw.
inline double UnitFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// One standard normal value (two draws of the state).
inline double StandardGaussian(std::uint64_t* state) {
  // u1 on (0, 1] so that the log is finite; u2 on [0, 1)
  const double u1 = static_cast<double>((SplitMix64Next(state) >> 11) + 1) * 0x1.0p-53;
  const double u2 = UnitFromBits(SplitMix64Next(state));
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace heavesim
