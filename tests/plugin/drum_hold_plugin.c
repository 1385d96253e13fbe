/* A version 3 plugin with its own drum: it asks the host for a drum joint of 1344 kg
 * (the default drive's J G^2 / r^2) and no friction, and holds the load still with a
 * force on it: the measured tension's opposite plus a stiff PD on the drum's position
 * (k = 2e5 N/m, c = 2 sqrt(k (1344 + 1000)) for a critically damped drum with the load).
 * tests/sim checks that the host builds the drum and the rope stays where it started. */
#include <math.h>

#include "heavesim/winch_plugin.h"

typedef struct {
  double start_m;
} hold_state;

static int init(void* s, const char* c, uint64_t seed, double l, double t, char* e, size_t n) {
  (void)c, (void)seed, (void)t, (void)e, (void)n;
  ((hold_state*)s)->start_m = l;
  return 0;
}

static int step(void* s, const hs_winch_measurements* in, hs_winch_command* out) {
  const hold_state* h = (const hold_state*)s;
  const double k = 2e5, c = 2.0 * sqrt(k * (1344.0 + 1000.0));
  out->winch_length_m = in->drum_paid_out_m;
  out->winch_rate_mps = in->drum_rate_mps;
  out->winch_force_N = -in->rope_tension_N - k * (in->drum_paid_out_m - h->start_m) - c * in->drum_rate_mps;
  return 0;
}

static int drum(const void* s, hs_winch_drum* out) {
  (void)s;
  out->reflected_inertia_kg = 1344.0;
  out->reflected_damping_Nspm = 0.0;
  return 1;
}

static const hs_winch_plugin table = {
    HEAVESIM_WINCH_ABI_VERSION, "drum-hold", sizeof(hold_state), init, step, 0, 0, 0, 0, 0, 0, 0, drum,
};
HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return &table; }
