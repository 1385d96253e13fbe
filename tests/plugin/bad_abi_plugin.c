/* A plugin built for a future ABI version: the host must refuse it. */
#include "heavesim/winch_plugin.h"

static int init(void* s, const char* c, uint64_t seed, double l, double t, char* e, size_t n) { return 0; }
static int step(void* s, const hs_winch_measurements* in, hs_winch_command* out) { return 0; }
static const hs_winch_plugin table = {HEAVESIM_WINCH_ABI_VERSION + 1, "future", 8, init, step, 0, 0, 0, 0};
HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return &table; }
