/* A version 1 plugin (its table ends before the version 2 fields, so the host must not
 * read past it) that publishes no telemetry and breaks Formula (37) on purpose: it pays
 * rope out at 3 m/s from t = 1 s for 0.5 s, jumping straight to that speed. The host's
 * own measurement of W and dW has to see both violations. */
#include <stddef.h>

#include "heavesim/winch_plugin.h"

typedef struct {
  uint32_t abi_version;
  const char* name;
  size_t state_bytes;
  int (*init)(void*, const char*, uint64_t, double, double, char*, size_t);
  int (*step)(void*, const hs_winch_measurements*, hs_winch_command*);
  void (*destroy)(void*);
  int telemetry_count;
  const char* const* telemetry_names;
  void (*telemetry)(const void*, double*);
} v1_table;

typedef struct {
  double length_m;
} reckless_state;

static int init(void* s, const char* c, uint64_t seed, double l, double t, char* e, size_t n) {
  (void)c, (void)seed, (void)t, (void)e, (void)n;
  ((reckless_state*)s)->length_m = l;
  return 0;
}

static int step(void* s, const hs_winch_measurements* in, hs_winch_command* out) {
  reckless_state* r = (reckless_state*)s;
  const double rate = in->time_s >= 1.0 && in->time_s < 1.5 ? 3.0 : 0.0;
  r->length_m += rate * in->dt_s;
  out->winch_length_m = r->length_m;
  out->winch_rate_mps = rate;
  return 0;
}

static const v1_table table = {1u, "reckless-v1", sizeof(reckless_state), init, step, 0, 0, 0, 0};
HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return (const hs_winch_plugin*)&table; }
