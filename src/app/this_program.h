// Where this program's own file is: the campaign's cases start it again, and the render
// module lies beside it.
#pragma once

#include <string>

namespace heavesim {

/// The path of the running executable (/proc/self/exe), or "heavesim" if it cannot be read.
std::string ThisProgramPath();

}  // namespace heavesim
