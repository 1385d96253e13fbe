// A number in a message or a table, in one printf format. std::format is not in Debian 12's
// libstdc++ 12, and std::to_chars gives no %g precision short of the shortest round trip.
#pragma once

#include <cstdio>
#include <string>

namespace heavesim {

/// `v` through `printf_format`, a format of one double ("%.6g", "heading %g deg").
inline std::string PrintfNumber(const char* printf_format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, printf_format, v);
  return buffer;
}

}  // namespace heavesim
