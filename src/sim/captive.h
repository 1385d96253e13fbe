// `heavesim forces`: the captive test. The hull is held at its equilibrium pose while
// the waves pass; the wave-induced part of the hull force model (total minus still
// water) is written against time, and its amplitudes are summarised.
#pragma once

#include "scenario/scenario.h"
#include "sim/output.h"

namespace heavesim {

struct CaptiveResult {
  int exit_code = 0;  // as run's (sim/run.h ExitCodeOf); amplitudes only for 0
  // first-harmonic amplitudes at the wave frequency (regular sea), else sqrt(2) * std;
  // order: Fx, Fy, Fz (N), Mx, My, Mz (N m)
  double amplitude[6] = {0, 0, 0, 0, 0, 0};
  double closed_form_heave_amplitude_N = 0.0;  // exact linear FK on a box bottom (regular sea)
};

/// Writes DIR/forces.csv and DIR/summary.json; a run stopped by a fault keeps the rows up
/// to the fault, and its summary says failed, why and when (no amplitudes).
CaptiveResult RunCaptiveTest(const Scenario& scenario, const std::string& out_dir);

}  // namespace heavesim
