// The figures of a run directory and of a compare directory (internal to plot/).
#pragma once

#include <string>
#include <vector>

#include "plot/plots.h"

namespace heavesim::plot {

/// Appends to result->written / skipped; on a gnuplot failure sets result->error and
/// returns false.
bool MakeRunFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                    const PlotOptions& options, PlotResult* result);
bool MakeCompareFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                        const PlotOptions& options, PlotResult* result);

bool MakeCampaignFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                         const PlotOptions& options, PlotResult* result);

/// The figures of a `heavesim hydro` directory (plot/hydro_figures.cc).
bool MakeHydroFigures(const std::string& in_dir, const std::string& out_dir, const std::string& gnuplot,
                      const PlotOptions& options, PlotResult* result);
/// A hydro directory holds added_mass.csv and rao.csv.
bool IsHydroDir(const std::string& dir);
/// A gnuplot script and the PNG it writes.
struct FigureJob {
  std::string png;
  std::string script;
};

/// The campaign's figures as scripts, gnuplot not run (MakeCampaignFigures runs them).
/// False with result->error when the directory is not one campaign's: unreadable
/// tables, or tables whose generation differs from summary.json's.
bool CampaignFigureScripts(const std::string& in_dir, const std::string& out_dir, const PlotOptions& options,
                           std::vector<FigureJob>* jobs, PlotResult* result);

/// A campaign directory holds cells.csv and summary.json.
bool IsCampaignDir(const std::string& dir);

/// A compare directory holds table.json or <scenario>/<controller>/timeseries.csv.
bool IsCompareDir(const std::string& dir);

}  // namespace heavesim::plot
