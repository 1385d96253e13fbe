// Import of WAMIT .1/.3 files (hydro/bem_import.h). The test writes the files from known
// dimensional values with WAMIT's normalisation (A = Abar rho L^k, B = Bbar rho w L^k,
// X = Xbar rho g L^m), reads them back and compares. Oracle: the chosen values; the
// tolerance 1e-12 relative is the round-off of printing 17 significant digits and of
// one multiplication by rho L^k.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "hydro/bem_import.h"

namespace heavesim {
namespace {

using cd = std::complex<double>;

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "heavesim_wamit_" + name; }

// true values by global mode (0-based, over all bodies); a missing row is a zero
bool Listed(int r, int c) { return (r + c) % 5 != 0; }
double TrueA(int r, int c, int f) { return Listed(r, c) ? 3.0e4 + 900.0 * r + 41.0 * c + 13.0 * f : 0.0; }
double TrueB(int r, int c, int f) { return Listed(r, c) ? 4.0e3 - 200.0 * r + 9.0 * c + 3.0 * f : 0.0; }
double TrueAinf(int r, int c) { return Listed(r, c) ? 2.0e4 + 70.0 * r - 5.0 * c : 0.0; }
cd TrueX(int r, int h, int f) { return {700.0 - 20.0 * r + h + f, 30.0 * r - 7.0 * h - 2.0 * f}; }
cd TrueFk(int r, int h, int f) { return {300.0 + 5.0 * r - f, -40.0 + h}; }

int K(int i, int j) { return 3 + (i % 6 >= 3) + (j % 6 >= 3); }
int M(int i) { return i % 6 < 3 ? 2 : 3; }

struct WamitSpec {
  int bodies = 1;
  double rho = 1030.0, g = 9.81, L = 2.5;
  std::vector<double> w = {0.4, 0.9, 1.7};
  std::vector<double> dirs_deg = {0.0, 45.0};
  bool first_column_omega = false;  // IPEROUT = 2
  bool infinite_frequency = true;   // the PER = 0 rows
  bool fk = false;                  // a .3fk beside
};

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17E", x);
  return buf;
}

// writes stem.1, stem.3 (and stem.3fk); periods ascending, so frequencies descending
void WriteWamit(const std::string& stem, const WamitSpec& s) {
  const int n = 6 * s.bodies;
  std::vector<int> order;
  for (int f = static_cast<int>(s.w.size()) - 1; f >= 0; --f) order.push_back(f);
  const auto first = [&](int f) { return s.first_column_omega ? s.w[f] : 2.0 * kPi / s.w[f]; };
  std::ofstream one(stem + ".1");
  one << " WAMIT Numeric Output -- Filename  test.1                      17-Dec-2026  16:00:00\n";
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (Listed(r, c)) one << " -1.0 " << r + 1 << " " << c + 1 << " 999.0\n";  // A(0): not stored
  if (s.infinite_frequency)
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        if (Listed(r, c))
          one << " 0.0 " << r + 1 << " " << c + 1 << " " << Num(TrueAinf(r, c) / (s.rho * std::pow(s.L, K(r, c))))
              << "\n";
  for (int f : order)
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        if (!Listed(r, c)) continue;
        const double norm = s.rho * std::pow(s.L, K(r, c));
        one << " " << Num(first(f)) << " " << r + 1 << " " << c + 1 << " " << Num(TrueA(r, c, f) / norm) << " "
            << Num(TrueB(r, c, f) / (norm * s.w[f])) << "\n";
      }
  const auto write_x = [&](const std::string& path, cd (*truth)(int, int, int)) {
    std::ofstream three(path);
    for (int f : order)
      for (std::size_t h = 0; h < s.dirs_deg.size(); ++h)
        for (int r = 0; r < n; ++r) {
          const cd x = truth(r, static_cast<int>(h), f) / (s.rho * s.g * std::pow(s.L, M(r)));
          three << " " << Num(first(f)) << " " << Num(s.dirs_deg[h]) << " " << r + 1 << " " << Num(std::abs(x))
                << " " << Num(std::arg(x) * 180.0 / kPi) << " " << Num(x.real()) << " " << Num(x.imag()) << "\n";
        }
  };
  write_x(stem + ".3", TrueX);
  if (s.fk) write_x(stem + ".3fk", TrueFk);
  std::remove((stem + ".cfg").c_str());
  if (s.first_column_omega) std::ofstream(stem + ".cfg") << " ILOWHI=0\n IPEROUT=2   (radian frequency)\n";
}

void ExpectNear(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << what;
}

void ExpectTrueValues(const HydroDatabase& db, int body, const WamitSpec& s, bool conjugated = false) {
  ASSERT_EQ(db.omega_rad_s.size(), s.w.size());
  for (std::size_t f = 0; f < s.w.size(); ++f) ExpectNear(db.omega_rad_s[f], s.w[f], "w ascending");
  ASSERT_EQ(db.heading_rad.size(), s.dirs_deg.size());
  for (std::size_t h = 0; h < s.dirs_deg.size(); ++h) ExpectNear(db.heading_rad[h], s.dirs_deg[h] * kPi / 180.0, "b");
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const int r = 6 * body + i, c = 6 * body + j;
      const int top = static_cast<int>(s.w.size()) - 1;
      ExpectNear(db.added_mass_infinite(i, j), s.infinite_frequency ? TrueAinf(r, c) : TrueA(r, c, top), "A(inf)");
      for (std::size_t f = 0; f < s.w.size(); ++f) {
        ExpectNear(db.added_mass[f](i, j), TrueA(r, c, static_cast<int>(f)), "A");
        ExpectNear(db.radiation_damping[f](i, j), TrueB(r, c, static_cast<int>(f)), "B");
      }
    }
  EXPECT_EQ(db.froude_krylov.empty(), !s.fk);
  for (std::size_t h = 0; h < s.dirs_deg.size(); ++h)
    for (std::size_t f = 0; f < s.w.size(); ++f)
      for (int d = 0; d < 6; ++d) {
        cd x = TrueX(6 * body + d, static_cast<int>(h), static_cast<int>(f));
        if (conjugated) x = std::conj(x);
        ExpectNear(db.excitation[h][f](d).real(), x.real(), "Re X");
        ExpectNear(db.excitation[h][f](d).imag(), x.imag(), "Im X");
        if (s.fk) {
          const cd fk = TrueFk(6 * body + d, static_cast<int>(h), static_cast<int>(f));
          ExpectNear(db.froude_krylov[h][f](d).real(), fk.real(), "Re FK");
          ExpectNear(db.froude_krylov[h][f](d).imag(), fk.imag(), "Im FK");
        }
      }
}

BemImportOptions OptionsFor(const WamitSpec& s) {
  BemImportOptions o;
  o.rho_kgpm3 = s.rho;
  o.g_mps2 = s.g;
  o.length_scale_m = s.L;
  return o;
}

TEST(WamitImport, UndoesWamitsNormalisationWithRhoGAndTheLengthScale) {
  // L = 2.5 makes each of L^2, L^3, L^4, L^5 show; w != 1 shows B's rho w; the rows come
  // with periods ascending, a header line, PER = -1 rows (ignored) and zeros left out
  const WamitSpec spec;
  const std::string stem = TempPath("one");
  WriteWamit(stem, spec);
  BemImportOptions options = OptionsFor(spec);
  options.bem_origin_in_hull_frame_m = Vec3(1.0, 0.0, 2.5);
  const HydroDatabase db = ReadHydroDatabaseFile(stem + ".1", options);
  ExpectTrueValues(db, 0, spec);
  EXPECT_DOUBLE_EQ(db.water_density_kgpm3, 1030.0);
  EXPECT_TRUE(db.reference_point_m.isApprox(Vec3(1.0, 0.0, 2.5)));
}

TEST(WamitImport, TakesTheBodysModesAndTheFroudeKrylovFile) {
  WamitSpec spec;
  spec.bodies = 2;
  spec.fk = true;
  const std::string stem = TempPath("two");
  WriteWamit(stem, spec);
  BemImportOptions options = OptionsFor(spec);
  options.body = 2;
  ExpectTrueValues(ReadHydroDatabaseFile(stem + ".1", options), 1, spec);  // modes 7..12
}

TEST(WamitImport, ReadsFrequenciesWhenTheCfgSaysIperout2AndConjugatesOnRequest) {
  WamitSpec spec;
  spec.first_column_omega = true;
  spec.infinite_frequency = false;  // A(inf) is then the highest frequency's A
  const std::string stem = TempPath("omega");
  WriteWamit(stem, spec);
  BemImportOptions options = OptionsFor(spec);
  ExpectTrueValues(ReadHydroDatabaseFile(stem + ".1", options), 0, spec);
  options.phase = BemPhaseConvention::kMinusIwt;
  ExpectTrueValues(ReadHydroDatabaseFile(stem + ".1", options), 0, spec, /*conjugated=*/true);
}

void ExpectError(const std::string& path, const std::string& part, const std::string& named,
                 const BemImportOptions& options = {}) {
  try {
    ReadHydroDatabaseFile(path, options);
    FAIL() << "no error for " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(named, 0), 0u) << e.what();
  }
}

TEST(WamitImport, ClearErrorsForMissingFilesAndBadRows) {
  const std::string absent = TempPath("absent");
  ExpectError(absent + ".1", "no such file", absent + ".1");
  const std::string stem = TempPath("bad");
  WriteWamit(stem, WamitSpec{});
  std::remove((stem + ".3").c_str());
  ExpectError(stem + ".1", "no such file", stem + ".3");
  WriteWamit(stem, WamitSpec{});
  std::ofstream(stem + ".1", std::ios::app) << " 1.0 1 1 2.0 oops\n";
  ExpectError(stem + ".1", "line ", stem + ".1");
  WriteWamit(stem, WamitSpec{});
  std::ofstream(stem + ".3", std::ios::app) << " 99.0 0.0 1 1.0 0.0 1.0 0.0\n";  // not a .1 period
  ExpectError(stem + ".1", "is not one of the .1 file's", stem + ".3");
  BemImportOptions options;
  options.body = 2;  // a one-body file
  WriteWamit(stem, WamitSpec{});
  ExpectError(stem + ".1", "no modes of body 2", stem + ".1", options);
}

}  // namespace
}  // namespace heavesim
