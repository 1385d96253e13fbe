// Internal to src/sea: discretising a spectrum into wave components. The frequencies and
// phases are drawn from the scenario seed's random stream "sea.spectrum" (common/random.h).
#pragma once

#include <cstdint>
#include <vector>

#include "common/random.h"
#include "sea/sea_params.h"
#include "sea/wave_field.h"

namespace heavesim::sea_internal {

/// The sea's random draws: the stream "sea.spectrum" of the scenario seed (mt19937_64).
inline RandomStream SeaGenerator(std::uint64_t scenario_seed) {
  return RandomStream(scenario_seed, streams::kSeaSpectrum);
}

/// Frequency band of the discretisation, as multiples of the peak frequency.
inline constexpr double kBandLowOverPeak = 0.5;
inline constexpr double kBandHighOverPeak = 3.0;

/// The components of a JONSWAP or Pierson-Moskowitz sea travelling to `heading_rad`,
/// normalised so that 4 sqrt(m0) = Hs over the components.
std::vector<WaveComponent> DiscretiseSpectrum(const SeaParams& params, std::uint64_t seed,
                                              double heading_rad);

}  // namespace heavesim::sea_internal
