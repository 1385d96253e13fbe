// Line figures as gnuplot scripts, and running gnuplot on them (internal to plot/).
// Data travel inside the script as datablocks ($s0 << EOD ... EOD): no data files.
#pragma once

#include <string>
#include <vector>

#include "plot/plots.h"

namespace heavesim::plot {

struct Series {
  std::string title;  // legend entry; empty: no entry
  std::vector<double> x, y;
  std::string style = "lw 2";  // gnuplot line options, e.g. "dt 2 lw 1.5 lc rgb '#555555'"
};

struct Panel {
  std::string ylabel;  // with its unit, e.g. "angle (deg)"
  std::vector<Series> series;
};

/// One or more panels stacked over a shared x axis.
struct Figure {
  std::string title;
  std::string xlabel = "time (s)";
  std::vector<Panel> panels;
};

/// A gnuplot string literal: single quotes, a quote doubled.
std::string Quote(const std::string& text);

/// The terminal, font and output lines every script starts with.
std::string Preamble(const std::string& png_path, const PlotOptions& options);

/// The whole script of a figure.
std::string FigureScript(const Figure& figure, const std::string& png_path, const PlotOptions& options);

/// The gnuplot to run: options.gnuplot (a name, found on PATH by posix_spawnp, or a
/// path), once `gnuplot --version` has run from it. Empty, with a message naming gnuplot,
/// PATH and the Debian package, if it cannot be started.
std::string FindGnuplot(const PlotOptions& options, std::string* error);

/// Runs gnuplot on a script (written to a temporary file) and checks that png_path was
/// written. False with gnuplot's own messages in *error otherwise.
bool RunGnuplot(const std::string& gnuplot, const std::string& script, const std::string& png_path, std::string* error);

}  // namespace heavesim::plot
