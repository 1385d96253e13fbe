// HeldCommand: a position loop whose command is set from Python between steps and read
// by C++ without the GIL, for environments stepped on worker threads (step_many): a
// Python callable would take the GIL once per control period, and threads stepping
// Data side by side would queue for it. It records the loop's last input, so that an
// agent sees what a Python controller would be given.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/command_limit.h"
#include "python/bindings.h"
#include "python/python_controller.h"

namespace py = pybind11;

namespace heavesim {

// shared by the Python object and the controller of each Data of its Model (one run at
// a time: the Model's controller slot, python/bindings.h)
struct HeldState {
  double command_rad_s = 0.0;
  bool seen = false;  // the loop has run once since the Data was made
  PositionControlInput last;
  std::vector<double> reference_rad;
  double previous_command_rad_s = 0.0;
  double speed_bound_rad_s = 0.0, increment_bound_rad_s = 0.0;
};

struct PyHeldCommand {
  std::shared_ptr<HeldState> state = std::make_shared<HeldState>();
};

}  // namespace heavesim

namespace pybind11::detail {
// a HeldCommand made without __init__ raises as every bound class does (python/bindings.h)
template <>
class type_caster<heavesim::PyHeldCommand> : public initialised_caster<heavesim::PyHeldCommand> {};
}  // namespace pybind11::detail

namespace heavesim {
namespace {

class HeldCommandController final : public PositionController {
 public:
  HeldCommandController(std::shared_ptr<HeldState> state, const ControlLimits& limits)
      : state_(std::move(state)), limits_(limits) {
    Reset();
  }
  void Reset() override {
    memory_ = CommandMemory{};
    state_->seen = false;
  }
  PositionControlOutput Step(const PositionControlInput& in) override {
    if (!InputIsValid(in)) return memory_.Hold();
    memory_.Start(in, limits_);
    HeldState& s = *state_;
    s.last = in;
    s.reference_rad.assign(in.reference_rad, in.reference_rad + in.reference_count);
    s.last.reference_rad = nullptr;  // the copy above is what is read
    s.previous_command_rad_s = memory_.previous_command_rad_s;
    s.speed_bound_rad_s = limits_.speed_bound();
    s.increment_bound_rad_s = limits_.increment_bound();
    s.seen = true;
    return memory_.Commit(LimitCommand(s.command_rad_s, memory_.previous_command_rad_s, limits_), in, SolveInfo{});
  }
  const char* name() const override { return "python"; }
  void SaveState(StateWriter&) const override {
    throw std::runtime_error("a HeldCommand position loop cannot be checkpointed (its agent's state is not here)");
  }
  void LoadState(StateReader&) override {
    throw std::runtime_error("a HeldCommand position loop cannot be checkpointed (its agent's state is not here)");
  }

 private:
  std::shared_ptr<HeldState> state_;
  ControlLimits limits_;
  CommandMemory memory_;
};

const HeldState& Seen(const PyHeldCommand& h) {
  if (!h.state->seen) throw py::value_error("HeldCommand: the loop has not run yet (step the Data first)");
  return *h.state;
}

}  // namespace

std::optional<ControllerFactory> MakeHeldCommandFactory(const py::object& controller) {
  if (!py::isinstance<PyHeldCommand>(controller)) return std::nullopt;
  std::shared_ptr<HeldState> state = controller.cast<const PyHeldCommand&>().state;
  return ControllerFactory([state](const ControllerParams& params) -> std::unique_ptr<PositionController> {
    return std::make_unique<HeldCommandController>(state, params.limits);
  });
}

void BindHeldCommand(py::module_& m) {
  py::class_<PyHeldCommand>(
      m, "HeldCommand",
      "A position loop whose speed command W is set from Python (command_rad_s) and held until set again, read "
      "by C++ without the GIL (for Data stepped together by step_many). Give it as Model.from_*(controller=...); "
      "after a step it holds the loop's last input, as a ControlInput would carry it.")
      .def(py::init<>(), "a loop holding W = 0")
      .def_property(
          "command_rad_s", [](const PyHeldCommand& h) { return h.state->command_rad_s; },
          [](PyHeldCommand& h, double w) {
            if (!std::isfinite(w)) throw py::value_error("HeldCommand.command_rad_s must be finite, got " + std::to_string(w));
            h.state->command_rad_s = w;
          },
          "W, rad/s at the motor, from the next control period on (held inside the bounds as any controller's)")
      .def_property_readonly("seen", [](const PyHeldCommand& h) { return h.state->seen; },
                             "True once the loop has run since its Data was made")
      .def_property_readonly("time_s", [](const PyHeldCommand& h) { return Seen(h).last.time_s; },
                             "time of the last call, s")
      .def_property_readonly("period_s", [](const PyHeldCommand& h) { return Seen(h).last.period_s; },
                             "T of the last call, s")
      .def_property_readonly("motor_angle_rad", [](const PyHeldCommand& h) { return Seen(h).last.motor_angle_rad; },
                             "theta_m(k) at the last call, rad")
      .def_property_readonly("motor_speed_rad_s", [](const PyHeldCommand& h) { return Seen(h).last.motor_speed_rad_s; },
                             "the measured motor speed at the last call, rad/s")
      .def_property_readonly("drive_saturated", [](const PyHeldCommand& h) { return Seen(h).last.drive_saturated; },
                             "the drive met its voltage or current limit in the period before the last call")
      .def_property_readonly("reference_rad", [](const PyHeldCommand& h) { return Seen(h).reference_rad; },
                             "theta_r(k .. k+Np) at the last call, rad (a list)")
      .def_property_readonly("previous_command_rad_s",
                             [](const PyHeldCommand& h) { return Seen(h).previous_command_rad_s; },
                             "W(k-1) at the last call, rad/s")
      .def_property_readonly("speed_bound_rad_s", [](const PyHeldCommand& h) { return Seen(h).speed_bound_rad_s; },
                             "|W| <= this, rad/s")
      .def_property_readonly("increment_bound_rad_s",
                             [](const PyHeldCommand& h) { return Seen(h).increment_bound_rad_s; },
                             "|W - W(k-1)| <= this, rad/s");
}

}  // namespace heavesim
