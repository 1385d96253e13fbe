// WaveField's sums over the components for the elevation and the pressure: the layouts of
// the vector sum (pressure_sum.h) built once per sea state, and the calls into it.
#include <algorithm>
#include <vector>

#include "sea/pressure_sum.h"
#include "sea/wave_field.h"

namespace heavesim {

WaveField::PressureLayout WaveField::BuildPressureLayout(const std::vector<Cached>& cached,
                                                        const std::vector<WaveComponent>& components,
                                                        LayoutKind kind) {
  PressureLayout l;
  l.finite_depth = kind == LayoutKind::kFiniteDepthPressure;
  for (std::size_t i = 0; i < cached.size(); ++i) {
    const Cached& c = cached[i];
    if (kind != LayoutKind::kElevation && c.deep == l.finite_depth) continue;
    // components of one frequency share their wavenumber exactly (spectra.cc), and with
    // it the vertical profile; the elevation is the pressure sum with the profile 1 (one
    // wavenumber 0) and the amplitude in m
    const double k = kind == LayoutKind::kElevation ? 0.0 : c.k;
    const auto found = std::find(l.k.begin(), l.k.end(), k);
    l.k_index.push_back(static_cast<int>(found - l.k.begin()));
    if (found == l.k.end()) {
      l.k.push_back(k);
      l.q.push_back(kind == LayoutKind::kElevation ? 0.0 : c.q);
      l.inv_1pq.push_back(kind == LayoutKind::kElevation ? 1.0 : c.inv_1pq);
    }
    l.kx.push_back(c.kx);
    l.ky.push_back(c.ky);
    l.amp.push_back(kind == LayoutKind::kElevation ? components[i].amplitude_m : c.amp_rho_g);
    l.omega.push_back(c.omega);
    l.phase.push_back(c.phase);
  }
  if (l.kx.empty()) return l;
  // inert padding: amplitude 0 on wavenumber 0 (profile 1)
  const auto padded = [](std::size_t m) {
    return (m + sea_internal::kPressureSumPad - 1) / sea_internal::kPressureSumPad *
           sea_internal::kPressureSumPad;
  };
  l.count = padded(l.kx.size());
  l.k_count = padded(l.k.size());
  for (auto* v : {&l.kx, &l.ky, &l.amp, &l.omega, &l.phase}) v->resize(l.count, 0.0);
  l.k_index.resize(l.count, 0);
  l.k.resize(l.k_count, 0.0);
  l.q.resize(l.k_count, 0.0);
  l.inv_1pq.resize(l.k_count, 1.0);
  return l;
}

double WaveField::EpochElevation(const Epoch& e, double x_m, double y_m, double t_s) const {
  // the pressure sum's kernel at z = 0 with the profile 1 and the amplitudes in m
  const double xyz[3] = {x_m, y_m, 0.0};
  double sum = 0.0;
  AddLayoutSum(e.elevation, 1.0, xyz, 1, t_s, &sum);
  return sum;
}

double WaveField::Elevation(double x_m, double y_m, double t_s) const {
  // before the start: 0 times the sum, so the zero's sign is as it always was (a -0
  // prints as "-0" in the output rows)
  if (RampFactor(t_s) == 0.0) return 0.0 * EpochElevation(EpochAt(t_s), x_m, y_m, t_s);
  double eta = 0.0;
  ForEachEpoch(t_s, [&](const Epoch& e, double weight) {
    eta += weight * EpochElevation(e, x_m, y_m, t_s);
  });
  return eta;
}

double WaveField::DynamicPressure(const Vec3& point_m, double t_s) const {
  return Pressure(point_m, t_s) + rho_ * g_ * point_m.z();
}

double WaveField::Pressure(const Vec3& p, double t_s) const {
  double out = -rho_ * g_ * p.z();
  AddDynamicPressure(p.data(), 1, t_s, &out);
  return out;
}

void WaveField::PressureAt(const std::vector<Vec3>& points_m, double t_s,
                           std::vector<double>& out) const {
  // hydrostatic part first; resize allocates only when the point count grows
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are read as x, y, z triples");
  const std::size_t n = points_m.size();
  out.resize(n);
  const double rho_g = rho_ * g_;
  for (std::size_t j = 0; j < n; ++j) out[j] = -rho_g * points_m[j].z();
  if (n > 0) AddDynamicPressure(points_m.front().data(), n, t_s, out.data());
}

void WaveField::AddDynamicPressure(const double* xyz, std::size_t n, double t_s, double* out) const {
  ForEachEpoch(t_s, [&](const Epoch& e, double weight) {
    AddLayoutSum(e.deep_pressure, weight, xyz, n, t_s, out);
    AddLayoutSum(e.finite_pressure, weight, xyz, n, t_s, out);
  });
}

void WaveField::AddLayoutSum(const PressureLayout& l, double weight, const double* xyz, std::size_t n,
                             double t_s, double* out) const {
  // the time phases and weighted amplitudes once per call, then the sum over components
  // per point (pressure_sum.h); per-thread scratch, since a field is shared by the runs of
  // a process (the passive pre-run on its own thread)
  if (l.count == 0) return;
  thread_local std::vector<double> amp, phase, profile;
  amp.resize(l.count);
  phase.resize(l.count);
  profile.resize(l.k_count);
  for (std::size_t c = 0; c < l.count; ++c) {
    amp[c] = weight * l.amp[c];
    phase[c] = WrapPhase(l.phase[c] - l.omega[c] * t_s);
  }
  sea_internal::PressureTerms terms;
  terms.kx = l.kx.data();
  terms.ky = l.ky.data();
  terms.amp = amp.data();
  terms.phase = phase.data();
  terms.k_index = l.k_index.data();
  terms.count = l.count;
  terms.k = l.k.data();
  terms.q = l.q.data();
  terms.inv_1pq = l.inv_1pq.data();
  terms.k_count = l.k_count;
  terms.finite_depth = l.finite_depth;
  terms.depth_m = depth_m_.value_or(0.0);
  terms.profile_scratch = profile.data();
  sea_internal::AddPressureSum(terms, xyz, n, out);
}

}  // namespace heavesim
