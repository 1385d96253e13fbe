// The WAMIT reader: the numeric output files .1 (PER I J Abar [Bbar]) and .3, .3fk
// (PER BETA I Mod Pha Re Im), non-dimensional as WAMIT writes them (its manual,
// chapter 4 and 5: A = Abar rho L^k, B = Bbar rho w L^k, X = Xbar rho g A L^m), e^{+iwt}.
// Only non-zero coefficients are listed; a missing one is zero.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hydro/bem_import.h"
#include "hydro/bem_import_common.h"

namespace heavesim {
namespace {

using bem::Fail;

bool ParseNumber(const std::string& token, double& out) {
  const char* begin = token.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end != begin && *end == '\0' && std::isfinite(out);
}

// the numeric rows of a file as numbers, with their line numbers; a header (NUMHDR = 1)
// may come before the first row, anything else that is not a number is an error
struct Row {
  int line = 0;
  std::vector<double> v;
};
std::vector<Row> NumericRows(const std::string& path, std::size_t min_columns) {
  if (!std::filesystem::is_regular_file(path)) Fail(path, "cannot open: no such file");
  std::ifstream in(path);
  if (!in) Fail(path, "cannot open");
  std::vector<Row> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream tokens(text);
    std::string token;
    Row row{line, {}};
    bool numeric = true;
    while (tokens >> token) {
      double x = 0.0;
      if (!ParseNumber(token, x)) {
        numeric = false;
        break;
      }
      row.v.push_back(x);
    }
    if (row.v.empty() && numeric) continue;  // blank
    if (!numeric) {
      if (rows.empty() && row.v.empty()) continue;  // header line
      Fail(path, "line " + std::to_string(line) + ": not a row of numbers: '" + text + "'");
    }
    if (row.v.size() < min_columns)
      Fail(path, "line " + std::to_string(line) + ": " + std::to_string(row.v.size()) + " columns, expected " +
                     std::to_string(min_columns) + " or more");
    rows.push_back(std::move(row));
  }
  if (rows.empty()) Fail(path, "no rows of coefficients");
  return rows;
}

// IPEROUT from the run's configuration file, 1 (periods) without one
int FirstColumnKind(const std::string& cfg_path) {
  std::ifstream in(cfg_path);
  std::string text;
  while (std::getline(in, text)) {
    std::string upper;
    for (char c : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::size_t at = upper.find("IPEROUT");
    if (at == std::string::npos) continue;
    std::size_t i = at + 7;
    while (i < upper.size() && (upper[i] == ' ' || upper[i] == '=')) ++i;
    const int kind = std::atoi(upper.c_str() + i);
    if (kind < 1 || kind > 4) Fail(cfg_path, "IPEROUT must be 1, 2, 3 or 4, got '" + text + "'");
    return kind;
  }
  return 1;
}

struct Reading {
  std::string path;
  int first_column_kind = 1;
  double g = 9.81, length_m = 1.0;
  int offset = 0;  // the body's first mode - 1
  bool dimensional = false;  // rows in SI units

  double Omega(double first, int line) const {
    switch (first_column_kind) {
      case 1: return 2.0 * kPi / first;              // period, s
      case 2: return first;                           // rad/s
      case 3: return std::sqrt(first * g / length_m);  // K L, infinite depth
      default:
        Fail(path, "line " + std::to_string(line) +
                       ": IPEROUT = 4 (finite-depth wavenumber) needs the water depth, which the .1/.3 files do "
                       "not carry; rerun WAMIT with IPEROUT = 1 or 2");
    }
  }
  // 0..5 when the WAMIT mode index (1-based, over all bodies) is one of this body's
  int Local(double mode) const {
    const int m = static_cast<int>(std::lround(mode)) - 1 - offset;
    return (m >= 0 && m < 6) ? m : -1;
  }
};

// X[heading][frequency] from a .3 or .3fk, on the .1's frequencies
std::vector<std::vector<Vec6c>> ReadExcitation(const Reading& r, const std::string& path,
                                               const std::vector<double>& omega, std::vector<double>& headings_deg,
                                               double rho) {
  Reading at = r;
  at.path = path;
  const std::vector<Row> rows = NumericRows(path, 7);
  std::vector<double> betas;
  for (const Row& row : rows) {
    bool known = false;
    for (double b : betas) known = known || std::abs(b - row.v[1]) <= 1e-6;
    if (!known) betas.push_back(row.v[1]);
  }
  if (!headings_deg.empty() && betas != headings_deg)
    Fail(path, "wave headings differ from the .3's");
  headings_deg = betas;
  std::vector<std::vector<Vec6c>> x(betas.size(), std::vector<Vec6c>(omega.size(), Vec6c::Zero()));
  std::vector<std::vector<bool>> seen(betas.size(), std::vector<bool>(omega.size(), false));
  bool any = false;
  for (const Row& row : rows) {
    if (row.v[0] <= 0.0) continue;  // no excitation at the zero and infinite periods
    const double w = at.Omega(row.v[0], row.line);
    std::size_t i = 0;
    while (i < omega.size() && std::abs(omega[i] - w) > 1e-4 * omega[i]) ++i;
    if (i == omega.size())
      Fail(path, "line " + std::to_string(row.line) + ": frequency " + std::to_string(w) +
                     " rad/s is not one of the .1 file's");
    std::size_t h = 0;
    while (std::abs(betas[h] - row.v[1]) > 1e-6) ++h;
    const int d = at.Local(row.v[2]);
    if (d < 0) continue;
    const double scale = r.dimensional ? 1.0 : rho * at.g * std::pow(at.length_m, d < 3 ? 2 : 3);
    x[h][i](d) = scale * std::complex<double>(row.v[5], row.v[6]);
    seen[h][i] = true;
    any = true;
  }
  if (!any) Fail(path, "no modes of body " + std::to_string(r.offset / 6 + 1));
  for (std::size_t h = 0; h < betas.size(); ++h)
    for (std::size_t i = 0; i < omega.size(); ++i)
      if (!seen[h][i])
        Fail(path, "no excitation at heading " + std::to_string(betas[h]) + " deg, " + std::to_string(omega[i]) +
                       " rad/s");
  return x;
}

}  // namespace

HydroDatabase ReadWamit(const std::string& path_1, const BemImportOptions& options) {
  if (!(options.rho_kgpm3 > 0.0) || !(options.g_mps2 > 0.0) || !(options.length_scale_m > 0.0))
    Fail(path_1, "rho, g and the length scale must be > 0");
  if (options.body < 1) Fail(path_1, "body must be >= 1, got " + std::to_string(options.body));
  const std::filesystem::path p1(path_1);
  const std::string stem = (p1.parent_path() / p1.stem()).string();
  Reading r;
  r.path = path_1;
  r.first_column_kind = FirstColumnKind(stem + ".cfg");
  r.g = options.g_mps2;
  r.length_m = options.length_scale_m;
  r.offset = 6 * (options.body - 1);
  r.dimensional = options.dimensional;
  const double rho = options.rho_kgpm3, len = options.length_scale_m;
  // scale of a coefficient of WAMIT's normalisation: rho L^k (A), rho w L^k (B / w)
  const auto norm = [&](double k) { return options.dimensional ? 1.0 : rho * std::pow(len, k); };

  // .1: A and B per frequency in the file's order, A(inf) from PER = 0
  bem::FileTables t;
  std::map<double, std::size_t> index_of;  // first column -> frequency index
  bool have_inf = false, any = false;
  for (const Row& row : NumericRows(path_1, 4)) {
    const int i = r.Local(row.v[1]), j = r.Local(row.v[2]);
    if (row.v[0] < 0.0) continue;  // PER = -1: the zero-frequency limit, not stored
    const double k = 3 + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
    const double a = row.v[3] * norm(k);
    if (row.v[0] == 0.0) {  // PER = 0: the infinite-frequency limit
      if (i >= 0 && j >= 0) t.added_mass_infinite(i, j) = a;
      have_inf = true;
      continue;
    }
    if (row.v.size() < 5)
      Fail(path_1, "line " + std::to_string(row.line) + ": no damping coefficient (PER I J A B)");
    auto [it, inserted] = index_of.try_emplace(row.v[0], t.omega_rad_s.size());
    if (inserted) {
      t.omega_rad_s.push_back(r.Omega(row.v[0], row.line));
      t.added_mass.push_back(Mat6::Zero());
      t.radiation_damping.push_back(Mat6::Zero());
    }
    if (i < 0 || j < 0) continue;
    const double w = t.omega_rad_s[it->second];
    t.added_mass[it->second](i, j) = a;
    t.radiation_damping[it->second](i, j) = row.v[4] * (options.dimensional ? 1.0 : w * norm(k));
    any = true;
  }
  if (t.omega_rad_s.empty()) Fail(path_1, "no finite, non-zero periods");
  if (!any) Fail(path_1, "no modes of body " + std::to_string(options.body));
  if (!have_inf) {
    // without a PER = 0 run the highest frequency stands in, as BEMIO does
    std::size_t top = 0;
    for (std::size_t i = 1; i < t.omega_rad_s.size(); ++i)
      if (t.omega_rad_s[i] > t.omega_rad_s[top]) top = i;
    t.added_mass_infinite = t.added_mass[top];
  }

  // .3 (required) and .3fk (when beside it)
  t.excitation = ReadExcitation(r, stem + ".3", t.omega_rad_s, t.heading_deg, rho);
  if (std::filesystem::is_regular_file(stem + ".3fk"))
    t.froude_krylov = ReadExcitation(r, stem + ".3fk", t.omega_rad_s, t.heading_deg, rho);

  // .hst (I J Cbar, C33 = Cbar rho g L^2), when beside them: for the check against the hull
  if (std::filesystem::is_regular_file(stem + ".hst"))
    for (const Row& row : NumericRows(stem + ".hst", 3))
      if (r.Local(row.v[0]) == 2 && r.Local(row.v[1]) == 2)
        t.heave_stiffness_Npm = row.v[2] * (options.dimensional ? 1.0 : rho * options.g_mps2 * len * len);

  std::string source = path_1 + " (WAMIT, body " + std::to_string(options.body) + ")";
  return bem::FinishDatabase(path_1, std::move(t), options, rho, options.g_mps2, std::move(source));
}

}  // namespace heavesim
