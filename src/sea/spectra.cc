// Wave spectra (DNV-RP-C205 3.5.5, in terms of Hs and Tp) and their discretisation into
// the components of an irregular sea.
#include "sea/spectra.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sea/dispersion.h"

namespace heavesim {

double PiersonMoskowitzDensity(double omega_rad_s, double hs_m, double tp_s) {
  if (omega_rad_s <= 0.0) return 0.0;
  // S(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4); its integral over w > 0 is Hs^2/16
  const double wp = 2.0 * kPi / tp_s;
  const double r = wp / omega_rad_s;
  const double r4 = (r * r) * (r * r);
  return 5.0 / 16.0 * hs_m * hs_m * r4 / omega_rad_s * std::exp(-1.25 * r4);
}

double JonswapDensity(double omega_rad_s, double hs_m, double tp_s, double gamma) {
  if (omega_rad_s <= 0.0) return 0.0;
  // PM times the peak enhancement gamma^r, with A = 1 - 0.287 ln(gamma) keeping the
  // integral close to Hs^2/16 (within about 1 %; the discretised sea is renormalised
  // exactly anyway). gamma = 1 gives PM.
  const double wp = 2.0 * kPi / tp_s;
  const double sigma = omega_rad_s <= wp ? 0.07 : 0.09;
  const double dw = (omega_rad_s - wp) / (sigma * wp);
  const double r = std::exp(-0.5 * dw * dw);
  const double a_gamma = 1.0 - 0.287 * std::log(gamma);
  return a_gamma * PiersonMoskowitzDensity(omega_rad_s, hs_m, tp_s) * std::pow(gamma, r);
}

std::vector<DirectionBin> Cos2sSpreading(double s, int directions) {
  if (s <= 0.0 || directions <= 1) return {DirectionBin{0.0, 1.0}};
  // bin centres over [-pi/2, pi/2]; weights ~ cos^{2s}(th/2), normalised over the bins
  std::vector<DirectionBin> bins(static_cast<std::size_t>(directions));
  const double width = kPi / directions;
  double sum = 0.0;
  for (int j = 0; j < directions; ++j) {
    const double th = -0.5 * kPi + (j + 0.5) * width;
    bins[j].offset_rad = th;
    bins[j].weight = std::pow(std::cos(0.5 * th), 2.0 * s);
    sum += bins[j].weight;
  }
  for (auto& b : bins) b.weight /= sum;
  return bins;
}

namespace sea_internal {

std::vector<WaveComponent> DiscretiseSpectrum(const SeaParams& params, std::uint64_t seed,
                                              double heading_rad) {
  if (params.components < 1) {
    throw std::invalid_argument("sea.components: must be >= 1, got " +
                                std::to_string(params.components));
  }
  if (!(params.hs_m > 0.0) || !(params.tp_s > 0.0)) {
    throw std::invalid_argument("sea: hs_m and tp_s must be > 0, got " +
                                std::to_string(params.hs_m) + ", " + std::to_string(params.tp_s));
  }
  const bool jonswap = params.model == SeaModel::kJonswap;
  if (jonswap && !(params.gamma >= 1.0)) {
    throw std::invalid_argument("sea.gamma: must be >= 1, got " + std::to_string(params.gamma));
  }

  // band [0.5 wp, 3 wp]: below 0.5 wp PM holds exp(-20) of its energy (nothing); above
  // 3 wp about 1.5 % of m0 (PM, less for JONSWAP), in waves shorter than a ninth of the
  // peak wavelength that a hull filters out. The renormalisation below restores Hs.
  const int n = params.components;
  const double wp = 2.0 * kPi / params.tp_s;
  const double w_lo = kBandLowOverPeak * wp;
  const double dw = (kBandHighOverPeak - kBandLowOverPeak) * wp / n;

  // each equal bin of width dw is cut into one sub-bin per direction, and each
  // (frequency, direction) component gets its own frequency, jittered inside its sub-bin:
  // had the directions of a bin shared one frequency, they would add coherently at a
  // point and a point record would not have the Hs it claims (for the shipped
  // jonswap_hs2, a 3 h record at the origin was up to 20 % off Hs over seeds 1 to 6;
  // tests/sea/spectra_test.cc, PointRecord). Equal spacing would make the sea repeat
  // every 2 pi / dw, the jitter breaks that. Which direction takes which sub-bin is a
  // random permutation per bin, so direction and frequency stay uncorrelated.
  // Draws: n m jitters, then n m phases, then (m > 1 only) m - 1 per bin for the
  // permutations; with one direction this is the long-crested sea of old, draw for draw.
  const std::vector<DirectionBin> bins = Cos2sSpreading(params.spreading_s, params.directions);
  const int m = static_cast<int>(bins.size());
  RandomStream rng = SeaGenerator(seed);
  std::vector<double> jitter(static_cast<std::size_t>(n) * m), phase(jitter.size());
  for (double& u : jitter) u = rng.Unit();
  for (double& ph : phase) ph = 2.0 * kPi * rng.Unit();
  std::vector<int> sub_bin(jitter.size());
  for (int i = 0; i < n; ++i) {
    int* perm = &sub_bin[static_cast<std::size_t>(i) * m];
    for (int j = 0; j < m; ++j) perm[j] = j;
    for (int j = m - 1; j > 0; --j) {  // Fisher-Yates from our own uniform draws (portable)
      const int r = std::min(j, static_cast<int>(rng.Unit() * (j + 1)));
      std::swap(perm[j], perm[r]);
    }
  }

  // the energy of bin i, E_i = dw sum_j w_j S(w_ij) (the density at the bin's own
  // frequencies), split over the directions by their weights: a_ij^2 / 2 = E_i w_j
  std::vector<double> omega(jitter.size()), band_amp(n);
  double m0 = 0.0;
  for (int i = 0; i < n; ++i) {
    double density = 0.0;
    for (int j = 0; j < m; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i) * m + j;
      omega[ij] = m == 1 ? w_lo + (i + jitter[ij]) * dw
                         : w_lo + (i + (sub_bin[ij] + jitter[ij]) / m) * dw;
      const double s = jonswap ? JonswapDensity(omega[ij], params.hs_m, params.tp_s, params.gamma)
                               : PiersonMoskowitzDensity(omega[ij], params.hs_m, params.tp_s);
      density += bins[j].weight * s;
    }
    band_amp[i] = std::sqrt(2.0 * density * dw);  // a_i^2 / 2 = E_i
    m0 += 0.5 * band_amp[i] * band_amp[i];
  }
  // exact normalisation over the components: 4 sqrt(m0) = Hs
  const double scale = params.hs_m / (4.0 * std::sqrt(m0));

  std::vector<WaveComponent> out;
  out.reserve(jitter.size());
  for (int i = 0; i < n; ++i) {
    const double amp = band_amp[i] * scale;
    for (int j = 0; j < m; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i) * m + j;
      WaveComponent c;
      c.amplitude_m = amp * std::sqrt(bins[j].weight);
      c.omega_rad_s = omega[ij];
      c.wavenumber_rad_m = Wavenumber(omega[ij], params.gravity_mps2, params.depth_m);
      c.direction_rad = heading_rad + bins[j].offset_rad;
      c.phase_rad = phase[ij];
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace sea_internal
}  // namespace heavesim
