// Linear ADRC position loop, the paper's second baseline (Gao 2003, "Scaling and
// bandwidth-parameterization based controller tuning"), for the first-order plant
//   theta_m' = b0 W + f,   f the total disturbance (speed-loop lag, load, model error)
// b0 = 1: W is the plant's input speed, and theta_m' = W when the speed loop is ideal.
// Extended state observer of x = (theta_m, f), discretised exactly for a zero-order
// held W and f (Miklosovic, Radke & Gao 2006, current-estimator form), both observer
// poles at z = beta = exp(-w_o T):
//   correct  z = zbar + [1 - beta^2, (1 - beta)^2 / T] (theta_m(k) - zbar_1)
//   control  W = (w_c (theta_r(k) - z_1) - z_2) / b0, limited as Formula (37)
//   predict  zbar_1 = z_1 + T z_2 + T b0 W,  zbar_2 = z_2     (W: the limited one)
// With f estimated, theta_m(k+1) = theta_m(k) + w_c T (theta_r - theta_m): one pole at
// 1 - w_c T (0.8 at the defaults; exp(-w_c T) = 0.82). Only theta_r(k) is read.
#pragma once

#include "control/command_limit.h"
#include "control/position_controller.h"

namespace heavesim {

class AdrcController final : public PositionController {
 public:
  AdrcController(const AdrcGains& gains, const ControlLimits& limits);
  void Reset() override;
  PositionControlOutput Step(const PositionControlInput& in) override;
  const char* name() const override { return "adrc"; }

  /// The estimate of f after the last correction, rad/s.
  double disturbance_estimate_rad_s() const { return z2_; }
  void SaveState(StateWriter& out) const override {
    out.Put(z1_);
    out.Put(z2_);
    out.Put(memory_);
  }
  void LoadState(StateReader& in) override {
    in.Get(z1_);
    in.Get(z2_);
    in.Get(memory_);
  }

 private:
  AdrcGains gains_;
  ControlLimits limits_;
  double z1_ = 0.0, z2_ = 0.0;  // predicted (theta_m, f) for the next call
  CommandMemory memory_;
};

}  // namespace heavesim
