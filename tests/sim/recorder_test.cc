// The timeseries writer that formats on a thread of its own against the one that formats
// in line: the same rows must give the same file, byte for byte, however many blocks wait
// and whether the last block is whole. Oracle: CsvWriter with CsvLine, row by row.
#include "sim/recorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace heavesim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// rows of numbers of every kind CsvLine formats: exact, tiny, huge, negative, non-finite
std::vector<std::vector<double>> Rows(int n) {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < n; ++k)
    rows.push_back({k * 0.02, std::sin(0.1 * k), -1e-300 * k, 1e300 / (k + 1), k % 7 == 0 ? NAN : 1.0 / 3.0,
                    k % 11 == 0 ? -INFINITY : static_cast<double>(k)});
  return rows;
}

TEST(BackgroundCsvWriter, WritesTheBytesOfTheInLineWriter) {
  const std::vector<std::string> columns = {"a", "b", "c", "d", "e", "f"};
  // fewer rows than a block, a few blocks, more blocks than may wait, a partial last block
  for (const int n : {0, 7, 150, 1003}) {
    const fs::path dir = fs::temp_directory_path() / "heavesim_background_csv";
    fs::create_directories(dir);
    const auto rows = Rows(n);
    {
      CsvWriter in_line((dir / "in_line.csv").string(), columns, 50);
      CsvLine line;
      for (const auto& row : rows) {
        line.clear();
        for (double v : row) line << v;
        in_line.Write(line);
      }
      in_line.Close();
    }
    {
      BackgroundCsvWriter background((dir / "background.csv").string(), columns, 50);
      for (const auto& row : rows) background.Write(row);
      background.Close();
    }
    const std::string expected = Slurp(dir / "in_line.csv");
    EXPECT_EQ(Slurp(dir / "background.csv"), expected) << n << " rows";
    EXPECT_FALSE(fs::exists(dir / "background.csv.partial"));
    EXPECT_EQ(static_cast<int>(std::count(expected.begin(), expected.end(), '\n')), n + 1);
    fs::remove_all(dir);
  }
}

TEST(BackgroundCsvWriter, TheDestructorWritesWhatIsLeft) {
  // a run that leaves by an exception destroys its writer without Close: the rows handed
  // over before are still written, whole, under the final name
  const fs::path dir = fs::temp_directory_path() / "heavesim_background_csv_dtor";
  fs::create_directories(dir);
  {
    BackgroundCsvWriter background((dir / "t.csv").string(), {"x"}, 50);
    for (int k = 0; k < 120; ++k) background.Write({static_cast<double>(k)});
  }
  const std::string text = Slurp(dir / "t.csv");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 121);
  EXPECT_EQ(text.substr(text.size() - 4), "119\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace heavesim
