// PNG plots of a run or a compare directory, made by driving gnuplot (Debian's
// gnuplot-nox, pngcairo terminal, png as a fallback) with a script per figure.
//
//   run dir      DIR/timeseries.csv (+ DIR/summary.json, DIR/pendulum.csv when present)
//     swing_angles.png   alpha, beta in degrees (paper Fig. 9a)
//     compensation.png   winch pay-out (winch_length_m - first) and error d (Figs. 9b, 9c, one run)
//     drive_limits.png   W and dW against +-W_limit, +-dW_limit of summary.json (Fig. 12)
//     heave.png          hull, boom tip and load heave
//     pendulum.png       engine against analytic swing angles (from pendulum.csv)
//   compare dir  DIR/<scenario>/<controller>/timeseries.csv and DIR/table.json
//     <scenario>_displacement.png   every controller's compensation displacement (Fig. 9b)
//     <scenario>_error.png          every controller's compensation error (Fig. 9c)
//     ce.png                        CE of each pair beside the paper's (table.json)
//   hydro dir    DIR/added_mass.csv, rao.csv, ... of `heavesim hydro` (app/hydro_command.h)
//     added_mass.png, radiation_damping.png, excitation.png, rao.png,
//     radiation_kernel.png, radiation_fit_damping.png, radiation_fit_added_mass.png
//
// A figure whose columns are missing is skipped (and said so), not an error.
#pragma once

#include <string>
#include <vector>

namespace heavesim::plot {

struct PlotOptions {
  int width_px = 1200;
  int height_px = 700;
  int font_pt = 12;
  std::string gnuplot = "gnuplot";  // a name looked up on PATH, or a path
};

struct PlotResult {
  bool ok = false;
  std::vector<std::string> written;  // PNG paths, in the order made
  std::vector<std::string> skipped;  // "heave.png: no hull_heave_m, ... in timeseries.csv"
  std::string error;                 // when !ok: unreadable input, no gnuplot, gnuplot failed
};

/// Makes every figure the directory has data for into out_dir (created if missing).
PlotResult MakePlots(const std::string& in_dir, const std::string& out_dir, const PlotOptions& options = {});

/// The same, shaped for the command line: 0 on success, 1 with *error set otherwise.
int MakePlots(const std::string& in_dir, const std::string& out_dir, std::vector<std::string>* written,
              std::string* error);

}  // namespace heavesim::plot
