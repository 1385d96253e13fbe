// `heavesim tune`: the arguments checked (controller, seed range, output path), then the
// search of sim/tune.h; the fragment is written whole once the search has found gains, or
// not at all.
#pragma once

#include <string>

#include "sim/tune.h"

namespace heavesim {

/// Exit codes: 0 the fragment written, 2 bad arguments or scenario, 3 no gains met the rule.
int RunTuneCommand(TuneRequest request, const std::string& seeds_text);

}  // namespace heavesim
