// Linear waves, deep water or finite depth: regular (paper Formula 1) and irregular
// (spectra.cc), the scheduled changes as cross-faded epochs, and the evaluation of the
// velocity and kinematics (the elevation and pressure sums: wave_field_sums.cc).
#include "sea/wave_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sea/spectra.h"

namespace heavesim {
namespace {

// omega from the period under the chosen reading of the text after Formula (1)
double OmegaFromPeriod(double period_s, FrequencyReading reading) {
  return reading == FrequencyReading::kAngular ? 2.0 * kPi / period_s : 1.0 / period_s;
}

WaveComponent RegularComponent(double amplitude_m, double period_s, FrequencyReading reading,
                               double heading_rad, double g, std::optional<double> depth_m) {
  if (!(period_s > 0.0)) {
    throw std::invalid_argument("sea.period_s: must be > 0, got " + std::to_string(period_s));
  }
  WaveComponent c;
  c.amplitude_m = amplitude_m;
  c.omega_rad_s = OmegaFromPeriod(period_s, reading);
  c.wavenumber_rad_m = Wavenumber(c.omega_rad_s, g, depth_m);  // deep: Formula (1)'s w^2 / g
  c.direction_rad = heading_rad;
  c.phase_rad = 0.0;
  return c;
}

}  // namespace

CharacteristicWave CharacteristicWaveOf(const SeaParams& params) {
  if (params.model != SeaModel::kRegular) return {params.hs_m, params.tp_s};
  const RegularWaveFromWind wind = PaperFormula1(params.wind_speed_mps);
  const double wind_amplitude_m =
      params.formula1_a == Formula1Reading::kHeight ? 0.5 * wind.amplitude_m : wind.amplitude_m;
  return {2.0 * params.amplitude_m.value_or(wind_amplitude_m), params.period_s.value_or(wind.period_s)};
}

RegularWaveFromWind PaperFormula1(double wind_speed_mps) {
  // Formula (1) as printed: amplitude_m holds the paper's `a` itself. The paper calls
  // it the wave height but uses it as an amplitude in Formulas (2) and (3);
  // SeaParams::formula1_a says which reading a run takes (FromParams applies it).
  const double u = wind_speed_mps;
  return {0.015 * u * u + 1.5, -0.0014 * u * u * u + 0.042 * u * u + 5.6};
}

WaveField WaveField::FromParams(const SeaParams& params, std::uint64_t seed) {
  if (!(params.water_density_kgpm3 > 0.0) || !(params.gravity_mps2 > 0.0) ||
      !(params.ramp_s >= 0.0) || !(params.change_ramp_s >= 0.0) ||
      (params.depth_m && !(*params.depth_m > 0.0))) {
    throw std::invalid_argument(
        "sea: water_density_kgpm3, gravity_mps2 and depth_m must be > 0 and "
        "ramp_s, change_ramp_s >= 0");
  }
  WaveField f;
  f.rho_ = params.water_density_kgpm3;
  f.g_ = params.gravity_mps2;
  f.ramp_s_ = params.ramp_s;
  f.change_ramp_s_ = params.change_ramp_s;
  f.depth_m_ = params.depth_m;

  // the first epoch: the sea from t = -inf
  const bool regular = params.model == SeaModel::kRegular;
  const CharacteristicWave wave = CharacteristicWaveOf(params);
  double amplitude_m = 0.5 * wave.height_m;
  double period_s = wave.period_s;
  Epoch first;
  first.start_s = -std::numeric_limits<double>::infinity();
  first.heading_rad = DegToRad(params.heading_deg);
  if (regular) {
    first.components = {
        RegularComponent(amplitude_m, period_s, params.frequency_reading, first.heading_rad, f.g_,
                         f.depth_m_)};
  } else {
    first.components = sea_internal::DiscretiseSpectrum(params, seed, first.heading_rad);
  }
  f.epochs_.push_back(std::move(first));

  // each scheduled change starts a new epoch from a copy of the previous one
  std::vector<SeaChange> changes = params.changes;
  std::stable_sort(changes.begin(), changes.end(),
                   [](const SeaChange& a, const SeaChange& b) { return a.at_s < b.at_s; });
  for (const SeaChange& ch : changes) {
    // one cross-fade at a time: a change must wait for the previous one's to end
    if (f.epochs_.size() > 1 && ch.at_s < f.epochs_.back().start_s + f.change_ramp_s_) {
      throw std::invalid_argument("sea.changes: the change at " + std::to_string(ch.at_s) +
                                  " s starts before the previous one's change_ramp_s has ended");
    }
    Epoch e = f.epochs_.back();
    e.start_s = ch.at_s;
    if (ch.heading_deg) {
      // rotate every component by the change of the mean heading (spreading kept)
      const double new_heading = DegToRad(*ch.heading_deg);
      for (WaveComponent& c : e.components) c.direction_rad += new_heading - e.heading_rad;
      e.heading_rad = new_heading;
    }
    if (ch.amplitude_m || ch.period_s) {
      if (!regular) {
        throw std::invalid_argument(
            "sea.changes: amplitude_m and period_s apply to a regular "
            "sea only (change at " +
            std::to_string(ch.at_s) + " s)");
      }
      if (ch.amplitude_m) amplitude_m = *ch.amplitude_m;
      if (ch.period_s) period_s = *ch.period_s;
      const WaveComponent old = e.components.front();
      WaveComponent c =
          RegularComponent(amplitude_m, period_s, params.frequency_reading, e.heading_rad, f.g_,
                           f.depth_m_);
      // keep the phase at the origin continuous across a change of frequency:
      // -w_new t0 + ph_new = -w_old t0 + ph_old
      c.phase_rad = WrapPhase(old.phase_rad + (c.omega_rad_s - old.omega_rad_s) * ch.at_s);
      e.components = {c};
    }
    f.epochs_.push_back(std::move(e));
  }
  f.Finish();
  return f;
}

WaveField WaveField::FromComponents(std::vector<WaveComponent> components, double rho_kgpm3,
                                    double g_mps2, double ramp_s,
                                    std::optional<double> depth_m) {
  WaveField f;
  f.rho_ = rho_kgpm3;
  f.g_ = g_mps2;
  f.ramp_s_ = ramp_s;
  f.depth_m_ = depth_m;
  Epoch e;
  e.start_s = -std::numeric_limits<double>::infinity();
  e.heading_rad = components.empty() ? 0.0 : components.front().direction_rad;
  e.components = std::move(components);
  f.epochs_.push_back(std::move(e));
  f.Finish();
  return f;
}

void WaveField::Finish() {
  // the bound on |eta| covers every epoch, so callers can use it without a time
  max_elevation_m_ = 0.0;
  for (Epoch& e : epochs_) {
    double sum = 0.0;
    e.cached.clear();
    for (const WaveComponent& c : e.components) {
      sum += std::abs(c.amplitude_m);
      Cached cc{c.wavenumber_rad_m * std::cos(c.direction_rad),
                c.wavenumber_rad_m * std::sin(c.direction_rad),
                c.wavenumber_rad_m,
                rho_ * g_ * c.amplitude_m,
                c.omega_rad_s,
                c.phase_rad,
                true,
                0.0,
                1.0,
                1.0};
      if (depth_m_ && c.wavenumber_rad_m * *depth_m_ < kDeepWaterKh) {
        const double kh = c.wavenumber_rad_m * *depth_m_;
        cc.deep = false;
        cc.q = std::exp(-2.0 * kh);
        cc.inv_1pq = 1.0 / (1.0 + cc.q);
        cc.inv_1mq = -1.0 / std::expm1(-2.0 * kh);  // 1 / (1 - q), accurate in shallow water
      }
      e.cached.push_back(cc);
    }
    e.deep_pressure = BuildPressureLayout(e.cached, e.components, LayoutKind::kDeepPressure);
    e.finite_pressure = BuildPressureLayout(e.cached, e.components, LayoutKind::kFiniteDepthPressure);
    e.elevation = BuildPressureLayout(e.cached, e.components, LayoutKind::kElevation);
    max_elevation_m_ = std::max(max_elevation_m_, sum);
  }
}

const WaveField::Epoch& WaveField::EpochAt(double t_s) const {
  // last epoch that has started; there are only a few, the first starts at -inf
  static const Epoch kStillWater{-std::numeric_limits<double>::infinity(), 0.0, {}, {}, {}, {}, {}};
  if (epochs_.empty()) return kStillWater;  // a default-constructed field
  std::size_t i = epochs_.size() - 1;
  while (i > 0 && epochs_[i].start_s > t_s) --i;
  return epochs_[i];
}

const std::vector<WaveComponent>& WaveField::ComponentsAt(double t_s) const {
  return EpochAt(t_s).components;
}

double WaveField::HeadingAt(double t_s) const { return EpochAt(t_s).heading_rad; }

double WaveField::RampFactor(double t_s) const {
  // raised cosine from 0 at t = 0 to 1 at t = ramp_s; avoids the start-up transient
  if (ramp_s_ <= 0.0 || t_s >= ramp_s_) return 1.0;
  if (t_s <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * t_s / ramp_s_));
}

int WaveField::ActiveEpochs(double t_s, const Epoch* epoch[2], double weight[2]) const {
  const double ramp = RampFactor(t_s);
  if (ramp == 0.0 || epochs_.empty()) return 0;
  std::size_t i = epochs_.size() - 1;
  while (i > 0 && epochs_[i].start_s > t_s) --i;
  const double into = t_s - epochs_[i].start_s;
  if (i > 0 && into < change_ramp_s_) {
    // cross-fade: the same raised cosine as the start-up ramp, from the old set to the new
    const double r = 0.5 * (1.0 - std::cos(kPi * into / change_ramp_s_));
    epoch[0] = &epochs_[i - 1];
    weight[0] = ramp * (1.0 - r);
    epoch[1] = &epochs_[i];
    weight[1] = ramp * r;
    return 2;
  }
  epoch[0] = &epochs_[i];
  weight[0] = ramp;
  return 1;
}

int WaveField::SetsAt(double t_s, WeightedSet out[2]) const {
  const Epoch* epoch[2];
  double weight[2];
  const int n = ActiveEpochs(t_s, epoch, weight);
  for (int s = 0; s < n; ++s)
    out[s] = {&epoch[s]->components, epoch[s]->heading_rad, weight[s],
              static_cast<int>(epoch[s] - epochs_.data())};
  return n;
}

double WaveField::MaxElevationBound() const { return max_elevation_m_; }

WaveField::Profile WaveField::ProfileAt(const Cached& c, double z_m) const {
  // finite depth (dispersion.h): z already held in [-h, 0]
  const double e = std::exp(c.k * z_m);
  const double image = c.q / e;  // the seabed's mirror image of the decaying part
  return {(e + image) * c.inv_1pq, (e + image) * c.inv_1mq, (e - image) * c.inv_1mq};
}

Vec3 WaveField::ParticleVelocity(const Vec3& p, double t_s) const {
  // deep water: u_h = a w e^{kz} cos(th) along the direction, w = a w e^{kz} sin(th);
  // finite depth: the hyperbolic profiles of dispersion.h
  Vec3 v = Vec3::Zero();
  const double zc = depth_m_ ? std::clamp(p.z(), -*depth_m_, 0.0) : 0.0;
  ForEachEpoch(t_s, [&](const Epoch& e, double weight) {
    for (std::size_t i = 0; i < e.components.size(); ++i) {
      const WaveComponent& wc = e.components[i];
      const Cached& c = e.cached[i];
      const double th = c.kx * p.x() + c.ky * p.y() + WrapPhase(c.phase - c.omega * t_s);
      double horizontal, vertical;
      if (c.deep) {
        const double decay = p.z() < 0.0 ? std::exp(c.k * p.z()) : 1.0;
        const double s = weight * wc.amplitude_m * wc.omega_rad_s * decay;
        horizontal = s * std::cos(th);
        vertical = s * std::sin(th);
      } else {
        const Profile pr = ProfileAt(c, zc);
        const double s = weight * wc.amplitude_m * wc.omega_rad_s;
        horizontal = s * pr.horizontal * std::cos(th);
        vertical = s * pr.vertical * std::sin(th);
      }
      v += Vec3(horizontal * std::cos(wc.direction_rad), horizontal * std::sin(wc.direction_rad),
                vertical);
    }
  });
  return v;
}

WaveField::Kinematics WaveField::KinematicsAt(const Vec3& p, double t_s) const {
  // as Elevation and ParticleVelocity; du/dt = a w^2 P(z) (sin th along the direction,
  // -cos th up) with P the horizontal and vertical profiles
  Kinematics out;
  const double zc = depth_m_ ? std::clamp(p.z(), -*depth_m_, 0.0) : 0.0;
  ForEachEpoch(t_s, [&](const Epoch& e, double weight) {
    for (std::size_t i = 0; i < e.components.size(); ++i) {
      const WaveComponent& wc = e.components[i];
      const Cached& c = e.cached[i];
      const double th = c.kx * p.x() + c.ky * p.y() + WrapPhase(c.phase - c.omega * t_s);
      const double cos_th = std::cos(th), sin_th = std::sin(th);
      out.elevation_m += weight * wc.amplitude_m * cos_th;
      const Vec3 along(std::cos(wc.direction_rad), std::sin(wc.direction_rad), 0.0);
      if (c.deep) {
        const double decay = p.z() < 0.0 ? std::exp(c.k * p.z()) : 1.0;
        const double s = weight * wc.amplitude_m * wc.omega_rad_s * decay;
        out.velocity_mps += s * cos_th * along + Vec3(0.0, 0.0, s * sin_th);
        out.acceleration_mps2 += s * wc.omega_rad_s * (sin_th * along - Vec3(0.0, 0.0, cos_th));
      } else {
        const Profile pr = ProfileAt(c, zc);
        const double s = weight * wc.amplitude_m * wc.omega_rad_s;
        const double sh = s * pr.horizontal, sv = s * pr.vertical;
        out.velocity_mps += sh * cos_th * along + Vec3(0.0, 0.0, sv * sin_th);
        out.acceleration_mps2 +=
            wc.omega_rad_s * (sh * sin_th * along - Vec3(0.0, 0.0, sv * cos_th));
      }
    }
  });
  return out;
}

}  // namespace heavesim
