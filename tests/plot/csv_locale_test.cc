// The CSV reader and the number parser ignore the global locale. Oracle: the numbers as
// written, read while a locale with a decimal comma is global (German: "1,5" is one and a
// half, and strtod("1.5") stops at the '.', giving 1).
#include <gtest/gtest.h>

#include <unistd.h>

#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/parse_number.h"
#include "plot/csv_table.h"

namespace heavesim::plot {
namespace {

namespace fs = std::filesystem;

// a numpunct with ',' as the decimal point, for when no German locale can be had
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};

// makes a decimal-comma locale global: de_DE.UTF-8 if installed, else one compiled with
// localedef into a temporary LOCPATH, else C.UTF-8 with a comma numpunct (which changes
// the C++ streams only, not strtod). Returns a description of what was set.
std::string SetCommaLocale(const fs::path& dir) {
  try {
    std::locale::global(std::locale("de_DE.UTF-8"));
    return "de_DE.UTF-8";
  } catch (const std::runtime_error&) {
  }
  fs::create_directories(dir);
  const std::string cmd = "localedef -i de_DE -f UTF-8 '" + (dir / "de_DE.UTF-8").string() + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0 && fs::exists(dir / "de_DE.UTF-8")) {
    setenv("LOCPATH", dir.c_str(), 1);
    try {
      std::locale::global(std::locale("de_DE.UTF-8"));
      return "de_DE.UTF-8 (localedef)";
    } catch (const std::runtime_error&) {
    }
  }
  std::locale::global(std::locale(std::locale("C.UTF-8"), new CommaDecimal));
  return "C.UTF-8 + comma numpunct";
}

void RestoreLocale() {
  std::locale::global(std::locale::classic());
  std::setlocale(LC_ALL, "C");
  unsetenv("LOCPATH");
}

TEST(CsvLocale, ReadsNumbersUnderADecimalCommaLocale) {
  const fs::path dir = fs::temp_directory_path() / ("heavesim_csv_locale_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "t.csv");
    out << "time_s,x_m,y_m\n0.5,1.25,-3.5e-2\n1.5,nan,+2.75\n";
  }
  const std::string what = SetCommaLocale(dir / "locale");
  // the locale is in effect: a stream now writes a comma
  std::ostringstream probe;
  probe.imbue(std::locale());
  probe << 1.5;
  EXPECT_EQ(probe.str(), "1,5") << what;

  CsvTable t;
  std::string error;
  const bool ok = ReadCsv((dir / "t.csv").string(), &t, &error);
  double parsed = 0.0;
  const bool parsed_ok = ParseDouble("2.5", &parsed);
  RestoreLocale();
  fs::remove_all(dir);

  ASSERT_TRUE(ok) << error;
  EXPECT_EQ(t.Column("time_s")[0], 0.5) << what;
  EXPECT_EQ(t.Column("time_s")[1], 1.5) << what;
  EXPECT_EQ(t.Column("x_m")[0], 1.25) << what;
  EXPECT_TRUE(std::isnan(t.Column("x_m")[1])) << what;
  EXPECT_EQ(t.Column("y_m")[0], -3.5e-2) << what;
  EXPECT_EQ(t.Column("y_m")[1], 2.75) << what;
  EXPECT_TRUE(parsed_ok);
  EXPECT_EQ(parsed, 2.5);
}

TEST(ParseNumber, WholeTextOnly) {
  double v = 0;
  EXPECT_TRUE(ParseDouble("1e3", &v));
  EXPECT_EQ(v, 1000.0);
  EXPECT_FALSE(ParseDouble("1,5", &v));
  EXPECT_FALSE(ParseDouble("1.5x", &v));
  EXPECT_FALSE(ParseDouble("", &v));
  EXPECT_FALSE(ParseDouble("+-1", &v));
  int i = 0;
  EXPECT_TRUE(ParseInt("1280", &i));
  EXPECT_EQ(i, 1280);
  EXPECT_FALSE(ParseInt("12.5", &i));
}

}  // namespace
}  // namespace heavesim::plot
