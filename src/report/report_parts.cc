// The small pieces of the page's data: base64, the decimation, the lift events.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "report/report_data.h"

namespace heavesim {

std::string Base64Floats(const std::vector<float>& values) {
  static_assert(sizeof(float) == 4, "the page reads Float32Array");
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes(values.size() * 4);
  // x86-64 and the page's typed arrays are both little-endian
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned(bytes[i]) << 16) | (unsigned(bytes[i + 1]) << 8) | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (unsigned(bytes[i]) << 16) | (two ? unsigned(bytes[i + 1]) << 8 : 0u);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(two ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::size_t DecimationStride(const std::vector<double>& time_s, double rate_hz) {
  if (time_s.size() < 2 || !(rate_hz > 0) || !(time_s.back() > time_s.front())) return 1;
  const double row_rate_hz = double(time_s.size() - 1) / (time_s.back() - time_s.front());
  return static_cast<std::size_t>(std::max(1.0, std::floor(row_rate_hz / rate_hz + 1e-9)));
}

std::vector<std::size_t> DecimatedRows(std::size_t row_count, std::size_t stride) {
  std::vector<std::size_t> rows;
  if (row_count == 0) return rows;
  for (std::size_t r = 0; r < row_count; r += std::max<std::size_t>(stride, 1)) rows.push_back(r);
  if (rows.back() != row_count - 1) rows.push_back(row_count - 1);
  return rows;
}

std::vector<LiftEvent> FindLiftEvents(const std::vector<double>& time_s, const std::vector<double>& tension_N,
                                      double threshold_N, double snap_window_s) {
  std::vector<LiftEvent> events;
  bool slack = false;
  std::size_t slack_event = 0, snap_event = 0;
  bool in_snap = false;
  for (std::size_t r = 0; r < time_s.size() && r < tension_N.size(); ++r) {
    const double t = time_s[r], T = tension_N[r];
    if (std::isnan(T)) continue;
    if (in_snap) {
      if (t - events[snap_event].time_s <= snap_window_s)
        events[snap_event].tension_N = std::max(events[snap_event].tension_N, T);
      else
        in_snap = false;
    }
    const bool now_slack = T < threshold_N;
    if (now_slack && !slack) {
      slack_event = events.size();
      events.push_back({LiftEvent::kSlack, t, T, 0.0});
    } else if (!now_slack && slack) {
      events[slack_event].duration_s = t - events[slack_event].time_s;
      snap_event = events.size();
      in_snap = true;
      events.push_back({LiftEvent::kSnap, t, T, 0.0});
    }
    slack = now_slack;
  }
  if (slack) events[slack_event].duration_s = time_s.back() - events[slack_event].time_s;
  return events;
}

}  // namespace heavesim
