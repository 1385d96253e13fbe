#include "hydro/hydro_database.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace heavesim {
namespace {

// index i and weight w such that x ~ (1 - w) xs[i] + w xs[i + 1], clamped to the ends
struct Bracket {
  std::size_t i = 0;
  double w = 0.0;
};
Bracket BracketOf(const std::vector<double>& xs, double x) {
  if (xs.size() < 2 || x <= xs.front()) return {0, 0.0};
  if (x >= xs.back()) return {xs.size() - 2, 1.0};
  const auto hi = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(hi - xs.begin()) - 1;
  return {i, (x - xs[i]) / (xs[i + 1] - xs[i])};
}

template <class T>
T Lerp(const std::vector<T>& ys, const Bracket& b) {
  if (ys.size() == 1) return ys[0];
  return (1.0 - b.w) * ys[b.i] + b.w * ys[b.i + 1];
}

bool Ascending(const std::vector<double>& xs) {
  for (std::size_t i = 1; i < xs.size(); ++i)
    if (!(xs[i] > xs[i - 1])) return false;
  return true;
}

Eigen::Matrix3d Skew(const Vec3& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

void Fail(const HydroDatabase& db, const std::string& what) {
  throw std::invalid_argument("hydrodynamic database" + (db.source.empty() ? "" : " " + db.source) + ": " +
                              what);
}

}  // namespace

void ValidateHydroDatabase(const HydroDatabase& db) {
  const std::size_t nw = db.omega_rad_s.size();
  if (nw == 0) Fail(db, "no frequencies");
  if (!Ascending(db.omega_rad_s) || !(db.omega_rad_s.front() > 0.0))
    Fail(db, "frequencies must be > 0 and strictly ascending");
  if (db.added_mass.size() != nw || db.radiation_damping.size() != nw)
    Fail(db, "A(w) and B(w) need one matrix per frequency (" + std::to_string(nw) + ")");
  for (std::size_t i = 0; i < nw; ++i)
    if (!db.added_mass[i].allFinite() || !db.radiation_damping[i].allFinite())
      Fail(db, "A or B not finite at w = " + std::to_string(db.omega_rad_s[i]) + " rad/s");
  if (!db.added_mass_infinite.allFinite()) Fail(db, "A(inf) not finite");
  if (!Ascending(db.heading_rad)) Fail(db, "headings must be strictly ascending");
  const auto check_table = [&](const std::vector<std::vector<Vec6c>>& t, const char* name) {
    if (t.size() != db.heading_rad.size())
      Fail(db, std::string(name) + ": one row per heading (" + std::to_string(db.heading_rad.size()) + ")");
    for (const auto& row : t) {
      if (row.size() != nw) Fail(db, std::string(name) + ": one value per frequency in every row");
      for (const Vec6c& x : row)
        if (!x.real().allFinite() || !x.imag().allFinite()) Fail(db, std::string(name) + ": not finite");
    }
  };
  if (db.heading_rad.empty()) Fail(db, "no wave headings");
  check_table(db.excitation, "excitation");
  if (!db.froude_krylov.empty()) check_table(db.froude_krylov, "Froude-Krylov excitation");
}

DampingPassivity DampingPassivityOf(const HydroDatabase& db) {
  DampingPassivity p;
  p.relative = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i) {
    const Mat6 b = 0.5 * (db.radiation_damping[i] + db.radiation_damping[i].transpose());
    // the DOFs' units differ (N s/m against N m s): eigenvalues of the matrix scaled by its
    // diagonal, so that roll's size does not hide sway's
    Vec6 scale;
    for (int k = 0; k < 6; ++k) scale(k) = b(k, k) != 0.0 ? 1.0 / std::sqrt(std::abs(b(k, k))) : 1.0;
    const Mat6 scaled = scale.asDiagonal() * b * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(scaled, Eigen::EigenvaluesOnly);
    const double lo = eig.eigenvalues()(0), hi = eig.eigenvalues()(5);
    if (!(hi > 0.0)) continue;
    const double relative = lo / hi;
    if (relative < -kPassivityTolerance) ++p.indefinite_frequencies;
    if (relative < p.relative) {
      p.relative = relative;
      p.omega_rad_s = db.omega_rad_s[i];
      // the same direction's value in the database's units
      const Eigen::SelfAdjointEigenSolver<Mat6> full(scaled);
      const Vec6 v = scale.asDiagonal() * full.eigenvectors().col(0);
      p.worst_eigenvalue = v.dot(b * v) / v.squaredNorm();
    }
  }
  if (!std::isfinite(p.relative)) p.relative = 0.0;
  return p;
}

std::string DampingPassivityWarning(const HydroDatabase& db, const DampingPassivity& p) {
  if (p.passive()) return {};
  char text[320];
  std::snprintf(text, sizeof text,
                "hydrodynamic database%s%s: B(w) is not positive semi-definite at %d of %zu frequencies "
                "(the hull would gain energy from its own radiated waves); worst at %.4g rad/s: "
                "eigenvalue %.4g (the Rayleigh quotient of its direction, SI units) and %.3g of the largest "
                "of B scaled by its diagonal",
                db.source.empty() ? "" : " ", db.source.c_str(), p.indefinite_frequencies, db.omega_rad_s.size(),
                p.omega_rad_s, p.worst_eigenvalue, p.relative);
  return text;
}

Mat6 AddedMassAt(const HydroDatabase& db, double omega_rad_s) {
  const double last = db.omega_rad_s.back();
  if (omega_rad_s > last) {
    const double r = last / omega_rad_s;
    return db.added_mass_infinite + (db.added_mass.back() - db.added_mass_infinite) * (r * r);
  }
  return Lerp(db.added_mass, BracketOf(db.omega_rad_s, omega_rad_s));
}

Mat6 RadiationDampingAt(const HydroDatabase& db, double omega_rad_s) {
  const double last = db.omega_rad_s.back();
  if (omega_rad_s > last) {
    const double r = last / omega_rad_s;
    return db.radiation_damping.back() * (r * r);
  }
  return Lerp(db.radiation_damping, BracketOf(db.omega_rad_s, omega_rad_s));
}

Vec6c ExcitationAt(const HydroDatabase& db, double omega_rad_s, double heading_rad, bool froude_krylov_only) {
  const auto& table = froude_krylov_only ? db.froude_krylov : db.excitation;
  if (table.empty()) throw std::logic_error("hydrodynamic database: no Froude-Krylov part stored");
  double h = std::remainder(heading_rad, 2.0 * kPi);  // (-pi, pi]
  bool mirrored = false;
  const bool one_side = db.heading_rad.front() >= -1e-12 && db.heading_rad.back() <= kPi + 1e-12;
  if (one_side && h < 0.0) {
    h = -h;
    mirrored = true;
  }
  const Bracket bh = BracketOf(db.heading_rad, h);
  const Bracket bw = BracketOf(db.omega_rad_s, omega_rad_s);
  Vec6c x = Lerp(table.size() == 1 ? table[0] : table[bh.i], bw);
  if (table.size() > 1) x = (1.0 - bh.w) * x + bh.w * Lerp(table[bh.i + 1], bw);
  if (mirrored) {
    x(1) = -x(1);
    x(3) = -x(3);
    x(5) = -x(5);
  }
  return x;
}

HydroDatabase MovedTo(const HydroDatabase& db, const Vec3& new_reference_point_m) {
  // twist at the old point: v_old = v_new + w x (P_old - P_new) = v_new - [r]x w
  const Vec3 r = db.reference_point_m - new_reference_point_m;
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(0, 3) = -Skew(r);
  HydroDatabase out = db;
  out.reference_point_m = new_reference_point_m;
  for (Mat6& a : out.added_mass) a = t.transpose() * a * t;
  for (Mat6& b : out.radiation_damping) b = t.transpose() * b * t;
  out.added_mass_infinite = t.transpose() * db.added_mass_infinite * t;
  // the elevation at the old point lags the new point's by k (r . direction) in phase
  const Eigen::Matrix<std::complex<double>, 6, 6> tc = t.transpose().cast<std::complex<double>>();
  const auto move_table = [&](std::vector<std::vector<Vec6c>>& table) {
    for (std::size_t h = 0; h < table.size(); ++h) {
      const double dir_x = std::cos(db.heading_rad[h]);
      const double dir_y = std::sin(db.heading_rad[h]);
      for (std::size_t i = 0; i < table[h].size(); ++i) {
        const double w = db.omega_rad_s[i];
        const double k = w * w / db.gravity_mps2;
        const std::complex<double> shift = std::polar(1.0, -k * (r.x() * dir_x + r.y() * dir_y));
        const Vec6c moved = tc * table[h][i];
        table[h][i] = moved * shift;
      }
    }
  };
  move_table(out.excitation);
  move_table(out.froude_krylov);
  return out;
}

}  // namespace heavesim
