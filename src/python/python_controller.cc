#include "python/python_controller.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "control/command_limit.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace heavesim {
namespace {

/// What the Python callable reads: the position loop's input in the built-in
/// controllers' units (motor-shaft radians), plus W(k-1) and the bounds every command
/// meets, which a C++ controller keeps in its CommandMemory and ControlLimits.
struct ControlInput {
  double time_s = 0.0;
  double period_s = 0.0;
  double motor_angle_rad = 0.0;
  double motor_speed_rad_s = 0.0;
  bool drive_saturated = false;
  double projection = 1.0;
  py::array_t<double> reference_rad;  // theta_r(k .. k+Np), a read-only copy
  double previous_command_rad_s = 0.0;  // W(k-1) as the built-in controllers take it
  double speed_bound_rad_s = 0.0;       // |W| <= this
  double increment_bound_rad_s = 0.0;   // |W - W(k-1)| <= this
};

}  // namespace
}  // namespace heavesim

namespace pybind11::detail {
// a ControlInput made without __init__ raises as every bound class does (python/bindings.h)
template <>
class type_caster<heavesim::ControlInput> : public initialised_caster<heavesim::ControlInput> {};
}  // namespace pybind11::detail

namespace heavesim {
namespace {

std::string FormatDouble(double v) {
  std::ostringstream out;
  out.precision(9);
  out << v;
  return out.str();
}

// what an error calls the callable: its module and qualified name, or its type's
std::string CallableName(const py::object& callable) {
  const py::object named = py::hasattr(callable, "__qualname__") ? callable : py::object(py::type::of(callable));
  std::string name = py::str(named.attr("__qualname__"));
  if (py::hasattr(named, "__module__") && !named.attr("__module__").is_none())
    name = std::string(py::str(named.attr("__module__"))) + "." + name;
  return name;
}

// the callable is released with the GIL held, whichever thread drops the last Model
std::shared_ptr<py::object> HoldWithGil(py::object o) {
  return std::shared_ptr<py::object>(new py::object(std::move(o)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

// an error inside the callback becomes the Python exception it is, never a
// std::runtime_error: Run() would take that for a numerical fault
[[noreturn]] void RaiseTypeError(const std::string& message) {
  PyErr_SetString(PyExc_TypeError, message.c_str());
  throw py::error_already_set();
}

class PythonController final : public PositionController {
 public:
  // a new Data starts its controller afresh, as MakeController does for a C++ one
  PythonController(std::shared_ptr<py::object> callable, std::string name, const ControlLimits& limits)
      : callable_(std::move(callable)), name_(std::move(name)), limits_(limits) {
    Reset();
  }

  void Reset() override {
    memory_ = CommandMemory{};
    py::gil_scoped_acquire gil;
    if (py::hasattr(*callable_, "reset")) callable_->attr("reset")();
  }

  PositionControlOutput Step(const PositionControlInput& in) override {
    if (!InputIsValid(in)) return memory_.Hold();
    memory_.Start(in, limits_);
    double w = 0.0;
    {
      py::gil_scoped_acquire gil;
      ControlInput input;
      input.time_s = in.time_s;
      input.period_s = in.period_s;
      input.motor_angle_rad = in.motor_angle_rad;
      input.motor_speed_rad_s = in.motor_speed_rad_s;
      input.drive_saturated = in.drive_saturated;
      input.projection = in.projection;
      input.reference_rad = py::array_t<double>(in.reference_count);
      std::memcpy(input.reference_rad.mutable_data(), in.reference_rad, sizeof(double) * in.reference_count);
      py::detail::array_proxy(input.reference_rad.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
      input.previous_command_rad_s = memory_.previous_command_rad_s;
      input.speed_bound_rad_s = limits_.speed_bound();
      input.increment_bound_rad_s = limits_.increment_bound();
      const py::object result = (*callable_)(std::move(input));
      if (!py::isinstance<py::float_>(result) && !py::isinstance<py::int_>(result) &&
          !py::hasattr(result, "__float__"))
        RaiseTypeError("Python controller " + name_ +
                       " returns the speed command W(k) as a float (rad/s at the motor), got " +
                       std::string(py::str(py::type::of(result).attr("__name__"))));
      w = PyFloat_AsDouble(result.ptr());
      if (PyErr_Occurred()) throw py::error_already_set();
      // LimitCommand would hold W(k-1) in place of a NaN: a wrong answer without a word
      if (!std::isfinite(w)) {
        PyErr_SetString(PyExc_ValueError, ("Python controller " + name_ + " returned W(k) = " + FormatDouble(w) +
                                           " rad/s at t = " + FormatDouble(in.time_s) +
                                           " s: a speed command must be finite")
                                              .c_str());
        throw py::error_already_set();
      }
    }
    return memory_.Commit(LimitCommand(w, memory_.previous_command_rad_s, limits_), in, SolveInfo{});
  }

  const char* name() const override { return "python"; }

  // the callable's own state through save_state() -> bytes / load_state(bytes)
  void SaveState(StateWriter& out) const override {
    out.Put(memory_);
    py::gil_scoped_acquire gil;
    if (!py::hasattr(*callable_, "save_state") || !py::hasattr(*callable_, "load_state"))
      throw std::runtime_error("a Python controller without save_state() and load_state() cannot be checkpointed");
    const std::string bytes = py::bytes(callable_->attr("save_state")());
    out.PutVector(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
  }
  void LoadState(StateReader& in) override {
    // restored as the struct's bytes (SaveState): its flag's byte must be one a bool has,
    // its last command a speed within the bound the host applies (LimitCommand)
    const CommandMemory memory = in.Get<CommandMemory>();
    unsigned char started;
    std::memcpy(&started, &memory.started, 1);
    if (started > 1)
      throw StateError("checkpoint state: Python controller " + name_ + ": started is " + std::to_string(started) + ", not a flag");
    if (!(std::abs(memory.previous_command_rad_s) <= limits_.speed_bound()))
      throw StateError("checkpoint state: Python controller " + name_ + ": the last command " +
                       FormatDouble(memory.previous_command_rad_s) + " rad/s is beyond its bound " +
                       FormatDouble(limits_.speed_bound()) + " rad/s");
    // NaN until a preview has been seen (control/command_limit.h), else finite
    if (std::isinf(memory.previous_reference_step_rad))
      throw StateError("checkpoint state: Python controller " + name_ + ": the last reference step is infinite");
    std::vector<std::uint8_t> bytes;
    in.GetVector(bytes);
    memory_ = memory;
    py::gil_scoped_acquire gil;
    callable_->attr("load_state")(py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

 private:
  std::shared_ptr<py::object> callable_;
  std::string name_;
  ControlLimits limits_;
  CommandMemory memory_;
};

}  // namespace

ControllerFactory MakePythonControllerFactory(py::object callable) {
  if (std::optional<ControllerFactory> held = MakeHeldCommandFactory(callable)) return *held;
  if (!PyCallable_Check(callable.ptr())) throw py::type_error("controller must be callable: controller(input) -> W");
  std::string name = CallableName(callable);
  std::shared_ptr<py::object> held = HoldWithGil(std::move(callable));
  return [held, name](const ControllerParams& params) -> std::unique_ptr<PositionController> {
    return std::make_unique<PythonController>(held, name, params.limits);
  };
}

void BindController(py::module_& m) {
  py::class_<ControlInput>(m, "ControlInput",
                           "What a Python position loop gets once per control period (motor-shaft units).")
      .def_readonly("time_s", &ControlInput::time_s, "time of this call, s")
      .def_readonly("period_s", &ControlInput::period_s, "T: the time until the next call, s")
      .def_readonly("motor_angle_rad", &ControlInput::motor_angle_rad, "theta_m(k), the measured motor angle, rad")
      .def_readonly("motor_speed_rad_s", &ControlInput::motor_speed_rad_s, "the measured motor speed, rad/s")
      .def_readonly("drive_saturated", &ControlInput::drive_saturated, "True when the drive met its voltage or current limit in the last period")
      .def_readonly("projection", &ControlInput::projection, "c in (0, 1]: 1 when theta is the motor angle itself")
      .def_readonly("reference_rad", &ControlInput::reference_rad, "theta_r(k .. k+Np), the reference over the horizon, rad (a read-only copy)")
      .def_readonly("previous_command_rad_s", &ControlInput::previous_command_rad_s, "W(k-1), the last command, rad/s")
      .def_readonly("speed_bound_rad_s", &ControlInput::speed_bound_rad_s, "|W| <= this, rad/s")
      .def_readonly("increment_bound_rad_s", &ControlInput::increment_bound_rad_s, "|W - W(k-1)| <= this, rad/s");
  m.def(
      "limit_command",
      [](double candidate, double previous, double speed_bound, double increment_bound) {
        ControlLimits limits;
        limits.speed_max_rad_s = speed_bound;
        limits.increment_max_rad_s = increment_bound;
        return LimitCommand(candidate, previous, limits);
      },
      py::arg("candidate"), py::arg("previous"), py::arg("speed_bound"), py::arg("increment_bound"),
      "The command nearest `candidate` within the bounds (src/control/command_limit.h), as the "
      "host applies it to every Python controller's W.");
}

}  // namespace heavesim
