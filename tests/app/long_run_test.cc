// The short version of the long-run check (bench/long_run.sh runs 10 and 60 minutes):
// peak memory does not grow with duration, and the moored hull does not drift away.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

nlohmann::json RunFor(int seconds) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_long_" + std::to_string(seconds));
  fs::remove_all(dir);
  const std::string cmd = std::string(HEAVESIM_BINARY) + " run " + HEAVESIM_SOURCE_DIR +
                          "/scenarios/irregular/jonswap_hs2.yaml --set duration_s=" + std::to_string(seconds) +
                          // long-crested (64 components, not 64 x 8) keeps the CI version quick
                          " --set sea.directions=1 --set sea.spreading_s=0" +
                          " --out " + dir.string() + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(dir / "summary.json");
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return j;
}

TEST(LongRunTest, MemoryIsFlatAndDriftBounded) {
  const auto short_run = RunFor(60);
  const auto long_run = RunFor(240);
  ASSERT_EQ(long_run["status"], "ok");
  EXPECT_EQ(long_run["steps"].get<long>(), 240000);
  const double rss_short = short_run["timing"]["peak_rss_kB"].get<double>();
  const double rss_long = long_run["timing"]["peak_rss_kB"].get<double>();
  // 4x the duration, 4x the rows streamed out: the peak must not follow (5 % + 1 MiB
  // of allocator noise allowed)
  EXPECT_LT(rss_long, rss_short * 1.05 + 1024.0) << rss_short << " kB vs " << rss_long << " kB";
  // the soft mooring (60 s period) holds second-order drift to metres, not hundreds
  EXPECT_LT(long_run["hull_drift_max_m"].get<double>(), 20.0);
}

}  // namespace
