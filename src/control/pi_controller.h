// PI position loop, the paper's first baseline (Section 5):
//   e(k) = theta_r(k) - theta_m(k)                                  (Formula 17)
//   W(k) = Kp e(k) + Ki I(k),   I(k) = I(k-1) + T e(k)
// then limited to |W| <= Wmax and |W - W(k-1)| <= dWmax (Formula 37). Anti-windup by
// conditional integration: when the limited W differs from the unlimited one and the
// error pushes further into that limit, I is not advanced. Error-based, as in the
// paper: only theta_r(k) is read, not the preview.
#pragma once

#include "control/command_limit.h"
#include "control/position_controller.h"

namespace heavesim {

class PiController final : public PositionController {
 public:
  PiController(const PiGains& gains, const ControlLimits& limits);
  void Reset() override;
  PositionControlOutput Step(const PositionControlInput& in) override;
  const char* name() const override { return "pi"; }

  double integral_rad_s() const { return integral_; }
  void SaveState(StateWriter& out) const override {
    out.Put(integral_);
    memory_.Save(out);
  }
  void LoadState(StateReader& in) override {
    const double integral = in.Get<double>();
    if (!std::isfinite(integral)) throw StateError("checkpoint state: the PI controller's integral is not finite");
    memory_.Load(in);
    integral_ = integral;
  }

 private:
  PiGains gains_;
  ControlLimits limits_;
  double integral_ = 0.0;  // I(k), rad.s
  CommandMemory memory_;
};

}  // namespace heavesim
