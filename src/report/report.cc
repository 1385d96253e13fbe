#include "report/report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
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

namespace {

// the page: the template with the data in its slot, as OUT.partial, then renamed
ReportOutcome WritePage(const std::string& template_path, const std::string& out,
                        const std::function<nlohmann::json()>& make_data) {
  std::ifstream in(template_path);
  std::stringstream page;
  page << in.rdbuf();
  std::string html = page.str();
  const std::size_t slot = html.find(kDataSlot);
  if (!in || slot == std::string::npos)
    return {2, template_path + ": not a HeaveSim report template (no " + kDataSlot + ")"};

  nlohmann::json data;
  try {
    data = make_data();
  } catch (const std::exception& e) {  // ReportError, and a hull mesh that cannot be read
    return {2, e.what()};
  }
  html.replace(slot, std::string(kDataSlot).size(), ScriptSafeJson(data));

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

// a campaign's page; with options.cases first each kept case's own report, so the page
// links them. The campaign's tables are checked before anything is written.
ReportOutcome WriteCampaignReport(const std::string& dir, const std::string& template_path, const std::string& out,
                                  const ReportOptions& options) {
  std::vector<std::string> case_dirs;
  try {
    case_dirs = CampaignCasesWithTimeseries(dir);
  } catch (const ReportError& e) {
    return {2, e.what()};
  }
  std::size_t cases_written = 0;
  if (options.cases) {
    for (const std::string& case_dir : case_dirs) {
      ReportOptions one = options;
      one.out_path = (fs::path(case_dir) / "report.html").string();
      const ReportOutcome r = WritePage(template_path, one.out_path, [&] { return RunReportData(case_dir, options.rate_hz); });
      if (r.exit_code != 0) return r;
      ++cases_written;
    }
  }
  const std::string page_dir = fs::path(out).parent_path().empty() ? "." : fs::path(out).parent_path().string();
  ReportOutcome r = WritePage(template_path, out, [&] { return CampaignReportData(dir, page_dir); });
  r.case_reports = cases_written;
  return r;
}

}  // namespace

ReportOutcome WriteRunReport(const std::string& run_dir, const ReportOptions& options) {
  const std::string template_path = options.template_path.empty() ? FindReportTemplate() : options.template_path;
  if (template_path.empty()) {
    std::string looked;
    for (const fs::path& dir : ReportTemplateDirs()) looked += (looked.empty() ? "" : ", ") + dir.string();
    return {2, std::string(kTemplateName) + ": not in " + looked +
                   " (the build makes it from report/ with node and npm: scripts/setup.sh)"};
  }
  const std::string out = options.out_path.empty() ? (fs::path(run_dir) / "report.html").string() : options.out_path;
  if (IsCampaignDirectory(run_dir)) return WriteCampaignReport(run_dir, template_path, out, options);
  if (options.cases) return {2, run_dir + ": --cases: not a campaign directory (no cells.csv)"};
  return WritePage(template_path, out, [&] {
    return IsCompareDirectory(run_dir) ? CompareReportData(run_dir, options.rate_hz) : RunReportData(run_dir, options.rate_hz);
  });
}

}  // namespace heavesim
