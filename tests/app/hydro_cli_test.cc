// `heavesim hydro` as a user runs it (app/hydro_command.h): every table and plot written,
// the BEMIO file read back through HeaveSim's own importer to the CSV's numbers, and a
// bad scenario or a used directory refused with exit 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "hydro/bem_import.h"

namespace heavesim {
namespace {

using testing::Heavesim;
using testing::Scenario;
using testing::TempDir;
namespace fs = std::filesystem;

// a CSV's header and rows of numbers
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int Col(const std::string& n) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
};
Csv ReadCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream header(line);
  while (std::getline(header, cell, ',')) c.names.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    EXPECT_EQ(v.size(), c.names.size()) << p;
    c.rows.push_back(v);
  }
  return c;
}

TEST(HydroCli, WritesTheDatabaseKernelRaosAndPlots) {
  const fs::path dir = TempDir("hydro_cli") / "barge";
  const auto r = Heavesim("hydro " + Scenario("scenarios/paper/case1.yaml") + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"added_mass.csv", "added_mass_infinite.csv", "radiation_damping.csv", "excitation.csv",
                        "radiation_kernel.csv", "radiation_fit.csv", "rao.csv", "hydro.json", "database.h5",
                        "added_mass.png", "radiation_damping.png", "excitation.png", "rao.png", "radiation_kernel.png",
                        "radiation_fit_damping.png", "radiation_fit_added_mass.png"})
    EXPECT_GT(fs::exists(dir / f) ? fs::file_size(dir / f) : std::uintmax_t{0}, std::uintmax_t{100}) << f;
  // nothing left beside it
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();

  const Csv a = ReadCsv(dir / "added_mass.csv"), b = ReadCsv(dir / "radiation_damping.csv");
  const Csv x = ReadCsv(dir / "excitation.csv"), rao = ReadCsv(dir / "rao.csv"), fit = ReadCsv(dir / "radiation_fit.csv");
  ASSERT_EQ(a.rows.size(), 49u);  // 0.1 to 2 rad/s by 0.05, 2.1 to 3 by 0.1
  ASSERT_EQ(x.rows.size(), 13u * 49u);
  ASSERT_EQ(rao.rows.size(), 13u * 49u);
  EXPECT_EQ(fit.rows.size(), 49u);

  // the BEMIO file through the importer, from the origin hydro.json names: the CSV's numbers
  std::ifstream json_in(dir / "hydro.json");
  const nlohmann::json j = nlohmann::json::parse(json_in);
  const auto o = j["bemio_origin_in_hull_frame_m"];
  BemImportOptions options;
  options.bem_origin_in_hull_frame_m = Vec3(o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
  const HydroDatabase db = ReadBemioH5((dir / "database.h5").string(), options);
  EXPECT_NEAR(options.bem_origin_in_hull_frame_m.z(), 2.0, 1e-9);  // the waterline of the 2 m draft
  const auto ref = j["reference_point_m"];
  EXPECT_NEAR(db.reference_point_m.z(), ref[2].get<double>(), 1e-12);
  ASSERT_EQ(db.omega_rad_s.size(), a.rows.size());
  for (std::size_t f = 0; f < a.rows.size(); ++f) {
    // the CSV has 10 significant digits: 5e-10 of the largest entry
    const double a_size = db.added_mass[f].cwiseAbs().maxCoeff(), b_size = db.radiation_damping[f].cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k) {
        const std::string ij = std::to_string(i + 1) + std::to_string(k + 1);
        EXPECT_NEAR(db.added_mass[f](i, k), a.rows[f][a.Col("A" + ij)], 1e-9 * a_size) << f << " A" << ij;
        EXPECT_NEAR(db.radiation_damping[f](i, k), b.rows[f][b.Col("B" + ij)], 1e-9 * b_size) << f << " B" << ij;
      }
  }
  // heave excitation in beam seas (heading 90 deg) at 0.5 rad/s
  for (const auto& row : x.rows)
    if (std::abs(row[0] - 90.0) < 1e-9 && std::abs(row[1] - 0.5) < 1e-12) {
      const std::size_t h = 6, f = 8;
      ASSERT_NEAR(db.heading_rad[h], kPi / 2, 1e-12);
      ASSERT_NEAR(db.omega_rad_s[f], 0.5, 1e-12);
      EXPECT_NEAR(db.excitation[h][f](2).real(), row[x.Col("X3_re")], 1e-9 * row[x.Col("X3_abs")]);
      EXPECT_NEAR(db.excitation[h][f](2).imag(), row[x.Col("X3_im")], 1e-9 * row[x.Col("X3_abs")]);
    }
  // long waves lift the hull as they lift the water: heave RAO 1 at the lowest frequency
  EXPECT_NEAR(rao.rows[0][rao.Col("heave_abs")], 1.0, 0.01);
  // the fit error hydro.json gives is the one of the kernel the run uses
  EXPECT_GT(j["radiation_fit_error"]["added_mass"]["roll"].get<double>(), 0.0);
}

TEST(HydroCli, ABadScenarioOrAUsedDirectoryIsExitTwoWithNothingWritten) {
  const fs::path base = TempDir("hydro_cli_bad");
  const fs::path bad = base / "bad.yaml";
  std::ofstream(bad) << "hull:\n  mass_kg: -1\n";
  const fs::path out = base / "out";
  auto r = Heavesim("hydro " + bad.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":2:12: hull.mass_kg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const fs::path none = base / "none.yaml";
  std::ofstream(none) << "hull:\n  database: none\n";
  r = Heavesim("hydro " + none.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hull.database is none"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine\n";
  r = Heavesim("hydro " + Scenario("scenarios/paper/case1.yaml") + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(base)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left.size(), 3u);  // bad.yaml, none.yaml, out
}

}  // namespace
}  // namespace heavesim
