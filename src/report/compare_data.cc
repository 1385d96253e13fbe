// A compare directory's page data: its table.json and, for each row whose run directory is
// there (DIR/<scenario>/<controller>, sim/compare.cc), that run's data.
#include <filesystem>
#include <fstream>

#include "report/report_data.h"
#include "sim/output.h"

namespace heavesim {

namespace fs = std::filesystem;

bool IsCompareDirectory(const std::string& dir) { return fs::exists(fs::path(dir) / "table.json"); }

nlohmann::json CompareReportData(const std::string& compare_dir, double rate_hz) {
  const fs::path dir(compare_dir), table_path = dir / "table.json";
  std::ifstream in(table_path);
  const nlohmann::json table = nlohmann::json::parse(in, nullptr, false);
  if (!table.is_array()) throw ReportError(table_path.string() + ": not a JSON array (a compare table is one)");
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const nlohmann::json& row = table[i];
    if (!row.is_object() || !row.contains("scenario") || !row["scenario"].is_string() || !row.contains("controller") ||
        !row["controller"].is_string())
      throw ReportError(table_path.string() + ": row " + std::to_string(i) + ": no scenario and controller");
    const std::string scenario = row["scenario"], controller = row["controller"];
    const fs::path run_dir = dir / SafeName(scenario) / SafeName(controller);
    // a run that failed before it wrote anything has a row (its status) and no directory
    if (!fs::exists(run_dir / "timeseries.csv")) continue;
    runs.push_back({{"scenario", scenario}, {"controller", controller}, {"data", RunReportData(run_dir.string(), rate_hz)}});
  }
  if (runs.empty()) throw ReportError(compare_dir + ": no run directory with a timeseries.csv under it");
  return {{"format", "heavesim-compare-1"}, {"kind", "compare"}, {"table", table}, {"runs", runs}};
}

}  // namespace heavesim
