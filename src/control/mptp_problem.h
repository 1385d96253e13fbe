// The MPTP's condensed QP at one control step (paper Formulas 22-39), written into the
// QpData that both solvers take.
//
// Prediction (Formulas 24-29). With the preview theta_r(k..k+Np) the motor angle is
// predicted directly,
//   theta_m(k+i) = theta_m(k) + T c sum_{j=0}^{i-1} W(k+j),   e_i = theta_m(k+i) - theta_r(k+i)
//   W(k+j) = W(k-1) + sum_{l=0}^{min(j,Nc-1)} dW_l  (+ the tail below for j >= Nc),
// so e = E + Phi dW with Phi(i, l) = T c max(0, i - l): the paper's Phi_k of (29), whose
// entry c~ a~^(i-1-l) b~ equals (i - l) b_k. In kPaperDeviation form the tail is
// W_r(k+j) - W_r(k+Nc-1), i.e. dW~ = 0 after Nc as in (27)-(29), and e equals
// Psi_k theta(k) + Phi_k dW~ of (29) exactly, with the reference speed
// W_r(k+j) = (theta_r(k+j+1) - theta_r(k+j)) / (T c) that makes theta_r obey (24) and
// theta(k) = [theta_m(k) - theta_r(k), W(k-1) - W_r(k-1)] (26). In kHoldSpeed form
// W is held after Nc and no reference speed enters (insensitive to reference noise).
//
// Cost (Formula 31): J = Q sum_{i=1}^{Np} e_i^2 + R sum_{l=0}^{Nc-1} (dW_l - s_l)^2,
// s_l = dW_r,l = W_r(k+l) - W_r(k+l-1) (deviation form: R weighs dW~) or 0 (hold form).
// The paper's second sum runs i = 1..Nc-1, which is empty for its own Nc = 1 and skips
// dW(k); HeaveSim sums l = 0..Nc-1, the moves actually chosen.
// As Formula (38): J = 1/2 dW' H dW + g' dW + constant, H = 2 (Q Phi'Phi + R I),
// g = 2 (Q Phi'E - R s) (the paper's H_k, G_k up to the factor 2 of (38) vs (39)).
//
// Constraints (Formulas 34-37): speed_bounds.h. The paper writes (36) on W~ and gives
// (37) on W ("can be adjusted according to the actual situation"): ControlLimits::mode
// picks.
#pragma once

#include <Eigen/Core>

#include "control/position_controller.h"
#include "control/qp_data.h"
#include "control/speed_bounds.h"

namespace heavesim {

/// What the condensed problem reads at one step (rad, rad/s, s).
struct MptpStep {
  double period_s = 0.01;
  double projection = 1.0;
  double motor_angle_rad = 0.0;
  double previous_command_rad_s = 0.0;  // W(k-1), |W(k-1)| <= Wmax
  double previous_reference_step_rad = 0.0;  // T c W_r(k-1) (CommandMemory); NaN: unknown, W_r(k-1) = W_r(k)
  const double* reference_rad = nullptr;
  int reference_count = 0;  // < Np + 1: the last value is held
};

/// The step of Formulas (29)-(39) from the loop's input and the controller's memory of
/// W(k-1) and W_r(k-1); shared by the exact and the swarm solvers.
inline MptpStep MakeMptpStep(const PositionControlInput& in, double previous_command_rad_s,
                             double previous_reference_step_rad) {
  MptpStep step;
  step.period_s = in.period_s;
  step.projection = in.projection;
  step.motor_angle_rad = in.motor_angle_rad;
  step.previous_command_rad_s = previous_command_rad_s;
  step.previous_reference_step_rad = previous_reference_step_rad;
  step.reference_rad = in.reference_rad;
  step.reference_count = in.reference_count;
  return step;
}

class MptpProblem {
 public:
  /// Allocates for Np and Nc (1 <= Nc <= Np).
  void Setup(const MptpParams& params);
  /// Writes H, g, constant, box and rows of this step into qp, which must be sized
  /// Resize(Nc, Nc - 1). Allocates nothing.
  void Build(const MptpStep& step, const ControlLimits& limits, QpData& qp);

  int prediction_horizon() const { return params_.prediction_horizon; }
  int control_horizon() const { return params_.control_horizon; }
  /// After Build: the free response E (e at dW = 0), Phi and s.
  const Eigen::VectorXd& free_response() const { return free_; }
  const Eigen::MatrixXd& phi() const { return phi_; }
  const Eigen::VectorXd& increment_offset() const { return s_; }

 private:
  MptpParams params_;
  Eigen::VectorXd r_;    // theta_r(k..k+Np), padded: Np + 1
  Eigen::VectorXd dr_;   // theta_r(k+j+1) - theta_r(k+j), j = 0..Np-1
  Eigen::VectorXd free_; // E_i, i = 1..Np
  Eigen::MatrixXd phi_;  // Np x Nc
  Eigen::VectorXd s_;    // Nc
  Eigen::VectorXd wr_;   // W_r(k-1), W_r(k), ..., W_r(k+Nc-1)
};

/// The Nc = 1 QP exactly: -g / H clipped to [x_lower, x_upper] (a convex parabola on an
/// interval). Returns the minimiser.
double SolveScalarQp(const QpData& qp);

}  // namespace heavesim
