// Wave spectra (DNV-RP-C205 3.5.5, in terms of Hs and Tp) and their discretisation into
// the components of an irregular sea.
#include "sea/spectra.h"

#include <cmath>
#include <stdexcept>
#include <string>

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

  // one frequency per equal bin, jittered inside it: equal spacing would make the sea
  // repeat every 2 pi / dw (a few minutes), jitter breaks that. Draws: n jitters first,
  // then one phase per (frequency, direction) in that order.
  RandomStream rng = SeaGenerator(seed);
  std::vector<double> omega(n), amp(n);
  double m0 = 0.0;
  for (int i = 0; i < n; ++i) {
    omega[i] = w_lo + (i + rng.Unit()) * dw;
    const double s = jonswap ? JonswapDensity(omega[i], params.hs_m, params.tp_s, params.gamma)
                             : PiersonMoskowitzDensity(omega[i], params.hs_m, params.tp_s);
    amp[i] = std::sqrt(2.0 * s * dw);
    m0 += 0.5 * amp[i] * amp[i];
  }
  // exact normalisation over the components: 4 sqrt(m0) = Hs
  const double scale = params.hs_m / (4.0 * std::sqrt(m0));
  for (double& a : amp) a *= scale;

  // split each frequency over the direction bins, a_ij = a_i sqrt(w_j): energy is kept
  const std::vector<DirectionBin> bins = Cos2sSpreading(params.spreading_s, params.directions);
  std::vector<WaveComponent> out;
  out.reserve(static_cast<std::size_t>(n) * bins.size());
  for (int i = 0; i < n; ++i) {
    for (const DirectionBin& b : bins) {
      WaveComponent c;
      c.amplitude_m = amp[i] * std::sqrt(b.weight);
      c.omega_rad_s = omega[i];
      c.wavenumber_rad_m = omega[i] * omega[i] / params.gravity_mps2;  // deep water
      c.direction_rad = heading_rad + b.offset_rad;
      c.phase_rad = 2.0 * kPi * rng.Unit();
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace sea_internal
}  // namespace heavesim
