// The MRU's filter and sampling (sensors/mru.h has the equations).
// The high-pass is designed here by hand (Butterworth poles, bilinear transform per
// section) because what the MRU needs is HP_n(s) / s^r as one filter: Debian's DSP
// libraries (e.g. iir1) design the plain high-pass, and a high-pass behind two
// integrators keeps integrator states that grow as b t^2 with the accelerometer's bias.
// Sections of first and second order keep the poles near z = 1 (w_c dt ~ 3e-3)
// well conditioned, which one high-order polynomial is not.
#include "sensors/mru.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace heavesim {
namespace {

constexpr double kInstantTolerance = 1e-6;  // as sensors.cc: a sample instant to rounding

[[noreturn]] void Fail(const std::string& what, double got) {
  std::ostringstream os;
  os.precision(17);
  os << "Mru: " << what << ", got " << got;
  throw std::invalid_argument(os.str());
}

double Corner(double corner_period_s) { return 2.0 * std::numbers::pi / corner_period_s; }

}  // namespace

std::complex<double> MruTransfer(int order, double corner_period_s, double w_rad_s) {
  // HP_n(jw) = (jw)^n / prod_k (jw - w_c p_k), p_k the Butterworth poles
  const double wc = Corner(corner_period_s);
  const std::complex<double> s(0.0, w_rad_s);
  std::complex<double> h = 1.0;
  for (int k = 1; k <= order; ++k) {
    const std::complex<double> p = std::polar(1.0, std::numbers::pi * (2.0 * k + order - 1.0) / (2.0 * order));
    h *= s / (s - wc * p);
  }
  return h;
}

IntegratingHighPass::IntegratingHighPass(int order, double corner_period_s, int integrations, double dt_s) {
  if (order < 1 || order > 8) Fail("filter order must be 1 to 8", order);
  if (integrations < 0 || integrations > order) Fail("integrations must be 0 to the order", integrations);
  if (!(corner_period_s > 0.0) || !std::isfinite(corner_period_s)) Fail("corner period must be > 0", corner_period_s);
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) Fail("sample period must be > 0", dt_s);
  const double wc = Corner(corner_period_s);
  const double K = 2.0 / dt_s;  // s = K (1 - z^-1) / (1 + z^-1)
  // the s-powers of the numerator, s^(n - r), spread over the sections, each taking
  // at most its own degree
  int zeros_left = order - integrations;
  // pole pairs p_k, conj: s^2 + 2 sin(theta_k) w_c s + w_c^2; an odd order adds s + w_c
  for (int k = 1; k <= order / 2; ++k) {
    const double theta = std::numbers::pi * (2.0 * k - 1.0) / (2.0 * order);
    const double d1 = 2.0 * std::sin(theta) * wc, d0 = wc * wc;
    const int m = std::min(zeros_left, 2);
    zeros_left -= m;
    // numerator s^m, times (1 + z^-1)^2 after the substitution
    double num[3];
    if (m == 0) num[0] = 1, num[1] = 2, num[2] = 1;
    if (m == 1) num[0] = K, num[1] = 0, num[2] = -K;
    if (m == 2) num[0] = K * K, num[1] = -2 * K * K, num[2] = K * K;
    const double den[3] = {K * K + d1 * K + d0, 2.0 * d0 - 2.0 * K * K, K * K - d1 * K + d0};
    Section sec;
    for (int i = 0; i < 3; ++i) sec.b[i] = num[i] / den[0], sec.a[i] = den[i] / den[0];
    sections_.push_back(sec);
  }
  if (order % 2 == 1) {
    const int m = std::min(zeros_left, 1);
    zeros_left -= m;
    Section sec;
    const double den0 = K + wc, den1 = wc - K;
    sec.b[0] = (m == 1 ? K : 1.0) / den0;
    sec.b[1] = (m == 1 ? -K : 1.0) / den0;
    sec.a[1] = den1 / den0;
    sections_.push_back(sec);
  }
}

double IntegratingHighPass::Step(double x) {
  for (Section& s : sections_) {
    const double y = s.b[0] * x + s.z[0];
    s.z[0] = s.b[1] * x - s.a[1] * y + s.z[1];
    s.z[1] = s.b[2] * x - s.a[2] * y;
    x = y;
  }
  return x;
}

void IntegratingHighPass::SaveState(StateWriter& out) const {
  for (const Section& s : sections_) out.Put(s.z[0]), out.Put(s.z[1]);
}

void IntegratingHighPass::LoadState(StateReader& in) {
  for (Section& s : sections_) {
    in.Get(s.z[0]);
    in.Get(s.z[1]);
    if (!std::isfinite(s.z[0]) || !std::isfinite(s.z[1])) throw StateError("checkpoint state: an MRU filter state is not finite");
  }
}

Mru::Mru(const MruParams& p, std::uint64_t accelerometer_key, std::uint64_t gyro_key, std::uint64_t gnss_key)
    : params_(p),
      accelerometer_rng_(SplitMixStream::FromKey(accelerometer_key)),
      gyro_rng_(SplitMixStream::FromKey(gyro_key)),
      gnss_rng_(SplitMixStream::FromKey(gnss_key)),
      heave_(p.filter_order, p.filter_corner_period_s, 2, 1.0 / p.rate_hz),
      roll_(p.filter_order, p.filter_corner_period_s, 1, 1.0 / p.rate_hz),
      pitch_(p.filter_order, p.filter_corner_period_s, 1, 1.0 / p.rate_hz),
      gnss_high_pass_(p.filter_order, p.filter_corner_period_s, 0, 1.0 / p.rate_hz) {
  if (!(p.gnss_rate_hz > 0.0) || !std::isfinite(p.gnss_rate_hz)) Fail("gnss_rate_Hz must be finite and > 0", p.gnss_rate_hz);
  if (!(p.gnss_noise_sigma_m >= 0.0) || !std::isfinite(p.gnss_noise_sigma_m))
    Fail("gnss_noise_sigma_m must be finite and >= 0", p.gnss_noise_sigma_m);
  if (p.filter_order < 2) Fail("filter_order must be >= 2 (heave is integrated twice)", p.filter_order);
  for (const auto& [name, v] : {std::pair{"accelerometer_noise_sigma_mps2", p.accelerometer_noise_sigma_mps2},
                                std::pair{"gyro_noise_sigma_rad_s", p.gyro_noise_sigma_rad_s},
                                std::pair{"latency_s", p.latency_s}})
    if (!(v >= 0.0) || !std::isfinite(v)) Fail(std::string(name) + " must be finite and >= 0", v);
  for (const auto& [name, v] : {std::pair{"accelerometer_bias_mps2", p.accelerometer_bias_mps2},
                                std::pair{"gyro_bias_rad_s", p.gyro_bias_rad_s}})
    if (!std::isfinite(v)) Fail(std::string(name) + " must be finite", v);
}

MruReading Mru::Measure(double t_s, const MruMotion& motion) {
  // each sample is the mean of what was fed since the last one (an integrating
  // converter's anti-aliasing): a point sample of the engine's step-to-step
  // acceleration would alias its fast content into the double integral
  // the GNSS height at its own rate, held between its samples (one draw per sample)
  if (params_.heave_output == MruHeaveOutput::kGnssAided && t_s >= next_gnss_s_ - kInstantTolerance / params_.gnss_rate_hz) {
    next_gnss_s_ = (std::floor(t_s * params_.gnss_rate_hz + kInstantTolerance) + 1.0) / params_.gnss_rate_hz;
    gnss_height_m_ = motion.vertical_position_m + params_.gnss_noise_sigma_m * gnss_rng_.Gaussian();
  }
  sum_[0] += motion.vertical_acceleration_mps2;
  sum_[1] += motion.roll_rate_rad_s;
  sum_[2] += motion.pitch_rate_rad_s;
  ++summed_;
  const double rate = params_.rate_hz;
  if (t_s < next_sample_s_ - kInstantTolerance / rate) return reading_;
  next_sample_s_ = (std::floor(t_s * rate + kInstantTolerance) + 1.0) / rate;
  const double n = double(summed_);
  // one draw per sensor axis and sample, in a fixed order
  const double a = sum_[0] / n + params_.accelerometer_bias_mps2 +
                   params_.accelerometer_noise_sigma_mps2 * accelerometer_rng_.Gaussian();
  const double p = sum_[1] / n + params_.gyro_bias_rad_s + params_.gyro_noise_sigma_rad_s * gyro_rng_.Gaussian();
  const double q = sum_[2] / n + params_.gyro_bias_rad_s + params_.gyro_noise_sigma_rad_s * gyro_rng_.Gaussian();
  sum_[0] = sum_[1] = sum_[2] = 0.0;
  summed_ = 0;
  reading_ = {heave_.Step(a), roll_.Step(p), pitch_.Step(q)};
  // the complementary part: (1 - HP_n) z_g = z_g - HP_n z_g
  if (params_.heave_output == MruHeaveOutput::kGnssAided)
    reading_.heave_m += gnss_height_m_ - gnss_high_pass_.Step(gnss_height_m_);
  return reading_;
}

void Mru::SaveState(StateWriter& out) const {
  out.Put(accelerometer_rng_);
  out.Put(gyro_rng_);
  out.Put(gnss_rng_);
  heave_.SaveState(out);
  roll_.SaveState(out);
  pitch_.SaveState(out);
  gnss_high_pass_.SaveState(out);
  out.Put(next_gnss_s_);
  out.Put(gnss_height_m_);
  out.Put(next_sample_s_);
  for (const double v : sum_) out.Put(v);
  out.Put(summed_);
  out.Put(reading_.heave_m);
  out.Put(reading_.roll_rad);
  out.Put(reading_.pitch_rad);
}

void Mru::LoadState(StateReader& in) {
  in.Get(accelerometer_rng_);
  in.Get(gyro_rng_);
  in.Get(gnss_rng_);
  heave_.LoadState(in);
  roll_.LoadState(in);
  pitch_.LoadState(in);
  gnss_high_pass_.LoadState(in);
  in.Get(next_gnss_s_);
  in.Get(gnss_height_m_);
  if (!std::isfinite(next_gnss_s_) || !std::isfinite(gnss_height_m_))
    throw StateError("checkpoint state: the MRU's GNSS sample is not finite");
  in.Get(next_sample_s_);
  for (double& v : sum_) {
    in.Get(v);
    if (!std::isfinite(v)) throw StateError("checkpoint state: an MRU sample sum is not finite");
  }
  summed_ = in.GetIndex<long>(0, 1L << 40, "the MRU's summed inputs");
  in.Get(reading_.heave_m);
  in.Get(reading_.roll_rad);
  in.Get(reading_.pitch_rad);
  if (!std::isfinite(next_sample_s_) || !std::isfinite(reading_.heave_m) || !std::isfinite(reading_.roll_rad) ||
      !std::isfinite(reading_.pitch_rad))
    throw StateError("checkpoint state: the MRU's reading or sample time is not finite");
}

}  // namespace heavesim
