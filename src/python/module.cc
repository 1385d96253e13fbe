// PYBIND11_MODULE: the extension heavesim._heavesim, re-exported by heavesim/__init__.py.
#include "python/bindings.h"
#include "python/python_controller.h"

PYBIND11_MODULE(_heavesim, m) {
  m.doc() = "HeaveSim's simulation core: Model, Data, step, run, compare (see heavesim/__init__.py)";
  // the project's version (CMake's project(VERSION)), one place for the CLI and the module
  m.attr("__version__") = HEAVESIM_VERSION;
  heavesim::BindErrors(m);
  heavesim::BindModel(m);
  heavesim::BindViews(m);
  heavesim::BindData(m);
  heavesim::BindStep(m);
  heavesim::BindController(m);
  heavesim::BindHeldCommand(m);
  heavesim::BindRun(m);
}
