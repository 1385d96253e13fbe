// The figures of a `heavesim hydro` directory (app/hydro_command.h): the database's
// A(w), B(w) and X(w) against frequency, the radiation kernel K(t) and its fit against
// B and A, and the frequency-domain RAOs, one panel per degree of freedom.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/format_number.h"
#include "plot/csv_table.h"
#include "plot/figures.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {

namespace fs = std::filesystem;

namespace {

const char* const kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char* const kDashed = "dt 2 lw 1.5";
// one colour per DOF of a panel, its A(inf) dashed in the same colour
const char* const kColour[3] = {"'#1f77b4'", "'#d62728'", "'#2ca02c'"};

// gnuplot line options: solid or dashed in colour i of kColour
std::string LineStyle(int i, bool dashed) {
  std::string style = dashed ? kDashed : "lw 2";
  style += " lc rgb ";
  style += kColour[i % 3];
  return style;
}

std::string Entry(const std::string& m, int i, int j) { return m + std::to_string(i + 1) + std::to_string(j + 1); }

// the rows of a heading-major table (heading_deg, omega_rad_s, ...) at one heading
std::vector<std::size_t> RowsAt(const CsvTable& t, double heading_deg) {
  std::vector<std::size_t> rows;
  const auto& h = t.Column("heading_deg");
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (std::abs(h[r] - heading_deg) < 1e-6) rows.push_back(r);
  return rows;
}

std::vector<double> Pick(const std::vector<double>& v, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  for (std::size_t r : rows) out.push_back(v[r]);
  return out;
}

// head, quartering and beam seas and what lies between, of those the table has
std::vector<double> ShownHeadings(const CsvTable& t) {
  std::vector<double> shown;
  for (double want : {0.0, 45.0, 90.0, 135.0, 180.0})
    for (double h : t.Column("heading_deg"))
      if (std::abs(h - want) < 1e-6) {
        shown.push_back(want);
        break;
      }
  if (shown.empty() && t.rows() > 0) shown.push_back(t.Column("heading_deg").front());
  return shown;
}

std::string HeadingTitle(double deg) { return PrintfNumber("heading %g deg", deg); }

}  // namespace

bool IsHydroDir(const std::string& dir) {
  return fs::exists(fs::path(dir) / "added_mass.csv") && fs::exists(fs::path(dir) / "rao.csv");
}

bool MakeHydroFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                      const PlotOptions& options, PlotResult* result) {
  const fs::path dir(in_dir);
  CsvTable a, a_inf, b, x, kernel, fit, rao;
  for (auto [name, table] : {std::pair{"added_mass.csv", &a}, {"added_mass_infinite.csv", &a_inf},
                             {"radiation_damping.csv", &b}, {"excitation.csv", &x},
                             {"radiation_kernel.csv", &kernel}, {"radiation_fit.csv", &fit}, {"rao.csv", &rao}})
    if (!ReadCsv((dir / name).string(), table, &result->error)) return false;
  PlotOptions tall = options;
  tall.height_px = 2 * options.height_px;
  const auto draw = [&](const std::string& name, const Figure& f, const PlotOptions& o) {
    const std::string png = (fs::path(out_dir) / name).string();
    if (!RunGnuplot(gnuplot, FigureScript(f, png, o), png, &result->error)) return false;
    result->written.push_back(png);
    return true;
  };
  try {
    // A(w) and B(w): the diagonal, translations and rotations, A(inf) dashed
    const auto& w = a.Column("omega_rad_s");
    for (auto [table, letter, file, title] :
         {std::tuple{&a, "A", "added_mass.png", "Added mass A(w), diagonal (dashed: A(inf))"},
          {&b, "B", "radiation_damping.png", "Radiation damping B(w), diagonal"}}) {
      Figure f{title, "frequency (rad/s)", {}};
      for (int group = 0; group < 2; ++group) {
        Panel p{group == 0 ? (letter == std::string("A") ? "kg" : "N s/m") : (letter == std::string("A") ? "kg m^2" : "N m s"),
                {}};
        for (int i = 3 * group; i < 3 * group + 3; ++i) {
          p.series.push_back({kDof[i], w, table->Column(Entry(letter, i, i)), LineStyle(i, false)});
          if (table == &a)
            p.series.push_back({"", {w.front(), w.back()},
                                {a_inf.Column(Entry("A", i, i))[0], a_inf.Column(Entry("A", i, i))[0]},
                                LineStyle(i, true)});
        }
        f.panels.push_back(std::move(p));
      }
      if (!draw(file, f, options)) return false;
    }
    // |X| and the RAOs: a panel per DOF, a line per heading
    for (auto [table, file, title, suffix] :
         {std::tuple{&x, "excitation.png", "Wave excitation |X| per metre of wave amplitude", "_abs"},
          {&rao, "rao.png", "Motion RAOs |xi| per metre of wave amplitude (frequency domain)", "_abs"}}) {
      Figure f{title, "frequency (rad/s)", {}};
      for (int d = 0; d < 6; ++d) {
        const bool excitation = table == &x;
        std::string column = excitation ? std::string("X") : std::string(kDof[d]);
        if (excitation) column += static_cast<char>('1' + d);
        column += suffix;
        const char* unit = excitation ? (d < 3 ? " (N/m)" : " (N m/m)") : (d < 3 ? " (m/m)" : " (rad/m)");
        Panel p{kDof[d], {}};
        p.ylabel += unit;
        for (double h : ShownHeadings(*table)) {
          const auto rows = RowsAt(*table, h);
          p.series.push_back({d == 0 ? HeadingTitle(h) : "", Pick(table->Column("omega_rad_s"), rows),
                              Pick(table->Column(column), rows)});
        }
        f.panels.push_back(std::move(p));
      }
      if (!draw(file, f, tall)) return false;
    }
    // K(t), the diagonal
    {
      Figure f{"Radiation kernel K(t), diagonal", "time (s)", {}};
      for (int group = 0; group < 2; ++group) {
        Panel p{group == 0 ? "N s/m^2 ... (translations)" : "N m s (rotations)", {}};
        for (int i = 3 * group; i < 3 * group + 3; ++i)
          p.series.push_back({kDof[i], kernel.Column("t_s"), kernel.Column(Entry("K", i, i)), LineStyle(i, false)});
        f.panels.push_back(std::move(p));
      }
      if (!draw("radiation_kernel.png", f, options)) return false;
    }
    // the kernel's realisation against the database: B and A per DOF
    for (auto [letter, file, title] :
         {std::tuple{"B", "radiation_fit_damping.png", "Radiation damping: database (solid) and the kernel's (dashed)"},
          {"A", "radiation_fit_added_mass.png", "Added mass: database (solid) and the kernel's (dashed)"}}) {
      Figure f{title, "frequency (rad/s)", {}};
      for (int d = 0; d < 6; ++d) {
        const std::string c = Entry(letter, d, d);
        const bool damping = letter == std::string("B");
        std::string label = kDof[d];
        label += damping ? (d < 3 ? " (N s/m)" : " (N m s)") : (d < 3 ? " (kg)" : " (kg m^2)");
        f.panels.push_back({label,
                            {{d == 0 ? "database" : "", fit.Column("omega_rad_s"), fit.Column(c), LineStyle(0, false)},
                             {d == 0 ? "kernel" : "", fit.Column("omega_rad_s"), fit.Column(c + "_fit"),
                              LineStyle(1, true)}}});
      }
      if (!draw(file, f, tall)) return false;
    }
  } catch (const std::out_of_range& e) {
    result->error = in_dir + ": " + e.what();
    return false;
  }
  return true;
}

}  // namespace heavesim::plot
