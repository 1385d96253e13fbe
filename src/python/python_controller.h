// A position loop written in Python: a PositionController (src/control) whose Step calls
// a Python callable once per control period, so a controller is prototyped without
// compiling. It plugs in through ControllerParams::external, so the built-in winch
// (drive, sensors, predictor, the host's limit counting) is exactly the one the C++
// controllers run in; the GIL is held only for the call.
//   inputs:  ControlInput (PositionControlInput + W(k-1) and the limits' bounds)
//   outputs: W(k), rad/s at the motor, held inside the bounds as every built-in
//            controller holds its own (LimitCommand, src/control/command_limit.h)
#pragma once

#include <pybind11/pybind11.h>

#include <optional>

#include "control/position_controller.h"

namespace heavesim {

/// A factory for ControllerParams::external that makes one PythonController per Data,
/// each calling `callable`, and calling its reset() (if it has one) as the Data is made.
/// The callable is shared by every Data of the Model it was compiled into: step those
/// one at a time, or compile a Model per concurrent Data.
ControllerFactory MakePythonControllerFactory(pybind11::object callable);

/// ControlInput, limit_command.
void BindController(pybind11::module_& m);

/// The factory of a heavesim.HeldCommand (held_command.cc), nullopt for any other object.
std::optional<ControllerFactory> MakeHeldCommandFactory(const pybind11::object& controller);
/// HeldCommand.
void BindHeldCommand(pybind11::module_& m);

}  // namespace heavesim
