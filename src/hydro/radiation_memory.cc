#include "hydro/radiation_memory.h"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <thread>

namespace heavesim {
namespace {

// int_x^inf sin(u) / u du = pi/2 - Si(x), x >= 0: the power series of Si below 4 (its
// largest term is ~2, so ~1 digit is lost), above it the continued fraction of E1(i x)
// (Abramowitz and Stegun 5.1.22, evaluated by Lentz's method): pi/2 - Si(x) = -Im E1(ix)
double SineIntegralTail(double x) {
  if (x < 4.0) {
    double term = x, sum = x;
    for (int n = 1; n < 40; ++n) {
      term *= -x * x / ((2.0 * n) * (2.0 * n + 1.0));
      const double add = term / (2.0 * n + 1.0);
      sum += add;
      if (std::abs(add) < 1e-17 * std::abs(sum)) break;
    }
    return 0.5 * kPi - sum;
  }
  using C = std::complex<double>;
  C b(1.0, x);
  C c = 1e300, d = 1.0 / b, h = d;
  for (int i = 2; i < 200; ++i) {
    const double a = -double(i - 1) * double(i - 1);
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const C del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  h *= C(std::cos(x), -std::sin(x));  // E1(ix)
  return -h.imag();
}

// The trigonometry of one time lag t, shared by every entry of the matrix: sin and cos of
// w_i t at each frequency, and the tail's integral past the last one (the same for all).
struct LagTrig {
  std::vector<double> sin_wt, cos_wt;
  double tail = 0.0;  // cos x / x - tail_Si(x), x = w_N t (t > 0)
};

LagTrig LagTrigAt(const std::vector<double>& w, double t) {
  LagTrig g;
  g.sin_wt.resize(w.size());
  g.cos_wt.resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    g.sin_wt[i] = std::sin(w[i] * t);
    g.cos_wt[i] = std::cos(w[i] * t);
  }
  if (t != 0.0) {
    const double x = w.back() * t;
    g.tail = g.cos_wt.back() / x - SineIntegralTail(x);
  }
  return g;
}

// (2 / pi) int_0^inf B(w) cos(w t) dw of one entry: B linear through (0, 0), (w_i, b_i),
// then b_N (w_N / w)^2; slope: B's slope on each interval (the same at every t)
double EntryKernel(const std::vector<double>& w, const std::vector<double>& b, const std::vector<double>& slope_of,
                   double t, const LagTrig& g) {
  double sum = 0.0;
  double wa = 0.0, ba = 0.0, sin_a = 0.0, cos_a = 1.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double wb = w[i], bb = b[i];
    const double slope = slope_of[i];
    if (t == 0.0) {
      sum += 0.5 * (ba + bb) * (wb - wa);
    } else {
      // int (ba + s (w - wa)) cos(w t) dw = [B sin(w t) / t + s cos(w t) / t^2]
      sum += (bb * g.sin_wt[i] - ba * sin_a) / t + slope * (g.cos_wt[i] - cos_a) / (t * t);
    }
    wa = wb;
    ba = bb;
    sin_a = g.sin_wt[i];
    cos_a = g.cos_wt[i];
  }
  // the tail: b_N w_N^2 int_{w_N}^inf cos(w t) / w^2 dw = b_N w_N^2 t (cos x / x - tail_Si(x))
  if (t == 0.0) {
    sum += ba * wa;
  } else {
    sum += ba * wa * wa * t * g.tail;
  }
  return 2.0 / kPi * sum;
}

// B(w) of every entry that has one, as a column over the frequencies, with its slope on
// each interval from the one below (the first from B(0) = 0)
struct DampingColumn {
  int row, col;
  std::vector<double> b, slope;
};

std::vector<DampingColumn> DampingColumns(const HydroDatabase& db) {
  std::vector<DampingColumn> out;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      DampingColumn e{r, c, std::vector<double>(db.omega_rad_s.size())};
      bool any = false;
      for (std::size_t i = 0; i < e.b.size(); ++i) {
        e.b[i] = db.radiation_damping[i](r, c);
        any = any || e.b[i] != 0.0;
      }
      if (!any) continue;
      e.slope.resize(e.b.size());
      for (std::size_t i = 0; i < e.b.size(); ++i) {
        const double wa = i == 0 ? 0.0 : db.omega_rad_s[i - 1], ba = i == 0 ? 0.0 : e.b[i - 1];
        e.slope[i] = (e.b[i] - ba) / (db.omega_rad_s[i] - wa);
      }
      out.push_back(std::move(e));
    }
  return out;
}

Mat6 KernelAt(const std::vector<double>& omega, const std::vector<DampingColumn>& columns, double t_s) {
  Mat6 k = Mat6::Zero();
  const LagTrig trig = LagTrigAt(omega, t_s);
  for (const DampingColumn& e : columns) k(e.row, e.col) = EntryKernel(omega, e.b, e.slope, t_s, trig);
  return k;
}

}  // namespace

Mat6 RadiationKernelAt(const HydroDatabase& db, double t_s) {
  return KernelAt(db.omega_rad_s, DampingColumns(db), t_s);
}

RadiationKernel MakeRadiationKernel(const HydroDatabase& db, double dt_s, double window_s) {
  if (!(dt_s > 0.0) || !(window_s >= dt_s))
    throw std::invalid_argument("radiation kernel: need dt > 0 and a window of at least one step");
  RadiationKernel k;
  k.dt_s = dt_s;
  k.samples = static_cast<int>(std::lround(window_s / dt_s)) + 1;
  k.kernel.resize(k.samples);
  const std::vector<DampingColumn> columns = DampingColumns(db);
  // the lags shared out over two threads (each lag on its own, so the split changes no
  // value): a run compiles its model before anything else can use the second core
  constexpr int kThreads = 2;
  std::vector<std::thread> workers;
  for (int w = 0; w < kThreads; ++w)
    workers.emplace_back([&, w] {
      for (int j = w; j < k.samples; j += kThreads) k.kernel[j] = KernelAt(db.omega_rad_s, columns, j * dt_s);
    });
  for (std::thread& t : workers) t.join();
  for (const DampingColumn& column : columns) {
    RadiationKernel::Entry e;
    e.row = column.row;
    e.col = column.col;
    e.weighted.resize(k.samples);
    for (int j = 0; j < k.samples; ++j) {
      const double weight = (j == 0 || j == k.samples - 1) ? 0.5 : 1.0;
      e.weighted(j) = dt_s * weight * k.kernel[j](e.row, e.col);
    }
    k.entries.push_back(std::move(e));
  }
  return k;
}

Mat6 RadiationKernel::Weighted(int j) const {
  Mat6 w = Mat6::Zero();
  for (const Entry& e : entries) w(e.row, e.col) = e.weighted(j);
  return w;
}

Mat6 RealisedDampingAt(const RadiationKernel& k, double omega_rad_s) {
  Mat6 b = Mat6::Zero();
  for (int j = 0; j < k.samples; ++j) b += std::cos(omega_rad_s * j * k.dt_s) * k.Weighted(j);
  return b;
}

Mat6 RealisedAddedMassAt(const RadiationKernel& k, const Mat6& added_mass_infinite, double omega_rad_s) {
  Mat6 s = Mat6::Zero();
  for (int j = 0; j < k.samples; ++j) s += std::sin(omega_rad_s * j * k.dt_s) * k.Weighted(j);
  return added_mass_infinite - s / omega_rad_s;
}

RadiationFitError FitErrorOf(const HydroDatabase& db, const RadiationKernel& k) {
  // the diagonals of RealisedDampingAt and RealisedAddedMassAt, summed in their order (the
  // same values), without the full matrices
  std::vector<const RadiationKernel::Entry*> diagonal;
  for (const RadiationKernel::Entry& e : k.entries)
    if (e.row == e.col) diagonal.push_back(&e);
  RadiationFitError e;
  Vec6 b_scale = Vec6::Zero(), a_scale = Vec6::Zero(), b_err = Vec6::Zero(), a_err = Vec6::Zero();
  for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i) {
    const double w = db.omega_rad_s[i];
    Vec6 b = Vec6::Zero(), s = Vec6::Zero();
    for (int j = 0; j < k.samples; ++j) {
      const double c = std::cos(w * j * k.dt_s), sn = std::sin(w * j * k.dt_s);
      for (const RadiationKernel::Entry* entry : diagonal) {
        b(entry->row) += c * entry->weighted(j);
        s(entry->row) += sn * entry->weighted(j);
      }
    }
    for (int d = 0; d < 6; ++d) {
      const double a = db.added_mass_infinite(d, d) - s(d) / w;
      b_scale(d) = std::max(b_scale(d), std::abs(db.radiation_damping[i](d, d)));
      a_scale(d) = std::max(a_scale(d), std::abs(db.added_mass[i](d, d) - db.added_mass_infinite(d, d)));
      b_err(d) = std::max(b_err(d), std::abs(b(d) - db.radiation_damping[i](d, d)));
      a_err(d) = std::max(a_err(d), std::abs(a - db.added_mass[i](d, d)));
    }
  }
  for (int d = 0; d < 6; ++d) {
    e.damping(d) = b_scale(d) > 0.0 ? b_err(d) / b_scale(d) : 0.0;
    e.added_mass(d) = a_scale(d) > 0.0 ? a_err(d) / a_scale(d) : 0.0;
  }
  e.damping_max = e.damping.maxCoeff();
  e.added_mass_max = e.added_mass.maxCoeff();
  return e;
}

RadiationMemory::RadiationMemory(const RadiationKernel& kernel)
    : kernel_(kernel), history_(12 * static_cast<std::size_t>(kernel.samples), 0.0), head_(0) {}

Vec6 RadiationMemory::Push(const Vec6& velocity) {
  const int n = kernel_.samples;
  head_ = head_ == 0 ? n - 1 : head_ - 1;
  for (int d = 0; d < 6; ++d) {
    double* h = history_.data() + 2 * static_cast<std::size_t>(n) * d;
    h[head_] = velocity(d);
    h[head_ + n] = velocity(d);
  }
  Vec6 mu = Vec6::Zero();
  for (const RadiationKernel::Entry& e : kernel_.entries) {
    const Eigen::Map<const Eigen::VectorXd> window(history_.data() + 2 * static_cast<std::size_t>(n) * e.col + head_, n);
    mu(e.row) += e.weighted.dot(window);
  }
  return mu;
}

void RadiationMemory::SaveState(StateWriter& out) const {
  out.Put<std::int32_t>(head_);
  out.PutVector(history_);
}

void RadiationMemory::LoadState(StateReader& in) {
  const auto head = in.Get<std::int32_t>();
  std::vector<double> history;
  in.GetVector(history);
  if (history.size() != history_.size() || head < 0 || head >= kernel_.samples)
    throw StateError("radiation memory: the checkpoint's window is not this scenario's");
  // the window's velocities go into the next step's convolution, and from there into the hull
  for (const double v : history)
    if (!std::isfinite(v)) throw StateError("radiation memory: a velocity of the checkpoint's window is not finite");
  head_ = head;
  history_ = std::move(history);
}

}  // namespace heavesim
