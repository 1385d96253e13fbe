// A CSV file with a header row, read into named columns of doubles (internal to plot/).
#pragma once

#include <string>
#include <vector>

namespace heavesim::plot {

struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i] holds the values of names[i]

  bool Has(const std::string& name) const;
  /// The column's values; throws std::out_of_range naming the column if absent.
  const std::vector<double>& Column(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// Reads a comma-separated file whose first line names the columns. Cells that are not
/// numbers become NaN (gnuplot leaves a gap). False, with the path and line in *error,
/// if the file cannot be read or a row has the wrong number of cells.
bool ReadCsv(const std::string& path, CsvTable* table, std::string* error);

}  // namespace heavesim::plot
