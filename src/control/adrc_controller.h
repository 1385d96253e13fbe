// Linear ADRC position loop, the paper's second baseline (Gao 2003, "Scaling and
// bandwidth-parameterization based controller tuning"), for the first-order plant
//   theta_m' = b0 W + f,   f the total disturbance (speed-loop lag, load, model error)
// b0 = 1: W is the plant's input speed, and theta_m' = W when the speed loop is ideal.
// Extended state observer of x = (theta_m, f), discretised exactly for a zero-order
// held W and f (Miklosovic, Radke & Gao 2006, current-estimator form), both observer
// poles at z = beta = exp(-w_o T):
//   correct  z = zbar + [1 - beta^2, (1 - beta)^2 / T] (theta_m(k) - zbar_1)
//   control  W = (w_c (theta_r(k) - z_1) + v_2 - z_2) / b0, limited as Formula (37)
//   predict  zbar_1 = z_1 + T z_2 + T b0 W,  zbar_2 = z_2     (W: the limited one)
// With f estimated, theta_m(k+1) = theta_m(k) + w_c T (theta_r - theta_m) + T v_2: one
// pole at 1 - w_c T (0.8 at the defaults; exp(-w_c T) = 0.82). Only theta_r(k) is read.
//
// v_2 is the reference's rate from a linear tracking differentiator (Han's TD in Gao's
// linear form, as the paper's ADRC reference [39] has it): the critically damped
// v'' = w_td^2 (theta_r - v_1) - 2 w_td v', discretised exactly for a held theta_r,
//   v(k+1) - (theta_r(k), 0) = e^{A T} (v(k) - (theta_r(k), 0)),
//   e^{A T} = e^{-w_td T} [[1 + w_td T, T], [-w_td^2 T, 1 - w_td T]].
// Without it (td_bandwidth_radps = 0, the law above with v_2 = 0) the loop is type 1
// for the reference: a sinusoid at w is followed with an error of about w / w_c of it
// (4 % of the wave at the defaults); with it the error shrinks by another factor of
// about 2 w / w_td (tests/control/adrc_test.cc has the exact discrete figures).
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
    out.Put(v1_);
    out.Put(v2_);
    memory_.Save(out);
  }
  void LoadState(StateReader& in) override {
    double z[4];
    for (double& x : z)
      if (!std::isfinite(x = in.Get<double>()))
        throw StateError("checkpoint state: the ADRC's observer or differentiator is not finite");
    memory_.Load(in);
    z1_ = z[0];
    z2_ = z[1];
    v1_ = z[2];
    v2_ = z[3];
  }

 private:
  AdrcGains gains_;
  ControlLimits limits_;
  double z1_ = 0.0, z2_ = 0.0;  // predicted (theta_m, f) for the next call
  double v1_ = 0.0, v2_ = 0.0;  // the tracking differentiator: theta_r and its rate
  CommandMemory memory_;
};

}  // namespace heavesim
