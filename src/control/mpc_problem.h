// The mpc's condensed QP at one control step: the MPTP's tracking cost (Formulas 31,
// 38) over a model that has the speed loop in it.
//
// Model. The drive does not reach the commanded W at once: its speed loop answers a
// step of reference like a first-order lag (src/drive/speed_loop.h, set-point
// weighting), omega' = (W - omega) / tau, theta' = c omega. Held W over a period T (zero
// order hold), a = e^{-T / tau}:
//   omega(k+1) = a omega(k) + (1 - a) W(k)
//   theta(k+i) = theta(k) + c [tau (1 - a^i) omega(k) + sum_j S(i - j) (W(k+j) - W(k+j-1))]
// with S(m) = T m - tau (1 - a^m), the angle's response to a unit step of W held m
// periods. W(k+j) = W(k-1) + sum_{l <= min(j, Nc-1)} dW_l, so
//   e = theta - theta_r = E + Phi dW,   Phi(i, l) = c S(i - l) (i > l),
//   E_i = theta_m(k) + c [tau (1 - a^i) omega_m(k) + S(i) W(k-1)] - theta_r(k+i).
// tau = 0 gives S(m) = T m: the MPTP of Formula (29) in its hold-speed form.
// Cost: J = Q sum_{i=1..Np} e_i^2 + R sum_l dW_l^2 = 1/2 dW' H dW + g' dW + const,
// H = 2 (Q Phi'Phi + R I), g = 2 Q Phi'E. Constraints: speed_bounds.h, with the drive's
// ramp as an increment cap.
#pragma once

#include <Eigen/Core>

#include "control/position_controller.h"
#include "control/qp_data.h"

namespace heavesim {

struct MpcStep {
  double period_s = 0.01;
  double projection = 1.0;
  double motor_angle_rad = 0.0;
  double motor_speed_rad_s = 0.0;       // omega_m(k), measured
  double previous_command_rad_s = 0.0;  // W(k-1)
  double previous_reference_step_rad = 0.0;  // T c W_r(k-1) (CommandMemory); NaN: unknown
  const double* reference_rad = nullptr;
  int reference_count = 0;  // < Np + 1: the last value is held
};

class MpcProblem {
 public:
  /// Allocates for Np and Nc and tabulates S(m) and tau (1 - a^m) at period T.
  void Setup(const MpcParams& params, double period_s);
  /// Writes H, g, constant, box and rows of this step into qp (sized Resize(Nc, Nc - 1)).
  /// A period other than Setup's retabulates (allocating nothing). Allocates nothing.
  void Build(const MpcStep& step, const ControlLimits& limits, QpData& qp);

  const Eigen::VectorXd& free_response() const { return free_; }
  const Eigen::MatrixXd& phi() const { return phi_; }

 private:
  void Tabulate(double period_s);

  MpcParams params_;
  double period_s_ = 0.0;
  Eigen::VectorXd step_;    // S(m), m = 0..Np
  Eigen::VectorXd coast_;   // tau (1 - a^m), m = 0..Np
  Eigen::VectorXd r_;       // theta_r(k..k+Np), padded
  Eigen::VectorXd free_;    // E_i, i = 1..Np
  Eigen::MatrixXd phi_;     // Np x Nc
  Eigen::VectorXd wr_;      // W_r(k-1), ..., W_r(k+Nc-1)
  Eigen::MatrixXd h_;       // H of the last (c, T)
  double h_projection_ = 0.0, h_period_s_ = 0.0;
};

}  // namespace heavesim
