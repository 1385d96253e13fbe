// Numbers from text, independent of the global locale: std::from_chars reads the C
// format ('.' as the decimal point) whatever std::locale::global or setlocale say, where
// strtod, atof, stod and istream extraction follow LC_NUMERIC or the stream's locale.
#pragma once

#include <charconv>
#include <string_view>
#include <system_error>

namespace heavesim {

/// The whole of `text` as a double (decimal or scientific, "inf", "nan"; a leading '+'
/// is accepted). False, *out untouched, on anything else, including trailing characters.
inline bool ParseDouble(std::string_view text, double* out) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return false;
  *out = v;
  return true;
}

/// The whole of `text` as an int (decimal, optional sign). False on anything else.
inline bool ParseInt(std::string_view text, int* out) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  int v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return false;
  *out = v;
  return true;
}

}  // namespace heavesim
