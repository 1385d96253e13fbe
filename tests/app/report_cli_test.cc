// `heavesim report` as a user runs it: a mesh hull's run made into a page that embeds the
// mesh's triangles, without mapping the renderer's libraries; the refusals exit 2 and write
// nothing. The page in a browser: report/test/browser (ctest label `browser`).
#include <gtest/gtest.h>

#include "cli_util.h"

namespace heavesim::testing {
namespace {

TEST(ReportCli, AMeshHullsRunBecomesOnePageWithoutTheRenderer) {
  const fs::path dir = TempDir("report_cli_mesh");
  ASSERT_EQ(Heavesim("run " + Scenario("scenarios/mesh/raked_barge.yaml") + " --set duration_s=0.5 --out " +
                     (dir / "run").string())
                .exit_code,
            0);
  const auto r = Heavesim("report " + (dir / "run").string(), "LD_DEBUG=files");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + (dir / "run" / "report.html").string()), std::string::npos) << r.output;
  for (const char* lib : {"libOSMesa", "libavcodec", "heavesim-render.so"}) EXPECT_EQ(r.output.find(lib), std::string::npos) << lib;
  const std::string html = ReadFile(dir / "run" / "report.html");
  EXPECT_NE(html.find("\"mesh\":\"raked_barge.obj\""), std::string::npos);
  EXPECT_EQ(html.find("@HEAVESIM_REPORT_DATA@"), std::string::npos);  // the slot is filled
  EXPECT_NE(html.find("three.js r"), std::string::npos);              // the footer's version
  fs::remove_all(dir);
}

TEST(ReportCli, NotARunDirectoryOrAFolderAsOutIsExitTwo) {
  const fs::path dir = TempDir("report_cli_refused");
  const auto none = Heavesim("report " + dir.string() + " --out " + (dir / "x.html").string());
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("not a run directory"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "x.html"));
  const auto folder = Heavesim("report " + dir.string() + " --out " + dir.string());
  EXPECT_EQ(folder.exit_code, 2) << folder.output;
  EXPECT_NE(folder.output.find("--out"), std::string::npos) << folder.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace heavesim::testing
