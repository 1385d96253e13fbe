// Internal to src/sea: discretising a spectrum into wave components, and the portable
// random numbers that draw the frequencies and phases.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "sea/sea_params.h"
#include "sea/wave_field.h"

namespace heavesim::sea_internal {

/// Uniform double in [0, 1) from the top 53 bits of one mt19937_64 output. Written out
/// by hand: std::uniform_real_distribution is not specified bit-for-bit across standard
/// libraries, and the same seed must give the same sea everywhere.
inline double UniformFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// The generator of the sea's random draws. The scenario seed is xor-ed with a fixed tag
/// so that another block seeding std::mt19937_64 with the same scenario seed (sensor
/// noise, say) does not draw the same numbers as the wave phases.
inline std::mt19937_64 SeaGenerator(std::uint64_t scenario_seed) {
  constexpr std::uint64_t kSeaStreamTag = 0x5EA0'5EA0'5EA0'5EA0ull;
  return std::mt19937_64(scenario_seed ^ kSeaStreamTag);
}

/// Frequency band of the discretisation, as multiples of the peak frequency.
inline constexpr double kBandLowOverPeak = 0.5;
inline constexpr double kBandHighOverPeak = 3.0;

/// The components of a JONSWAP or Pierson-Moskowitz sea travelling to `heading_rad`,
/// normalised so that 4 sqrt(m0) = Hs over the components.
std::vector<WaveComponent> DiscretiseSpectrum(const SeaParams& params, std::uint64_t seed,
                                              double heading_rad);

}  // namespace heavesim::sea_internal
