#include "app/tune_command.h"

#include <iostream>

#include "app/output_paths.h"
#include "app/progress.h"
#include "control/position_controller.h"
#include "sim/output.h"

namespace heavesim {

int RunTuneCommand(TuneRequest request, const std::string& seeds_text) {
  constexpr int kExitBadInput = 2;
  ControllerKind kind;
  if (!ParseControllerKind(request.controller, &kind)) {
    std::cerr << "--controller: unknown controller '" << request.controller << "' (pi, adrc, mptp, pso-mptp, mpc)\n";
    return kExitBadInput;
  }
  std::string error;
  const auto seeds = ParseSeedRange(seeds_text, &error);
  if (!seeds) {
    std::cerr << "--seeds: " << error << "\n";
    return kExitBadInput;
  }
  request.seeds = *seeds;
  if (!request.fragment_path.empty()) {
    const std::string fault = OutputFileFault(request.fragment_path);
    if (!fault.empty()) {
      std::cerr << "--out: " << fault << "\n";
      return kExitBadInput;
    }
  }
  ProgressBar bar("tune " + request.controller, "evaluations");
  request.progress = [&](double done, double total) { bar.Update(done, total); };
  const TuneResult r = Tune(request);
  if (r.exit_code != 0) {
    std::cerr << r.error;
    return r.exit_code;
  }
  if (request.fragment_path.empty()) {
    std::cout << r.fragment;
  } else {
    WriteFileAtomically(request.fragment_path, r.fragment);
    std::cerr << "wrote " << request.fragment_path << "\n";
  }
  return 0;
}

}  // namespace heavesim
