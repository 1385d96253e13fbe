#include "pendulum/spherical_pendulum.h"

#include <cmath>
#include <stdexcept>

namespace heavesim {

PendulumState PendulumDerivative(const PendulumState& s, const SuspensionInput& in, double g_mps2) {
  const double sa = std::sin(s.alpha_rad), ca = std::cos(s.alpha_rad);
  const double sb = std::sin(s.beta_rad), cb = std::cos(s.beta_rad);
  const Vec3 f = Vec3(0.0, 0.0, -g_mps2) - in.acceleration_mps2;
  const Vec3 e_alpha(ca, 0.0, sa);
  const Vec3 e_beta(-sa * sb, -cb, ca * sb);
  const double rope_term = 2.0 * in.length_rate_mps / in.length_m;
  const double a1 = s.alpha_rate_rad_s, b1 = s.beta_rate_rad_s;

  PendulumState d;
  d.alpha_rad = a1;
  d.beta_rad = b1;
  d.alpha_rate_rad_s = (f.dot(e_alpha) / in.length_m + 2.0 * a1 * b1 * sb) / cb - rope_term * a1;
  d.beta_rate_rad_s = f.dot(e_beta) / in.length_m - a1 * a1 * sb * cb - rope_term * b1;
  return d;
}

namespace {
PendulumState Axpy(const PendulumState& s, const PendulumState& d, double h) {
  return {s.alpha_rad + h * d.alpha_rad, s.beta_rad + h * d.beta_rad,
          s.alpha_rate_rad_s + h * d.alpha_rate_rad_s, s.beta_rate_rad_s + h * d.beta_rate_rad_s};
}
SuspensionInput Lerp(const SuspensionInput& a, const SuspensionInput& b, double w) {
  return {a.acceleration_mps2 + w * (b.acceleration_mps2 - a.acceleration_mps2),
          a.length_m + w * (b.length_m - a.length_m),
          a.length_rate_mps + w * (b.length_rate_mps - a.length_rate_mps)};
}
}  // namespace

PendulumState PendulumRk4Step(const PendulumState& s, const SuspensionInput& start,
                              const SuspensionInput& end, double dt_s, double g_mps2) {
  const SuspensionInput mid = Lerp(start, end, 0.5);
  const PendulumState k1 = PendulumDerivative(s, start, g_mps2);
  const PendulumState k2 = PendulumDerivative(Axpy(s, k1, 0.5 * dt_s), mid, g_mps2);
  const PendulumState k3 = PendulumDerivative(Axpy(s, k2, 0.5 * dt_s), mid, g_mps2);
  const PendulumState k4 = PendulumDerivative(Axpy(s, k3, dt_s), end, g_mps2);
  PendulumState out = s;
  out = Axpy(out, k1, dt_s / 6.0);
  out = Axpy(out, k2, dt_s / 3.0);
  out = Axpy(out, k3, dt_s / 3.0);
  out = Axpy(out, k4, dt_s / 6.0);
  return out;
}

SuspensionTrack::SuspensionTrack(double dt_s, std::vector<Vec3> boom_tip_m, std::vector<double> rope_length_m)
    : dt_(dt_s), boom_tip_(std::move(boom_tip_m)), length_(std::move(rope_length_m)) {
  if (boom_tip_.size() != length_.size() || boom_tip_.size() < 3)
    throw std::invalid_argument("SuspensionTrack: need >= 3 matching samples");
}

SuspensionInput SuspensionTrack::At(int k) const {
  // central differences inside, one-sided at the ends (second order everywhere)
  const int n = samples();
  const int c = std::clamp(k, 1, n - 2);
  SuspensionInput in;
  in.acceleration_mps2 = (boom_tip_[c + 1] - 2.0 * boom_tip_[c] + boom_tip_[c - 1]) / (dt_ * dt_);
  in.length_m = length_[k];
  if (k == 0)
    in.length_rate_mps = (-3.0 * length_[0] + 4.0 * length_[1] - length_[2]) / (2.0 * dt_);
  else if (k == n - 1)
    in.length_rate_mps = (3.0 * length_[n - 1] - 4.0 * length_[n - 2] + length_[n - 3]) / (2.0 * dt_);
  else
    in.length_rate_mps = (length_[k + 1] - length_[k - 1]) / (2.0 * dt_);
  return in;
}

std::vector<PendulumState> IntegrateAlong(const SuspensionTrack& track, const PendulumState& initial,
                                          double g_mps2) {
  std::vector<PendulumState> out;
  out.reserve(track.samples());
  out.push_back(initial);
  SuspensionInput previous = track.At(0);
  for (int k = 1; k < track.samples(); ++k) {
    const SuspensionInput next = track.At(k);
    out.push_back(PendulumRk4Step(out.back(), previous, next, track.dt_s(), g_mps2));
    previous = next;
  }
  return out;
}

double SwingHeave(double length_m, double alpha_rad, double beta_rad) {
  return length_m * std::cos(alpha_rad) * std::cos(beta_rad) - length_m;
}

}  // namespace heavesim
