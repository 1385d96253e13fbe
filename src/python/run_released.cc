// Run with the GIL released, and Ctrl-C still heard: Python's own handler only sets a
// flag that PyErr_CheckSignals turns into the exception, and only with the GIL held on
// the main thread, so the loop takes the GIL to look every kSignalCheck of wall time.
#include <chrono>
#include <exception>

#include "python/bindings.h"

namespace py = pybind11;

namespace heavesim {
namespace {

// well inside the 50 ms a user waits at most for Ctrl-C (docs/python.md)
constexpr std::chrono::milliseconds kSignalCheck{20};

// passes everything to the caller's observer and, between whole steps, looks for signals
class SignalWatch final : public RunObserver {
 public:
  using Clock = std::chrono::steady_clock;
  struct Interrupted {};  // not a std::exception: nothing between here and RunReleased takes it

  explicit SignalWatch(RunObserver* inner) : inner_(inner), next_check_(Clock::now() + kSignalCheck) {}

  void OnStep(const Model& model, const Data& data) override {
    if (inner_) inner_->OnStep(model, data);
    const Clock::time_point now = Clock::now();
    if (now < next_check_) return;
    next_check_ = now + kSignalCheck;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Interrupted{};
  }
  void OnOutput(const Model& model, const Data& data, const SimSample& s) override {
    if (inner_) inner_->OnOutput(model, data, s);
  }
  SampleParts sample_parts() const override { return inner_ ? inner_->sample_parts() : SampleParts::kAll; }

 private:
  RunObserver* inner_;
  Clock::time_point next_check_;
};

}  // namespace

RunOutcome RunReleased(const Model& model, PyData& data, RunObserver* observer, long stop_step) {
  SignalWatch watch(observer);
  RunOutcome outcome;
  bool interrupted = false;
  std::exception_ptr escaped;
  {
    py::gil_scoped_release release;
    try {
      outcome = Run(model, *data.data, &watch, stop_step);
    } catch (const SignalWatch::Interrupted&) {
      // OnStep comes after the step's statistics and before its output row, which the
      // next Run of this Data writes first (sim/step.h): the Data is a whole step's
      interrupted = true;
    } catch (...) {
      escaped = std::current_exception();
    }
  }
  if (escaped) {
    // the blocks before the throw have stepped and those after have not: stepping on
    // from here would be a run no scenario describes
    data.broken = "an exception came out of the middle of a step of this Data (from its Python controller, or "
                  "Ctrl-C during that controller's call) and left it part-stepped";
    std::rethrow_exception(escaped);
  }
  if (interrupted) throw py::error_already_set();  // the handler's exception, set by PyErr_CheckSignals
  return outcome;
}

}  // namespace heavesim
