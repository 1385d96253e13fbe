// Model: loading (validated exactly as the command line's files, errors raised as
// heavesim.ScenarioError), the optional Python position loop, and what a Model says
// about itself.
#include <pybind11/stl.h>

#include <utility>

#include "drive/winch.h"
#include "python/bindings.h"
#include "python/python_controller.h"
#include "sim/recorder.h"

namespace py = pybind11;

namespace heavesim {
namespace {

py::handle g_scenario_error, g_numerical_fault, g_rope_parted;  // made once by BindErrors, never freed

py::list DiagnosticList(const std::vector<Diagnostic>& diagnostics) {
  py::list out;
  for (const Diagnostic& d : diagnostics) out.append(py::cast(d));
  return out;
}

// a loaded scenario compiled into a Model, with `controller` as its position loop
PyModel Compile(ScenarioLoad load, py::object controller) {
  if (!load.ok()) RaiseScenarioError(load.errors);
  Scenario scenario = std::move(*load.scenario);
  CompileOptions options;
  const bool python_controller = !controller.is_none();
  if (python_controller) {
    if (scenario.control.mode != WinchMode::kBuiltin)
      throw py::value_error(
          "a Python controller is the position loop of HeaveSim's drive: the scenario needs "
          "control.controller set to pi, adrc, mptp, pso-mptp or mpc (whose limits it keeps), not none or a plugin");
    scenario.control.controller.external =
        std::make_shared<const ControllerFactory>(MakePythonControllerFactory(std::move(controller)));
    // the oracle's closed-loop passes (sim/oracle_record.h) each run the controller, on
    // threads of their own: with one callable shared by them they would interleave its
    // calls and its state, so a Python controller has them run one after the other
    if (scenario.predict.kind == PredictorKind::kOracle && scenario.predict.oracle_record == OracleRecord::kClosedLoop)
      options.concurrent_passive = false;
  }
  std::shared_ptr<const Model> model;
  {
    // the passive pre-run of a driven scenario is a whole run: let other threads go on
    py::gil_scoped_release release;
    model = CompileModel(scenario, options);
  }
  PyModel out{std::move(model), nullptr};
  if (python_controller) out.controller_user = std::make_shared<UserSlot>();
  return out;
}

const Scenario& S(const PyModel& m) { return m.model->scenario; }

}  // namespace

void RaiseScenarioError(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.Format();
  }
  py::object error = py::reinterpret_borrow<py::object>(g_scenario_error)(text);
  error.attr("diagnostics") = DiagnosticList(diagnostics);
  const Diagnostic first = diagnostics.empty() ? Diagnostic{} : diagnostics.front();
  error.attr("file") = first.file;
  error.attr("line") = first.line;
  error.attr("column") = first.column;
  error.attr("key") = first.key;
  error.attr("message") = first.message;
  PyErr_SetObject(g_scenario_error.ptr(), error.ptr());
  throw py::error_already_set();
}

void RaiseNumericalFault(const std::string& reason, py::object result) {
  py::object error = py::reinterpret_borrow<py::object>(g_numerical_fault)(reason);
  error.attr("reason") = reason;
  error.attr("result") = std::move(result);
  PyErr_SetObject(g_numerical_fault.ptr(), error.ptr());
  throw py::error_already_set();
}

void RaiseStop(const RunOutcome& outcome, py::object result) {
  if (!outcome.rope_parted) RaiseNumericalFault(outcome.reason, std::move(result));
  py::object error = py::reinterpret_borrow<py::object>(g_rope_parted)(outcome.reason);
  error.attr("reason") = outcome.reason;
  error.attr("time_s") = outcome.stop_time_s;
  error.attr("tension_N") = outcome.tension_N;
  error.attr("result") = std::move(result);
  PyErr_SetObject(g_rope_parted.ptr(), error.ptr());
  throw py::error_already_set();
}

void BindErrors(py::module_& m) {
  g_scenario_error = PyErr_NewExceptionWithDoc(
      "heavesim.ScenarioError",
      "A scenario that does not validate: .diagnostics (every problem), and .file, .line, .column, "
      ".key, .message of the first; str() is the command line's FILE:LINE:COLUMN: KEY: message lines.",
      PyExc_ValueError, nullptr);
  g_numerical_fault = PyErr_NewExceptionWithDoc(
      "heavesim.NumericalFault",
      "A run stopped by the fault policy (NaN, inf, tension, stretch, energy): .reason, and .result "
      "for run() (the columns up to the fault).",
      PyExc_RuntimeError, nullptr);
  // a parted rope is an outcome of the physics, not a numerical fault: its own type, so that
  // `except NumericalFault` does not take a lift that failed for a result that blew up
  g_rope_parted = PyErr_NewExceptionWithDoc(
      "heavesim.RopeParted",
      "A run stopped because the rope's tension passed rope.mbl_N (summary.json status rope_parted): "
      ".reason, .time_s, .tension_N, and .result for run() (the columns up to the parting).",
      PyExc_RuntimeError, nullptr);
  m.attr("ScenarioError") = g_scenario_error;
  m.attr("RopeParted") = g_rope_parted;
  m.attr("NumericalFault") = g_numerical_fault;

  py::class_<Diagnostic>(m, "Diagnostic", "One problem in a scenario (line and column count from 1).")
      .def_readonly("file", &Diagnostic::file, "the scenario file")
      .def_readonly("line", &Diagnostic::line, "line, from 1")
      .def_readonly("column", &Diagnostic::column, "column, from 1")
      .def_readonly("key", &Diagnostic::key, "the key's dotted path (rope.length_m)")
      .def_readonly("message", &Diagnostic::message, "what is wrong")
      .def("__str__", &Diagnostic::Format, "FILE:LINE:COLUMN: KEY: message, as heavesim validate prints it")
      .def("__repr__", [](const Diagnostic& d) { return "<Diagnostic " + d.Format() + ">"; });
}

void RequireSameModel(const PyModel& model, const PyData& data) {
  if (model.model != data.model) throw py::value_error("this Data was made from another Model");
}

void BindModel(py::module_& m) {
  py::class_<PyModel>(m, "Model",
                      "A compiled scenario: never changes while it runs; one Model serves many Data. "
                      "Make one with Model.from_yaml or Model.from_dict.")
      .def_static(
          "_from_yaml",
          [](const std::string& path, const std::vector<std::string>& overrides, py::object controller) {
            return Compile(LoadScenario(path, overrides), std::move(controller));
          },
          py::arg("path"), py::arg("overrides"), py::arg("controller"),
          "the compiled scenario file `path` (Model.from_yaml's C++ side: overrides as a.b=v strings)")
      .def_static(
          "_from_text",
          [](const std::string& text, const std::string& virtual_path, const std::vector<std::string>& overrides,
             py::object controller) {
            return Compile(LoadScenarioFromString(text, virtual_path, overrides), std::move(controller));
          },
          py::arg("text"), py::arg("virtual_path"), py::arg("overrides"), py::arg("controller"),
          "the compiled scenario `text`, named `virtual_path` in errors (Model.from_dict's C++ side)")
      .def_property_readonly("name", [](const PyModel& m) { return S(m).name; }, "the scenario's name")
      .def_property_readonly("source_path", [](const PyModel& m) { return S(m).source_path; },
                             "the scenario file it was loaded from (\"<dict>\" for from_dict)")
      .def_property_readonly("content_hash", [](const PyModel& m) { return S(m).content_hash; },
                             "hash of the resolved scenario (summary.json's scenario_hash)")
      .def_property_readonly("resolved_yaml", [](const PyModel& m) { return S(m).resolved_yaml; },
                             "the merged scenario text (extends and overrides applied)")
      .def_property_readonly("seed", [](const PyModel& m) { return S(m).seed; }, "the scenario's seed (sea and sensors)")
      .def_property_readonly("duration_s", [](const PyModel& m) { return S(m).duration_s; }, "the run's length, s")
      .def_property_readonly("physics_dt_s", [](const PyModel& m) { return m.model->rates.physics_dt_s; },
                             "the physics step, s")
      .def_property_readonly("total_steps", [](const PyModel& m) { return m.model->rates.total_steps; },
                             "physics steps in duration_s")
      .def_property_readonly("control_period_s", [](const PyModel& m) { return S(m).control.period_s; },
                             "the position loop's period T, s")
      .def_property_readonly("control_every", [](const PyModel& m) { return m.model->rates.control_every; },
                             "physics steps per control period")
      .def_property_readonly("output_every", [](const PyModel& m) { return m.model->rates.output_every; },
                             "physics steps per output row (run())")
      .def_property_readonly("driven", [](const PyModel& m) { return m.model->driven; },
                             "a drive or a plugin moves the winch (else the pay-out profile)")
      .def_property_readonly("controller",
                             [](const PyModel& m) -> std::string {
                               const ControlParams& c = S(m).control;
                               if (c.mode == WinchMode::kPassive) return "none";
                               if (c.mode == WinchMode::kPlugin) return "plugin";
                               if (c.controller.external) return "python";
                               return ControllerKindName(c.controller.kind);
                             },
                             "the position loop: none (passive), plugin, python, or a built-in kind (pi, adrc, ...)")
      .def_property_readonly("rope_per_motor_rad",
                             [](const PyModel& m) { return RopePerMotorRadian(S(m).drive.winch); },
                             "r / G: metres of rope per radian of the motor shaft (the drive's drum and gearbox)")
      .def_property_readonly("speed_bound_mps",
                             [](const PyModel& m) {
                               return S(m).control.controller.limits.speed_bound() * RopePerMotorRadian(S(m).drive.winch);
                             },
                             "|W| every command meets, as rope speed")
      .def_property_readonly("increment_bound_mps",
                             [](const PyModel& m) {
                               return S(m).control.controller.limits.increment_bound() *
                                      RopePerMotorRadian(S(m).drive.winch);
                             },
                             "|dW| per control period every command meets, as rope speed")
      .def_property_readonly("passive_load_error_std_m",
                             [](const PyModel& m) -> py::object {
                               if (!m.model->passive) return py::none();
                               return py::float_(m.model->passive->stats().load_error_m.stddev());
                             },
                             "std(h) of Formula 41 from the passive pre-run (driven runs; None otherwise)")
      .def_property_readonly("body_names", [](const PyModel&) { return BodyNames(); },
                             "the names Data.body takes")
      .def_property_readonly("site_names", [](const PyModel&) { return SiteNames(); },
                             "the names Data.site takes")
      .def("__repr__", [](const PyModel& m) {
        return "<heavesim.Model '" + S(m).name + "' " + std::to_string(S(m).duration_s) + " s>";
      });
  m.def("timeseries_columns", &TimeseriesColumns, "the leading columns of timeseries.csv, as the command line writes them");
}

}  // namespace heavesim
