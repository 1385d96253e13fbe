// The figures of a run directory and of a compare directory (internal to plot/).
#pragma once

#include <string>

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

/// A campaign directory holds cells.csv and summary.json.
bool IsCampaignDir(const std::string& dir);

/// A compare directory holds table.json or <scenario>/<controller>/timeseries.csv.
bool IsCompareDir(const std::string& dir);

}  // namespace heavesim::plot
