// Shared by the tests of src/control: the ideal first-order plant theta' = W + d,
// integrated exactly for a zero-order-held W, driven by a controller along a reference
// with its exact preview; and random MPTP problems for the solver tests.
#pragma once

#include <functional>
#include <vector>

#include "control/mptp_problem.h"
#include "common/random.h"
#include "control/position_controller.h"

namespace heavesim::control_test {

struct Trace {
  std::vector<double> time_s, theta_rad, reference_rad, command_rad_s, increment_rad_s;
  std::vector<SolveInfo> info;
};

/// Runs `steps` periods from rest; reference(t) is sampled at k T for the preview.
inline Trace RunPlant(PositionController& c, const std::function<double(double)>& reference,
                      double period_s, int steps, double disturbance_rad_s = 0.0,
                      int preview_points = 21, double projection = 1.0) {
  Trace tr;
  std::vector<double> preview(preview_points);
  double theta = 0.0;
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < preview_points; ++i) preview[i] = reference((k + i) * period_s);
    PositionControlInput in;
    in.time_s = k * period_s;
    in.period_s = period_s;
    in.motor_angle_rad = theta;
    in.projection = projection;
    in.reference_rad = preview.data();
    in.reference_count = preview_points;
    const PositionControlOutput out = c.Step(in);
    tr.time_s.push_back(in.time_s);
    tr.theta_rad.push_back(theta);
    tr.reference_rad.push_back(preview[0]);
    tr.command_rad_s.push_back(out.speed_command_rad_s);
    tr.increment_rad_s.push_back(out.increment_rad_s);
    tr.info.push_back(out.info);
    theta += period_s * (out.speed_command_rad_s + disturbance_rad_s);
  }
  return tr;
}

/// The first time after which |theta_r - theta_m| stays within `band` to the end.
inline double SettlingTime(const Trace& tr, double band) {
  double t = tr.time_s.front();
  for (size_t k = 0; k < tr.time_s.size(); ++k) {
    if (std::abs(tr.reference_rad[k] - tr.theta_rad[k]) > band) {
      t = k + 1 < tr.time_s.size() ? tr.time_s[k + 1] : 1e300;
    }
  }
  return t;
}

/// A random MPTP step: reference = offset + speed t + acceleration t^2 / 2 + noise,
/// motor angle near it, random W(k-1), c and (if tight) small limits so that the
/// constraints bind often.
struct RandomMptp {
  std::vector<double> reference;
  MptpStep step;
  ControlLimits limits;
};
inline RandomMptp MakeRandomMptp(RandomStream& rng, int np, bool tight) {
  RandomMptp p;
  p.reference.resize(np + 1);
  const double a = rng.Uniform(-1, 1), v = rng.Uniform(-1, 1), acc = rng.Uniform(-5, 5);
  for (int i = 0; i <= np; ++i) {
    const double t = 0.01 * i;
    p.reference[i] = a + v * t + 0.5 * acc * t * t + 0.01 * rng.Uniform(-1, 1);
  }
  p.limits.speed_max_rad_s = tight ? rng.Uniform(0.05, 1.0) : 1.0;
  p.limits.increment_max_rad_s = tight ? rng.Uniform(0.01, 0.3) : 0.5;
  p.step.period_s = 0.01;
  p.step.projection = rng.Uniform(0.2, 1.0);
  p.step.motor_angle_rad = a + 0.1 * rng.Uniform(-1, 1);
  p.step.previous_command_rad_s = p.limits.speed_max_rad_s * rng.Uniform(-1, 1);
  p.step.previous_reference_step_rad = p.reference[0] - (a - 0.01 * v + 0.01 * rng.Uniform(-1, 1));
  p.step.reference_rad = p.reference.data();
  p.step.reference_count = np + 1;
  return p;
}

}  // namespace heavesim::control_test
