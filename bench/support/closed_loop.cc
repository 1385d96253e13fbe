#include "bench/support/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/types.h"

namespace heavesim {

ClosedLoopResult RunClosedLoop(PositionController& controller, const ClosedLoopCase& c, int steps) {
  controller.Reset();
  std::vector<double> preview(std::max(c.preview_points, 1));
  auto reference = [&](int k) { return c.amplitude_rad * std::sin(c.omega_rad_s * k * c.period_s); };
  // error statistics start after one wave period (the start-up transient)
  const int settle = static_cast<int>(std::ceil(2.0 * kPi / c.omega_rad_s / c.period_s));

  ClosedLoopResult r;
  double theta = 0.0, sum_e2 = 0.0, sum_time = 0.0;
  int counted = 0;
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < static_cast<int>(preview.size()); ++i) preview[i] = reference(k + i);
    PositionControlInput in;
    in.time_s = k * c.period_s;
    in.period_s = c.period_s;
    in.motor_angle_rad = theta;
    in.projection = c.projection;
    in.reference_rad = preview.data();
    in.reference_count = static_cast<int>(preview.size());
    const PositionControlOutput out = controller.Step(in);

    if (k >= settle) {
      const double e = preview[0] - theta;
      sum_e2 += e * e;
      r.max_abs_error_rad = std::max(r.max_abs_error_rad, std::abs(e));
      ++counted;
    }
    r.max_abs_speed_rad_s = std::max(r.max_abs_speed_rad_s, std::abs(out.speed_command_rad_s));
    r.max_abs_increment_rad_s = std::max(r.max_abs_increment_rad_s, std::abs(out.increment_rad_s));
    r.max_solve_time_s = std::max(r.max_solve_time_s, out.info.solve_time_s);
    r.worst_status = std::min(r.worst_status, out.info.status);
    sum_time += out.info.solve_time_s;
    // the plant over one period, exact for a held W
    theta += c.period_s * (out.speed_command_rad_s + c.disturbance_rad_s);
  }
  r.steps = steps;
  r.rms_error_rad = counted > 0 ? std::sqrt(sum_e2 / counted) : 0.0;
  r.mean_solve_time_s = steps > 0 ? sum_time / steps : 0.0;
  return r;
}

}  // namespace heavesim
