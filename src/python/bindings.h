// The Python module _heavesim (pybind11): the Model / Data split of src/sim wrapped, not
// forked (MuJoCo's Python bindings: MjModel, MjData, mj_step releasing the GIL).
// Every stepping goes through sim/step.h's Run, the loop the command line uses.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/data.h"
#include "sim/model.h"
#include "sim/step.h"

namespace heavesim {

/// The thread using a Data (or a Model's Python controller) now; a default id: none.
using UserSlot = std::atomic<std::thread::id>;

/// A compiled Model as Python holds it (shared: every Data keeps its Model alive).
struct PyModel {
  std::shared_ptr<const Model> model;
  // set for a Model with a Python controller: the thread whose run calls it now (the
  // callable is shared by every Data of the Model, so one run at a time calls it)
  std::shared_ptr<UserSlot> controller_user;
};

/// A Data and the Model it was made from.
struct PyData {
  std::shared_ptr<const Model> model;
  std::unique_ptr<Data> data;
  std::shared_ptr<UserSlot> controller_user;  // its Model's
  std::unique_ptr<UserSlot> user = std::make_unique<UserSlot>();  // the thread stepping it now
  // why the state is not a whole step's (an exception out of the middle of a step, a
  // restore that failed part way), so that it is not stepped on; empty: it is
  std::string broken;
  std::string fault;  // the fault that stopped this Data's run (its CE is then no result)
};

/// Raises RuntimeError when another thread is stepping `data` now.
void RequireNotInUseElsewhere(const PyData& data);

/// Holds a Data (and its Model's Python controller, if it has one) for one thread while
/// it steps or restores it: a second user raises RuntimeError, be it another thread or a
/// controller of the run in progress stepping a Data of the same Model (re-entrant). A
/// broken Data raises RuntimeError for everything but "restore".
class InUse {
 public:
  /// `nests`: this hold is one more level of steps nested in this thread (a step inside a
  /// controller's call); step_many's holds of its Data after the first are not
  InUse(UserSlot* controller_user, PyData* data, const char* what, bool nests = true);
  ~InUse();
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  UserSlot* data_slot_ = nullptr;
  UserSlot* controller_slot_ = nullptr;
  bool nests_ = true;
};

/// heavesim.ScenarioError (a ValueError) with .diagnostics, .file, .line, .column, .key,
/// .message of the first, str() the command line's FILE:LINE:COLUMN: KEY: message lines.
[[noreturn]] void RaiseScenarioError(const std::vector<Diagnostic>& diagnostics);
/// heavesim.NumericalFault (a RuntimeError) with .reason; `result` is attached as .result.
[[noreturn]] void RaiseNumericalFault(const std::string& reason, pybind11::object result = pybind11::none());
/// RopeParted for a run that stopped on its rope parting (a physical outcome, not a fault),
/// NumericalFault for any other stop; `result` goes to the exception's .result.
[[noreturn]] void RaiseStop(const RunOutcome& outcome, pybind11::object result = pybind11::none());

/// sim/step.h's Run with the GIL released, looking for signals (Ctrl-C) at least every
/// 20 ms of wall time: a Python signal handler's exception (KeyboardInterrupt) is raised
/// with the Data as it was after its last whole step. An exception from inside a step
/// (a Python controller's) marks the Data broken and comes out as itself.
RunOutcome RunReleased(const Model& model, PyData& data, RunObserver* observer, long stop_step);
/// Records Python's main thread, the one RunReleased takes SIGINT over for (module init).
void NoteMainThread();

/// Raises ValueError when `data` was not made from `model`.
void RequireSameModel(const PyModel& model, const PyData& data);
/// One of the winch plugin's telemetry values by name (the built-in drive's i_d_A, ...),
/// None when the winch has no such channel; and every channel by name (empty when passive).
pybind11::object Telemetry(PyData& data, const char* name);
pybind11::dict TelemetryByName(PyData& data);

/// Raises TypeError when `self` is an instance of the bound class of `type` whose
/// __init__ never ran (`Data.__new__(Data)`): pybind11 would hand out uninitialised memory.
void RequireInitialised(pybind11::handle self, const std::type_info& type);

void BindErrors(pybind11::module_& m);
void BindModel(pybind11::module_& m);
void BindData(pybind11::module_& m);
void BindRun(pybind11::module_& m);
void BindStep(pybind11::module_& m);
void BindViews(pybind11::module_& m);
/// data.body(name), data.site(name), data.rope, data.drive (bind_views.cc).
void BindDataViews(pybind11::class_<PyData>& data);
/// The names data.body and data.site take.
std::vector<std::string> BodyNames();
std::vector<std::string> SiteNames();

}  // namespace heavesim

namespace pybind11::detail {

// every bound class is loaded through this: an instance made without __init__ raises
// instead of reaching the C++ code as the unconstructed memory pybind11 would allocate
template <class T>
class initialised_caster : public type_caster_base<T> {
 public:
  bool load(handle src, bool convert) {
    heavesim::RequireInitialised(src, typeid(T));
    return type_caster_base<T>::load(src, convert);
  }
};

template <>
class type_caster<heavesim::PyModel> : public initialised_caster<heavesim::PyModel> {};

// a Data also refuses a thread other than the one stepping it
template <>
class type_caster<heavesim::PyData> : public initialised_caster<heavesim::PyData> {
 public:
  bool load(handle src, bool convert) {
    if (!initialised_caster<heavesim::PyData>::load(src, convert)) return false;
    if (this->value) heavesim::RequireNotInUseElsewhere(*static_cast<const heavesim::PyData*>(this->value));
    return true;
  }
};

template <>
class type_caster<heavesim::Diagnostic> : public initialised_caster<heavesim::Diagnostic> {};

}  // namespace pybind11::detail
