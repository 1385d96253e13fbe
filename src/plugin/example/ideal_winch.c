/* An example user plugin, in plain C: an ideal winch that holds the rope at the
 * reference length l_ref(k) the host hands it, with a first-order lag of time constant
 * `lag_s` (0.05 s here). It shows the whole ABI: state in the host's buffer, init with
 * the configuration text, step, telemetry, and checkpointing (save_state /
 * restore_state: the state is plain data, so its bytes are the saved state). It has no
 * `drum`, so the winch follows its lengths kinematically (an ideal winch has no inertia);
 * tests/plugin/drum_hold_plugin.c shows a plugin that drives a drum joint. Build:
 *   cc -shared -fPIC -I src/plugin/include ideal_winch.c -o libideal_winch.so
 * and name it in a scenario: control: {plugin: path/to/libideal_winch.so}. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "heavesim/winch_plugin.h"

typedef struct {
  double length_m;
  double rate_mps;
  double lag_s;
  long steps;
} ideal_state;

static int ideal_init(void* state, const char* config_yaml, uint64_t seed, double initial_length_m,
                      double initial_tension_N, char* error, size_t error_bytes) {
  ideal_state* s = (ideal_state*)state;
  (void)config_yaml;
  (void)seed;
  (void)initial_tension_N;
  if (!(initial_length_m > 0.0)) {
    snprintf(error, error_bytes, "initial rope length must be > 0, got %g", initial_length_m);
    return 1;
  }
  s->length_m = initial_length_m;
  s->rate_mps = 0.0;
  s->lag_s = 0.05;
  s->steps = 0;
  return 0;
}

static int ideal_step(void* state, const hs_winch_measurements* in, hs_winch_command* out) {
  ideal_state* s = (ideal_state*)state;
  const double target = in->reference_count > 0 ? in->reference_length_m[0] : s->length_m;
  /* exact discretisation of l' = (target - l) / lag */
  const double w = 1.0 - exp(-in->dt_s / s->lag_s);
  const double next = s->length_m + w * (target - s->length_m);
  s->rate_mps = (next - s->length_m) / in->dt_s;
  s->length_m = next;
  s->steps++;
  out->winch_length_m = s->length_m;
  out->winch_rate_mps = s->rate_mps;
  return 0;
}

static void ideal_destroy(void* state) { (void)state; }

static const char* const ideal_names[] = {"ideal_rate_mps"};

static void ideal_telemetry(const void* state, double* values) {
  values[0] = ((const ideal_state*)state)->rate_mps;
}

static size_t ideal_save(const void* state, void* buffer, size_t capacity) {
  if (buffer && capacity >= sizeof(ideal_state)) memcpy(buffer, state, sizeof(ideal_state));
  return sizeof(ideal_state);
}

static int ideal_restore(void* state, const void* buffer, size_t bytes, char* error, size_t error_bytes) {
  if (bytes != sizeof(ideal_state)) {
    snprintf(error, error_bytes, "saved state has %zu bytes, expected %zu", bytes, sizeof(ideal_state));
    return 1;
  }
  memcpy(state, buffer, bytes);
  return 0;
}

static const hs_winch_plugin ideal_plugin = {
    HEAVESIM_WINCH_ABI_VERSION, "ideal-winch", sizeof(ideal_state), ideal_init, ideal_step,
    ideal_destroy, 1, ideal_names, ideal_telemetry,
    1u, ideal_save, ideal_restore,
    NULL, /* no drum: the winch follows the commanded length (version 3) */
};

HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return &ideal_plugin; }
