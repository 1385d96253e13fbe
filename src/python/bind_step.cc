// step(), reset() and step_many(): advancing a Data through the one Run of src/sim/step.h
// with the GIL released, one Data or several at once on worker threads.
#include <pybind11/stl.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "python/bindings.h"
#include "sim/step.h"

namespace py = pybind11;

namespace heavesim {
namespace {

long StopStep(const Data& data, long n) {
  return n > std::numeric_limits<long>::max() - data.step() ? std::numeric_limits<long>::max() : data.step() + n;
}

// One Data of a step_many call: what it runs on and how it ended.
struct Lane {
  const PyModel* model = nullptr;
  PyData* data = nullptr;
  RunOutcome outcome;
  std::exception_ptr escaped;
};

// lanes [first, end) of `lanes`, every `stride`-th: each worker takes its share in turn
void RunLanes(std::vector<Lane>& lanes, std::size_t first, std::size_t stride, long n) {
  for (std::size_t i = first; i < lanes.size(); i += stride) {
    Lane& lane = lanes[i];
    try {
      lane.outcome = Run(*lane.model->model, *lane.data->data, nullptr, StopStep(*lane.data->data, n));
    } catch (...) {
      lane.escaped = std::current_exception();
    }
  }
}

py::list StepMany(const py::object& models_arg, const std::vector<PyData*>& datas, long n, int threads) {
  if (n < 0) throw py::value_error("step_many: n must be >= 0, got " + std::to_string(n));
  if (threads < 1) throw py::value_error("step_many: threads must be >= 1, got " + std::to_string(threads));
  // one Model for every Data, or one per Data
  std::vector<const PyModel*> models;
  if (py::isinstance<PyModel>(models_arg)) {
    models.assign(datas.size(), &models_arg.cast<const PyModel&>());
  } else {
    for (const py::handle h : models_arg) models.push_back(&h.cast<const PyModel&>());
    if (models.size() != datas.size())
      throw py::value_error("step_many: " + std::to_string(models.size()) + " models for " +
                            std::to_string(datas.size()) + " Data (give one Model, or one per Data)");
  }
  for (std::size_t i = 0; i < datas.size(); ++i) {
    if (datas[i] == nullptr) throw py::type_error("step_many: datas must hold Data, not None");
    for (std::size_t j = 0; j < i; ++j) {
      if (datas[j] == datas[i])
        throw py::value_error("step_many: the same Data is given twice (at " + std::to_string(j) + " and " +
                              std::to_string(i) + ")");
      // the Data of one Model share its Python controller, which one run at a time calls
      if (models[i]->controller_user && models[j] == models[i])
        throw py::value_error("step_many: Data " + std::to_string(j) + " and " + std::to_string(i) +
                              " share a Model with a Python controller, which one run at a time calls: compile "
                              "a Model per Data");
    }
  }
  std::vector<Lane> lanes(datas.size());
  // every Data held for this call before any steps: the same Data twice, or one in use,
  // raises here with nothing stepped
  std::vector<std::unique_ptr<InUse>> held;
  for (std::size_t i = 0; i < datas.size(); ++i) {
    RequireSameModel(*models[i], *datas[i]);
    // one level of nesting for the call, however many Data it steps
    held.push_back(std::make_unique<InUse>(models[i]->controller_user.get(), datas[i], "step_many", i == 0));
    lanes[i] = {models[i], datas[i], {}, nullptr};
  }
  {
    py::gil_scoped_release release;
    const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(threads), lanes.size());
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(RunLanes, std::ref(lanes), w, workers, n);
    RunLanes(lanes, 0, std::max<std::size_t>(workers, 1), n);
    for (std::thread& t : pool) t.join();
  }
  held.clear();
  py::list out;
  std::exception_ptr first_escaped;
  for (Lane& lane : lanes) {
    if (lane.escaped) {
      lane.data->broken = "an exception came out of the middle of a step of this Data (from its Python controller) "
                          "and left it part-stepped";
      if (!first_escaped) first_escaped = lane.escaped;
      out.append(py::none());
    } else if (lane.outcome.faulted) {
      lane.data->fault = lane.outcome.reason;
      out.append(py::str(lane.outcome.reason));
    } else {
      out.append(py::none());
    }
  }
  if (first_escaped) std::rethrow_exception(first_escaped);
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  return out;
}

}  // namespace

void BindStep(py::module_& m) {
  m.def(
      "step",
      [](const PyModel& model, PyData& data, long n) {
        RequireSameModel(model, data);
        if (n < 0) throw py::value_error("step: n must be >= 0, got " + std::to_string(n));
        InUse use(model.controller_user.get(), &data, "step");
        const RunOutcome outcome = RunReleased(*model.model, data, nullptr, StopStep(*data.data, n));
        if (outcome.faulted) {
          data.fault = outcome.reason;
          RaiseStop(outcome);
        }
      },
      py::arg("model"), py::arg("data"), py::arg("n") = 1,
      "n physics steps through the command line's Run (fault checks and statistics included), "
      "with the GIL released; NumericalFault when the fault policy stops it, RopeParted when the rope parts, "
      "KeyboardInterrupt on Ctrl-C, RuntimeError when the Data (or the Model's Python controller) is in use by "
      "another thread or by the run in progress");

  m.def(
      "reset",
      [](const PyModel& model, PyData& data) {
        RequireSameModel(model, data);
        // a new Data resets the Model's Python controller: not under a run using it
        InUse use(model.controller_user.get(), &data, "reset");
        *data.data = Data(*model.model);
        data.broken.clear();
        data.fault.clear();
      },
      py::arg("model"), py::arg("data"),
      "puts `data` back to the state Data(model) starts from (t = 0, no statistics; a Python controller's "
      "reset() is called), as MuJoCo's mj_resetData; works on a Data left broken by an exception too");

  m.def("step_many", &StepMany, py::arg("models"), py::arg("datas"), py::arg("n") = 1, py::arg("threads") = 2,
        "n physics steps of each Data in `datas` (a list), on `threads` worker threads with the GIL released; "
        "`models` is one Model for all or a list of one per Data. Each Data steps exactly as step() would step "
        "it alone. Returns a list: None for a Data that stepped n steps, else the reason the fault policy (or "
        "the rope parting) stopped it (the reason NumericalFault or RopeParted would carry; the Data stays "
        "where it stopped). An exception of a Python controller is raised after all have run, and leaves its "
        "Data broken as step() does. RuntimeError, before anything steps, for a Data given twice or in use "
        "elsewhere");
}

}  // namespace heavesim
