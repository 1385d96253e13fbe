#include "report/report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/shared_module.h"
#include "report/report_data.h"

namespace heavesim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTemplateName = "heavesim-report.html";
// the page's one slot (report/src/template.html); the JSON goes in a
// <script type="application/json"> element
constexpr const char* kDataSlot = "\"@HEAVESIM_REPORT_DATA@\"";

// JSON that cannot close its <script> element: '<' appears only inside strings, where
// \u003c reads the same
std::string ScriptSafeJson(const nlohmann::json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out.push_back(c);
  }
  return out;
}

// beside the program (the build tree's heavesim), one folder up (the build tree's tests/
// and bench/ programs), then the data directory (an installed heavesim: share/heavesim)
std::vector<fs::path> ReportTemplateDirs() {
  const fs::path program_dir = fs::path(ThisProgramPath()).parent_path();
  return {program_dir, program_dir.parent_path(), fs::path(HeaveSimDataDir())};
}

}  // namespace

std::string FindReportTemplate() {
  for (const fs::path& dir : ReportTemplateDirs()) {
    if (dir.empty()) continue;
    if (fs::exists(dir / kTemplateName)) return (dir / kTemplateName).string();
  }
  return {};
}

ReportOutcome WriteRunReport(const std::string& run_dir, const ReportOptions& options) {
  const std::string template_path = options.template_path.empty() ? FindReportTemplate() : options.template_path;
  if (template_path.empty()) {
    std::string looked;
    for (const fs::path& dir : ReportTemplateDirs()) looked += (looked.empty() ? "" : ", ") + dir.string();
    return {2, std::string(kTemplateName) + ": not in " + looked +
                   " (the build makes it from report/ with node and npm: scripts/setup.sh)"};
  }
  std::ifstream in(template_path);
  std::stringstream page;
  page << in.rdbuf();
  std::string html = page.str();
  const std::size_t slot = html.find(kDataSlot);
  if (!in || slot == std::string::npos)
    return {2, template_path + ": not a HeaveSim report template (no " + kDataSlot + ")"};

  nlohmann::json data;
  try {
    data = IsCompareDirectory(run_dir) ? CompareReportData(run_dir, options.rate_hz) : RunReportData(run_dir, options.rate_hz);
  } catch (const std::exception& e) {  // ReportError, and a hull mesh that cannot be read
    return {2, e.what()};
  }
  html.replace(slot, std::string(kDataSlot).size(), ScriptSafeJson(data));

  const std::string out = options.out_path.empty() ? (fs::path(run_dir) / "report.html").string() : options.out_path;
  const std::string partial = out + ".partial";
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    file << html;
    file.close();
    if (!file) {
      std::remove(partial.c_str());
      return {2, partial + ": could not be written"};
    }
  }
  std::error_code ec;
  fs::rename(partial, out, ec);
  if (ec) {
    std::remove(partial.c_str());
    return {2, out + ": " + ec.message()};
  }
  return {0, out, static_cast<std::uintmax_t>(html.size())};
}

}  // namespace heavesim
