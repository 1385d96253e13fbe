#include "plot/plots.h"

#include <filesystem>

#include "plot/figures.h"
#include "plot/gnuplot.h"

namespace heavesim::plot {

namespace fs = std::filesystem;

PlotResult MakePlots(const std::string& in_dir, const std::string& out_dir, const PlotOptions& options) {
  PlotResult result;
  // validate at the edge: the input, the output directory, gnuplot
  if (!fs::is_directory(in_dir)) {
    result.error = "plot: " + in_dir + " is not a directory";
    return result;
  }
  const bool compare = IsCompareDir(in_dir);
  const bool campaign = !compare && IsCampaignDir(in_dir);
  const bool hydro = !compare && !campaign && IsHydroDir(in_dir);
  if (!compare && !campaign && !hydro && !fs::exists(fs::path(in_dir) / "timeseries.csv") && !fs::exists(fs::path(in_dir) / "pendulum.csv")) {
    result.error = "plot: " + in_dir +
                   " is not a run directory (timeseries.csv, pendulum.csv), a compare directory (table.json, "
                   "<scenario>/<controller>/timeseries.csv), a campaign directory (cells.csv, summary.json) or a "
                   "hydro directory (added_mass.csv, rao.csv)";
    return result;
  }
  if (options.width_px < 200 || options.height_px < 150 || options.font_pt < 6) {
    result.error = "plot: size must be at least 200x150 px and the font 6 pt, got " + std::to_string(options.width_px) +
                   "x" + std::to_string(options.height_px) + " and " + std::to_string(options.font_pt) + " pt";
    return result;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) {
    result.error = "plot: cannot create " + out_dir + (ec ? ": " + ec.message() : "");
    return result;
  }
  const std::string gnuplot = FindGnuplot(options, &result.error);
  if (gnuplot.empty()) {
    result.error = "plot: " + result.error;
    return result;
  }
  const bool ok = compare    ? MakeCompareFigures(in_dir, out_dir, gnuplot, options, &result)
                  : campaign ? MakeCampaignFigures(in_dir, out_dir, gnuplot, options, &result)
                  : hydro    ? MakeHydroFigures(in_dir, out_dir, gnuplot, options, &result)
                             : MakeRunFigures(in_dir, out_dir, gnuplot, options, &result);
  if (!ok) {
    result.error = "plot: " + result.error;
    return result;
  }
  result.ok = true;
  return result;
}

int MakePlots(const std::string& in_dir, const std::string& out_dir, std::vector<std::string>* written,
              std::string* error) {
  const PlotResult r = MakePlots(in_dir, out_dir);
  if (written) *written = r.written;
  if (!r.ok && error) *error = r.error;
  return r.ok ? 0 : 1;
}

}  // namespace heavesim::plot
