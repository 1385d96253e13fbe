// The checks every bound object passes before C++ reads it: made by __init__, and not in
// use by another thread or, for a step, by the run in progress.
#include <string>

#include "python/bindings.h"

namespace py = pybind11;

namespace heavesim {
namespace {

// steps nested in one thread: a controller may step a Data of another Model, whose
// controller may step another; past this the C stack, not the user, would decide
constexpr int kMaxNestedSteps = 8;
thread_local int t_nested_steps = 0;

[[noreturn]] void RaiseInUse(const std::string& message) {
  PyErr_SetString(PyExc_RuntimeError, message.c_str());
  throw py::error_already_set();
}

}  // namespace

void RequireInitialised(py::handle self, const std::type_info& type) {
  const py::detail::type_info* info = py::detail::get_type_info(type);
  if (info == nullptr || !self || !PyObject_TypeCheck(self.ptr(), info->type)) return;
  auto* inst = reinterpret_cast<py::detail::instance*>(self.ptr());
  const py::detail::value_and_holder vh = inst->get_value_and_holder(info, false);
  if (vh && vh.holder_constructed()) return;
  const std::string name = Py_TYPE(self.ptr())->tp_name;
  throw py::type_error(name + " object was created without __init__ (" + name +
                       ".__new__ alone): it holds no state; make one with its constructor");
}

void RequireNotInUseElsewhere(const PyData& data) {
  const std::thread::id user = data.user->load(std::memory_order_acquire);
  if (user != std::thread::id() && user != std::this_thread::get_id())
    RaiseInUse("this Data is in use by another thread (being stepped or restored there): a Data is used by "
               "one thread at a time; give each thread its own Data (Data(model) or data.copy())");
}

InUse::InUse(UserSlot* controller_user, PyData* data, const char* what, bool nests) : nests_(nests) {
  const std::thread::id self = std::this_thread::get_id();
  if (nests && t_nested_steps >= kMaxNestedSteps)
    RaiseInUse(std::string(what) + ": steps nested " + std::to_string(t_nested_steps) +
               " deep (a controller stepping a Data from inside its own call); at most " +
               std::to_string(kMaxNestedSteps));
  if (data != nullptr && !data->broken.empty() && std::string(what) != "restore" &&
      std::string(what) != "reset")
    RaiseInUse(std::string(what) + ": " + data->broken +
               "; restore() a state save() gave, or make a new Data");
  if (data != nullptr) {
    std::thread::id none;
    if (!data->user->compare_exchange_strong(none, self, std::memory_order_acq_rel)) {
      if (none == self)
        RaiseInUse(std::string(what) + ": this Data is being stepped already, by the run in progress on this "
                   "thread (re-entrant: a controller stepping the Data it is called for); step a copy() instead");
      RaiseInUse(std::string(what) + ": this Data is in use by another thread; a Data is used by one thread at "
                 "a time (give each thread its own Data)");
    }
    data_slot_ = data->user.get();
  }
  if (controller_user) {
    std::thread::id none;
    if (!controller_user->compare_exchange_strong(none, self, std::memory_order_acq_rel)) {
      if (data_slot_) data_slot_->store(std::thread::id(), std::memory_order_release);
      if (none == self)
        RaiseInUse(std::string(what) + ": this Model's Python controller is being called by the run in progress "
                   "on this thread (re-entrant: a controller stepping a Data of its own Model); compile another "
                   "Model for a run inside a controller");
      RaiseInUse(std::string(what) + ": this Model's Python controller is in use by a run on another thread; "
                 "one run at a time calls a Python controller (compile a Model per thread)");
    }
    controller_slot_ = controller_user;
  }
  if (nests_) ++t_nested_steps;
}

InUse::~InUse() {
  if (nests_) --t_nested_steps;
  if (controller_slot_) controller_slot_->store(std::thread::id(), std::memory_order_release);
  if (data_slot_) data_slot_->store(std::thread::id(), std::memory_order_release);
}

}  // namespace heavesim
