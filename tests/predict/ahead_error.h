// What the predictor tests share: the error of a predictor kAhead periods ahead on a
// signal with optional Gaussian measurement noise, and the signals.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "common/state_archive.h"
#include "predict/predictor.h"

namespace heavesim {
namespace testing_predict {

constexpr double kT = 0.01;  // control period: 100 Hz
constexpr int kAhead = 20;   // Np, 0.2 s
constexpr double kWarmUp_s = 30.0;

using Signal = std::function<double(double)>;
using Factory = std::function<std::unique_ptr<ReferencePredictor>()>;

// RMS of (prediction kAhead steps ahead - truth) over [warm-up, end); `noise` (standard
// deviation, m) is added to the measurement only, Gaussian from mt19937_64 (bit
// specified) and Box-Muller, so both predictors see the same samples. `hold`: the
// measurement now as the guess instead (the "no model" baseline on the same samples).
inline double RmsAheadError(const Factory& make, const Signal& y, double end_s, double noise, bool hold = false) {
  auto pred = make();
  std::mt19937_64 gen(5);
  std::vector<double> out(kAhead + 1);
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k * kT < end_s; ++k) {
    const double t = k * kT;
    const double u1 = ((gen() >> 11) + 1) * 0x1.0p-53, u2 = (gen() >> 11) * 0x1.0p-53;
    const double w = std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
    pred->Observe(t, y(t) + noise * w);
    pred->Predict(kAhead, out.data());
    if (t < kWarmUp_s) continue;
    const double guess = hold ? y(t) + noise * w : out[kAhead];
    const double e = guess - y((k + kAhead) * kT);
    sum2 += e * e;
    ++n;
  }
  return std::sqrt(sum2 / n);
}

inline double TwoWaves(double t) {
  return 25.0 + 1.0 * std::sin(2 * std::numbers::pi * t / 7.57 + 0.3) + 0.6 * std::sin(2 * std::numbers::pi * t / 5.1 + 1.9);
}

// a JONSWAP sea (Hs 2 m, Tp 8 s, gamma 3.3) as 30 components with random phases, each
// frequency jittered within its bin of 0.5..3 w_p, on a 25 m level
struct Irregular {
  std::vector<double> w, a, phase;
  Irregular() {
    std::mt19937_64 gen(7);
    const double wp = 2 * std::numbers::pi / 8.0, w0 = 0.5 * wp, dw = 2.5 * wp / 30;
    std::vector<double> s(30);
    double m0 = 0.0;
    for (int i = 0; i < 30; ++i) {
      const double wi = w0 + (i + 0.5) * dw, sigma = wi <= wp ? 0.07 : 0.09;
      const double r = std::exp(-(wi - wp) * (wi - wp) / (2 * sigma * sigma * wp * wp));
      s[i] = std::pow(wi, -5) * std::exp(-1.25 * std::pow(wp / wi, 4)) * std::pow(3.3, r);
      m0 += s[i] * dw;
    }
    for (int i = 0; i < 30; ++i) {
      const double u = (gen() >> 11) * 0x1.0p-53, v = (gen() >> 11) * 0x1.0p-53;
      w.push_back(w0 + (i + u) * dw);
      a.push_back(std::sqrt(2 * s[i] / m0 * (2.0 * 2.0 / 16) * dw));  // sum a^2 / 2 = Hs^2 / 16
      phase.push_back(2 * std::numbers::pi * v);
    }
  }
  double operator()(double t) const {
    double y = 25.0;
    for (std::size_t i = 0; i < w.size(); ++i) y += a[i] * std::cos(w[i] * t + phase[i]);
    return y;
  }
};

// oracle: bit equality: two predictors fed the same series (TwoWaves with a little
// deterministic noise, 60 s) agree over `horizon`; a third, loaded at k = 3000 from the
// first one's SaveState, agrees with it from then on. *first and *last: the first
// predictor and its last preview, for checks after the series.
inline void ExpectDeterministicAndRestores(const Factory& make, int horizon,
                                           std::unique_ptr<ReferencePredictor>* first = nullptr,
                                           std::vector<double>* last = nullptr) {
  auto a = make();
  auto b = make();
  const std::size_t n = static_cast<std::size_t>(horizon) + 1;
  std::vector<double> oa(n), ob(n), oc(n);
  std::unique_ptr<ReferencePredictor> c;
  for (int k = 0; k < 6000; ++k) {
    const double y = TwoWaves(k * kT) + 0.01 * std::sin(37.0 * k);
    a->Observe(k * kT, y);
    b->Observe(k * kT, y);
    a->Predict(horizon, oa.data());
    b->Predict(horizon, ob.data());
    ASSERT_EQ(std::memcmp(oa.data(), ob.data(), n * sizeof(double)), 0) << k;
    if (k == 3000) {
      StateWriter w;
      a->SaveState(w);
      c = make();
      StateReader r(w.bytes());
      c->LoadState(r);
      EXPECT_TRUE(r.AtEnd());
    } else if (c) {
      c->Observe(k * kT, y);
    }
    if (c) {
      c->Predict(horizon, oc.data());
      ASSERT_EQ(std::memcmp(oa.data(), oc.data(), n * sizeof(double)), 0) << k;
    }
  }
  if (first) *first = std::move(a);
  if (last) *last = std::move(oa);
}

}  // namespace testing_predict
}  // namespace heavesim
