// A benchmark-ready workload for the position loop:
// the controller drives the ideal speed-loop plant theta_m' = W + d, integrated exactly
// for a zero-order-held W (theta_m(k+1) = theta_m(k) + T (W(k) + d)), along the
// heave-like reference theta_r(t) = A sin(w t) with its exact preview theta_r(k..k+Np).
// It measures tracking and per-step solve times; the bench wraps it, e.g.
//   for (auto _ : state) benchmark::DoNotOptimize(RunClosedLoop(*c, ClosedLoopCase{}, 1000));
#pragma once

#include "control/position_controller.h"

namespace heavesim {

struct ClosedLoopCase {
  double period_s = 0.01;          // T
  double amplitude_rad = 0.5;      // A: 0.5 m of heave on the default r / G = 1 m drum
  double omega_rad_s = 0.830;      // the paper's wave at U = 8 m/s (docs/paper-notes.md)
  double projection = 1.0;         // c handed to the controller
  double disturbance_rad_s = 0.0;  // d, a constant speed error of the speed loop
  int preview_points = 21;         // Np + 1
};

struct ClosedLoopResult {
  int steps = 0;
  double rms_error_rad = 0.0;        // theta_r(k) - theta_m(k), after the first wave period
  double max_abs_error_rad = 0.0;    // likewise
  double max_abs_speed_rad_s = 0.0;  // max |W|
  double max_abs_increment_rad_s = 0.0;
  double mean_solve_time_s = 0.0;    // SolveInfo.solve_time_s
  double max_solve_time_s = 0.0;
  int worst_status = 1;              // the smallest SolveInfo.status seen
};

/// Resets the controller and runs `steps` control periods. Allocates the preview
/// buffer once; the steps themselves allocate nothing.
ClosedLoopResult RunClosedLoop(PositionController& controller, const ClosedLoopCase& c, int steps);

}  // namespace heavesim
