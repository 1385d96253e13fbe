// The analytic spherical pendulum with a moving suspension point and a varying rope
// length: the paper's Formula (9), re-derived (z up, world frame, angles of Formula 4):
//   alpha'' cos(b) - 2 a' b' sin(b) + 2 (L'/L) a' cos(b) = f . e_a / L
//   beta''  + a'^2 sin(b) cos(b)    + 2 (L'/L) b'        = f . e_b / L
// with f = g_vec - A'' (the specific force felt in the frame that translates with the
// boom tip A), e_a = (cos a, 0, sin a) and e_b = (-sin a sin b, -cos b, cos a sin b).
// The paper prints the first rope-speed term as 2 a' L'/L (the cos(b) was lost when it
// divided by L^2 cos b); its second equation agrees with this one.
// Integrated by RK4, independently of Bullet, from a recorded suspension history.
#pragma once

#include <vector>

#include "common/types.h"

namespace heavesim {

struct PendulumState {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double alpha_rate_rad_s = 0.0;
  double beta_rate_rad_s = 0.0;
};

/// What drives the pendulum at one instant.
struct SuspensionInput {
  Vec3 acceleration_mps2 = Vec3::Zero();  // of the suspension point A, world frame
  double length_m = 1.0;
  double length_rate_mps = 0.0;
};

/// d/dt of (alpha, beta, alpha', beta') for a given input; g is gravity's magnitude.
PendulumState PendulumDerivative(const PendulumState& s, const SuspensionInput& in, double g_mps2);

/// One classical RK4 step; the input is linearly interpolated between `start` and `end`.
PendulumState PendulumRk4Step(const PendulumState& s, const SuspensionInput& start,
                              const SuspensionInput& end, double dt_s, double g_mps2);

/// A suspension history at uniform time steps: positions of A and rope lengths, as
/// recorded from an engine run. Accelerations come from second differences of position.
class SuspensionTrack {
 public:
  SuspensionTrack(double dt_s, std::vector<Vec3> boom_tip_m, std::vector<double> rope_length_m);
  int samples() const { return static_cast<int>(boom_tip_.size()); }
  double dt_s() const { return dt_; }
  SuspensionInput At(int k) const;

 private:
  double dt_;
  std::vector<Vec3> boom_tip_;
  std::vector<double> length_;
};

/// Integrates the pendulum along the whole track from `initial`; element k of the
/// result is the state at time k * dt.
std::vector<PendulumState> IntegrateAlong(const SuspensionTrack& track, const PendulumState& initial,
                                          double g_mps2);

/// Formula (10): the load's vertical offset from the straight-down position,
/// Delta Z = L cos(a) cos(b) - L (>= 0 means the load rose, z up).
double SwingHeave(double length_m, double alpha_rad, double beta_rad);

}  // namespace heavesim
