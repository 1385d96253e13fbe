// Run with the GIL released, and Ctrl-C still heard. Python's own SIGINT handler only
// sets a flag that PyErr_CheckSignals turns into KeyboardInterrupt, with the GIL held,
// on the main thread, and a Python controller's call would take it in the middle of a
// step. So while the main thread runs, SIGINT only notes itself here; every kSignalCheck
// of wall time, between whole steps, the loop hands a noted SIGINT back to Python
// (PyErr_SetInterrupt) and takes the GIL to run the handlers.
#include <pybind11/pybind11.h>
#include <pythread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <exception>

#include "python/bindings.h"

namespace py = pybind11;

namespace heavesim {
namespace {

// well inside the 50 ms a user waits at most for Ctrl-C (docs/python.md)
constexpr std::chrono::milliseconds kSignalCheck{20};

unsigned long g_main_thread = 0;  // Python's main thread (PyThread_get_thread_ident)
std::atomic<bool> g_sigint{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void NoteSigint(int) { g_sigint.store(true, std::memory_order_relaxed); }

// SIGINT to g_sigint for a scope of the main thread, where Python's handler has it (not
// where a user set SIG_DFL or SIG_IGN, nor inside a run that did this already)
class SigintNoted {
 public:
  SigintNoted() {
    if (PyThread_get_thread_ident() != g_main_thread) return;
    struct sigaction current {};
    if (sigaction(SIGINT, nullptr, &current) != 0) return;
    if ((current.sa_flags & SA_SIGINFO) || current.sa_handler == SIG_DFL || current.sa_handler == SIG_IGN ||
        current.sa_handler == NoteSigint)
      return;
    struct sigaction noted = current;
    noted.sa_handler = NoteSigint;
    if (sigaction(SIGINT, &noted, &python_) == 0) installed_ = true;
  }
  ~SigintNoted() { Restore(); }
  SigintNoted(const SigintNoted&) = delete;
  SigintNoted& operator=(const SigintNoted&) = delete;

  // Python's handler back, and a SIGINT noted meanwhile delivered to it (async-signal-
  // safe, no GIL needed): Python raises it at its next check
  void Restore() {
    if (installed_) sigaction(SIGINT, &python_, nullptr);
    installed_ = false;
    if (g_sigint.exchange(false, std::memory_order_relaxed)) PyErr_SetInterrupt();
  }

 private:
  struct sigaction python_ {};
  bool installed_ = false;
};

// passes everything to the caller's observer and, between whole steps, looks for signals
class SignalWatch final : public RunObserver {
 public:
  using Clock = std::chrono::steady_clock;
  struct Interrupted {};  // not a std::exception: nothing between here and RunReleased takes it

  SignalWatch(RunObserver* inner, SigintNoted& sigint)
      : inner_(inner), sigint_(sigint), next_check_(Clock::now() + kSignalCheck) {}

  void OnStep(const Model& model, const Data& data) override {
    if (inner_) inner_->OnStep(model, data);
    const Clock::time_point now = Clock::now();
    if (now < next_check_) return;
    next_check_ = now + kSignalCheck;
    if (g_sigint.load(std::memory_order_relaxed)) sigint_.Restore();
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Interrupted{};
  }
  void OnOutput(const Model& model, const Data& data, const SimSample& s) override {
    if (inner_) inner_->OnOutput(model, data, s);
  }
  SampleParts sample_parts() const override { return inner_ ? inner_->sample_parts() : SampleParts::kAll; }

 private:
  RunObserver* inner_;
  SigintNoted& sigint_;
  Clock::time_point next_check_;
};

}  // namespace

void NoteMainThread() {
  g_main_thread = py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

RunOutcome RunReleased(const Model& model, PyData& data, RunObserver* observer, long stop_step) {
  RunOutcome outcome;
  bool interrupted = false;
  std::exception_ptr escaped;
  {
    SigintNoted sigint;
    SignalWatch watch(observer, sigint);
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
    data.broken = "an exception came out of the middle of a step of this Data (from its Python controller) "
                  "and left it part-stepped";
    std::rethrow_exception(escaped);
  }
  if (interrupted) throw py::error_already_set();  // the handler's exception, set by PyErr_CheckSignals
  return outcome;
}

}  // namespace heavesim
