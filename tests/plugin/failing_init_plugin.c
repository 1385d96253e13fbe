/* A plugin whose init refuses its configuration, with a message. */
#include <stdio.h>

#include "heavesim/winch_plugin.h"

static int init(void* s, const char* c, uint64_t seed, double l, double t, char* e, size_t n) {
  snprintf(e, n, "gain must be > 0, got -1");
  return 1;
}
static int step(void* s, const hs_winch_measurements* in, hs_winch_command* out) { return 0; }
static const hs_winch_plugin table = {HEAVESIM_WINCH_ABI_VERSION, "failing", 8, init, step, 0, 0, 0, 0};
HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return &table; }
