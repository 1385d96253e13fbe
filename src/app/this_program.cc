#include "app/this_program.h"

#include <unistd.h>

#include <climits>

namespace heavesim {

std::string ThisProgramPath() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "heavesim";
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace heavesim
