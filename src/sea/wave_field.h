// WaveField: linear (Airy) waves as a sum of components, deep water or over a flat seabed.
//   elevation   eta(x, y, t) = sum a_i cos(k_i (x cos th_i + y sin th_i) - w_i t + ph_i)
//   pressure    p = rho g (-z) + rho g sum a_i P_i(z) cos(...)   (z up, 0 = still water)
// with P_i = e^{k_i z} in deep water (sea.depth_m unset, k = w^2 / g) and
// cosh(k_i (z + h)) / cosh(k_i h) at depth h (w^2 = g k tanh(k h); dispersion.h). The
// profiles are held at their z = 0 values above still water (constant stretching), so
// the total pressure is ~0 at the free surface to first order; callers clip p at 0 to
// find the wetted surface. Below the seabed they are held at z = -h.
// Regular seas come from the paper's Formula (1) or from amplitude and period; irregular
// seas from JONSWAP / Pierson-Moskowitz spectra with seeded phases, one frequency per
// (frequency, direction) component (spectra.cc), so a point record has the Hs it claims.
// A scheduled change (sea.changes) cross-fades the old components into the new ones over
// sea.change_ramp_s with a raised cosine: field = (1 - r) old + r new, r = (1 - cos(pi
// (t - at_s) / change_ramp_s)) / 2, so the elevation and its rate are continuous; from
// at_s + change_ramp_s on the field is the new components' alone. Where the old and new
// fields are uncorrelated (away from the origin after a heading change) the variance
// dips to half at mid-ramp.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/types.h"
#include "sea/dispersion.h"
#include "sea/sea_params.h"

namespace heavesim {

struct WaveComponent {
  double amplitude_m = 0.0;
  double omega_rad_s = 0.0;
  double wavenumber_rad_m = 0.0;
  double direction_rad = 0.0;  // direction of travel, from world +x, counter-clockwise
  double phase_rad = 0.0;
};

/// The paper's Formula (1): a = 0.015 U^2 + 1.5, T_w = -0.0014 U^3 + 0.042 U^2 + 5.6.
struct RegularWaveFromWind {
  double amplitude_m;
  double period_s;
};
RegularWaveFromWind PaperFormula1(double wind_speed_mps);

/// The sea's characteristic wave at its first epoch: Hs and Tp of a spectrum; the
/// height 2a and the period of a regular sea (Formula (1) unless given), as the
/// scenario writes them. What campaigns sweep and filter by steepness.
struct CharacteristicWave {
  double height_m;
  double period_s;
};
CharacteristicWave CharacteristicWaveOf(const SeaParams& params);

/// Spectral densities S(w) in m^2 s / rad, from Hs and Tp.
double JonswapDensity(double omega_rad_s, double hs_m, double tp_s, double gamma);
double PiersonMoskowitzDensity(double omega_rad_s, double hs_m, double tp_s);

/// Cos-2s directional spreading (Longuet-Higgins), D(th) ~ cos^{2s}(th / 2), th the offset
/// from the mean heading, sampled at the centres of `directions` equal bins over
/// [-90, +90] deg and normalised so the weights sum to 1 (energy kept exactly; the part
/// of the cos-2s form beyond +/-90 deg is dropped). s <= 0 or directions <= 1: one bin.
struct DirectionBin {
  double offset_rad = 0.0;
  double weight = 1.0;  // fraction of the frequency component's energy (a^2)
};
std::vector<DirectionBin> Cos2sSpreading(double s, int directions);

/// A phase wrapped to about [-pi, pi], so that cos() sees small arguments even late in a
/// long run: x - 2 pi round(x / 2 pi) rather than std::remainder, which is exact but costs
/// as much as the cosine itself; the product's rounding is ~1e-16 |x|, 1e-10 rad after a day.
inline double WrapPhase(double x_rad) {
  constexpr double kTurn = 2.0 * kPi, kPerTurn = 1.0 / (2.0 * kPi);
  return x_rad - kTurn * std::nearbyint(x_rad * kPerTurn);
}

class WaveField {
 public:
  /// Builds the components (and the scheduled changes) of a sea; `seed` draws the phases.
  /// FrequencyReading applies to the regular sea (Formula 1); spectra use w = 2 pi / T.
  static WaveField FromParams(const SeaParams& params, std::uint64_t seed);
  /// A field of given components (tests).
  /// Deep water unless `depth_m` is given (then the components' wavenumbers must satisfy
  /// w^2 = g k tanh(k h); Wavenumber() gives them).
  static WaveField FromComponents(std::vector<WaveComponent> components, double rho_kgpm3 = 1025.0,
                                  double g_mps2 = 9.81, double ramp_s = 0.0,
                                  std::optional<double> depth_m = std::nullopt);

  double Elevation(double x_m, double y_m, double t_s) const;
  /// Total (hydrostatic + dynamic) pressure at a world point, not clipped, Pa.
  double Pressure(const Vec3& point_m, double t_s) const;
  /// Dynamic part only, Pa.
  double DynamicPressure(const Vec3& point_m, double t_s) const;
  /// Water particle velocity, m/s (held constant above z = 0 like the pressure).
  Vec3 ParticleVelocity(const Vec3& point_m, double t_s) const;

  /// Elevation over (x, y) and the particle velocity and local acceleration du/dt at the
  /// point, in one pass over the components (held constant above z = 0; the ramp's own
  /// rate and the cross-fade's are left out of du/dt: ~a w / ramp_s, small beside a w^2).
  struct Kinematics {
    double elevation_m = 0.0;
    Vec3 velocity_mps = Vec3::Zero();
    Vec3 acceleration_mps2 = Vec3::Zero();
  };
  Kinematics KinematicsAt(const Vec3& point_m, double t_s) const;

  /// Evaluates the total pressure at many points with one time (the hot path of
  /// the pressure integration). `out` is resized to points.size().
  void PressureAt(const std::vector<Vec3>& points_m, double t_s, std::vector<double>& out) const;

  /// Components of the last change started by time t (the new ones during its
  /// cross-fade), without the ramps.
  const std::vector<WaveComponent>& ComponentsAt(double t_s) const;
  /// Mean heading of the last change started by time t, rad from world +x.
  double HeadingAt(double t_s) const;
  /// The start-up ramp (sea.ramp_s) alone.
  double RampFactor(double t_s) const;

  /// One set of components in the field at t with its weight (the start-up ramp times
  /// the cross-fade); the field is the weighted sum of the sets.
  struct WeightedSet {
    const std::vector<WaveComponent>* components = nullptr;
    double heading_rad = 0.0;
    double weight = 0.0;
    int epoch = 0;  // which of the field's sets (EpochComponents), for per-set caches
  };
  /// The sets in the field at t: none while the start-up ramp is 0, two (old first)
  /// during a change's cross-fade, else one. Returns how many of `out` it filled.
  int SetsAt(double t_s, WeightedSet out[2]) const;
  /// Every set the field has, in time order: the first sea and one per scheduled change
  /// (what a consumer precomputes per sea state, e.g. hydro/cummins.h).
  int EpochCount() const { return static_cast<int>(epochs_.size()); }
  const std::vector<WaveComponent>& EpochComponents(int epoch) const { return epochs_[epoch].components; }
  /// Water depth of the waves' dispersion and profiles; unset: deep water.
  const std::optional<double>& depth_m() const { return depth_m_; }
  /// Sum of amplitudes: a bound on |eta| (lets callers skip dry points cheaply).
  double MaxElevationBound() const;
  double water_density_kgpm3() const { return rho_; }
  double gravity_mps2() const { return g_; }

 private:
  // per-component constants of the hot path, kept next to the components; at finite
  // depth q = e^{-2 k h} and the profiles' denominators 1 / (1 + q), 1 / (1 - q)
  struct Cached {
    double kx, ky, k, amp_rho_g, omega, phase;
    bool deep;  // e^{k z} profiles: no depth, or k h >= kDeepWaterKh
    double q, inv_1pq, inv_1mq;
  };
  // the profiles of one component at height z (z <= 0 and >= -h already applied)
  struct Profile {
    double pressure, horizontal, vertical;  // P(z), U(z) / (a w), W(z) / (a w)
  };
  Profile ProfileAt(const Cached& c, double z_m) const;
  // the components in the layout of the pressure sum (pressure_sum.h): one for those on
  // deep-water profiles, one for those on finite-depth ones, and every component for the
  // elevation (the same sum at z = 0 with the profile 1)
  enum class LayoutKind { kDeepPressure, kFiniteDepthPressure, kElevation };
  struct PressureLayout {
    std::vector<double> kx, ky, omega, phase;  // per component, padded
    std::vector<double> amp;                   // rho g a (Pa), or a (m) for the elevation
    std::vector<int> k_index;
    std::vector<double> k, q, inv_1pq;  // per distinct wavenumber, padded
    std::size_t count = 0, k_count = 0;  // padded sizes
    bool finite_depth = false;
  };
  struct Epoch {
    double start_s;
    double heading_rad = 0.0;
    std::vector<WaveComponent> components;
    std::vector<Cached> cached;
    PressureLayout deep_pressure, finite_pressure, elevation;
  };
  // adds the dynamic pressure at n points (x, y, z triples) to out: the one code path of
  // Pressure and PressureAt, so both give identical numbers
  void AddDynamicPressure(const double* xyz, std::size_t n, double t_s, double* out) const;
  // adds one layout's sum, its amplitudes times `weight`
  void AddLayoutSum(const PressureLayout& layout, double weight, const double* xyz, std::size_t n,
                    double t_s, double* out) const;
  void Finish();  // fills the caches and the elevation bound
  static PressureLayout BuildPressureLayout(const std::vector<Cached>& cached,
                                            const std::vector<WaveComponent>& components,
                                            LayoutKind kind);
  const Epoch& EpochAt(double t_s) const;
  double EpochElevation(const Epoch& e, double x_m, double y_m, double t_s) const;  // unweighted
  // the epochs in the field at t and their weights (SetsAt)
  int ActiveEpochs(double t_s, const Epoch* epoch[2], double weight[2]) const;
  template <typename F>
  void ForEachEpoch(double t_s, F&& body) const {
    const Epoch* epoch[2];
    double weight[2];
    const int n = ActiveEpochs(t_s, epoch, weight);
    for (int s = 0; s < n; ++s) body(*epoch[s], weight[s]);
  }
  std::vector<Epoch> epochs_;  // sorted by start, first starts at -inf
  double rho_ = 1025.0;
  double g_ = 9.81;
  double ramp_s_ = 0.0;
  double change_ramp_s_ = 0.0;
  std::optional<double> depth_m_;
  double max_elevation_m_ = 0.0;
};

}  // namespace heavesim
