#include "plot/csv_table.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/parse_number.h"

namespace heavesim::plot {

namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    // trim spaces and a trailing carriage return
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

bool CsvTable::Has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return columns[i];
  throw std::out_of_range("no column " + name);
}

bool ReadCsv(const std::string& path, CsvTable* table, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    *error = path + ": no header row";
    return false;
  }
  table->names = SplitCells(line);
  table->columns.assign(table->names.size(), {});
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != table->names.size()) {
      *error = path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) + " cells, the header has " +
               std::to_string(table->names.size());
      return false;
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      // locale-independent: a global locale with a decimal comma must not change the numbers
      double v = std::nan("");
      if (!ParseDouble(cells[i], &v)) v = std::nan("");
      table->columns[i].push_back(v);
    }
  }
  return true;
}

}  // namespace heavesim::plot
