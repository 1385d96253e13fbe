/* A plugin whose table breaks one rule of the ABI, chosen by the environment variable
 * HEAVESIM_BAD_TABLE (the host must refuse each before it uses the table):
 *   telemetry_names_null  telemetry_count 3, telemetry_names NULL
 *   telemetry_name_null   a NULL name among the telemetry names
 *   telemetry_count_huge  telemetry_count 1000000
 *   telemetry_comma       a telemetry name with a comma (a CSV column)
 *   telemetry_repeated    a telemetry name twice
 *   state_bytes_max       state_bytes SIZE_MAX (the host's rounding must not wrap)
 *   name_null             name NULL
 *   name_long             a name of 4096 characters
 *   step_null             step NULL
 *   save_without_restore  save_state without restore_state
 *   drum_inertia_inf      a drum of reflected_inertia_kg = inf
 *   drum_damping_nan      a drum of reflected_damping_Nspm = NaN
 * Unset or anything else: a valid version 3 plugin that holds the rope still and can be
 * checkpointed. With HEAVESIM_PLUGIN_MARKER=FILE, loading the library creates FILE (its
 * constructor runs at dlopen): tests/app/checkpoint_test.cc checks that a checkpoint that
 * is refused never loads it. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "heavesim/winch_plugin.h"

static int init(void* s, const char* c, uint64_t seed, double l, double t, char* e, size_t n) {
  (void)c, (void)seed, (void)t, (void)e, (void)n;
  *(double*)s = l;
  return 0;
}

static int step(void* s, const hs_winch_measurements* in, hs_winch_command* out) {
  (void)in;
  out->winch_length_m = *(const double*)s;
  out->winch_rate_mps = 0.0;
  return 0;
}

static void telemetry(const void* s, double* values) {
  (void)s;
  for (int i = 0; i < 3; ++i) values[i] = 0.0;
}

static size_t save_state(const void* s, void* buffer, size_t capacity) {
  if (buffer && capacity >= sizeof(double)) memcpy(buffer, s, sizeof(double));
  return sizeof(double);
}

static int restore_state(void* s, const void* buffer, size_t bytes, char* e, size_t n) {
  if (bytes != sizeof(double)) {
    snprintf(e, n, "saved state of %zu bytes, expected %zu", bytes, sizeof(double));
    return 1;
  }
  memcpy(s, buffer, sizeof(double));
  return 0;
}

__attribute__((constructor)) static void mark_loaded(void) {
  const char* marker = getenv("HEAVESIM_PLUGIN_MARKER");
  FILE* f = marker ? fopen(marker, "w") : NULL;
  if (f) fclose(f);
}

static double drum_inertia_kg = 1344.0, drum_damping_Nspm = 0.0;
static int drum(const void* s, hs_winch_drum* out) {
  (void)s;
  out->reflected_inertia_kg = drum_inertia_kg;
  out->reflected_damping_Nspm = drum_damping_Nspm;
  return 1;
}

static const char* names[] = {"a_m", "b_m", "c_m"};
static const char* names_with_null[] = {"a_m", NULL, "c_m"};
static const char* names_with_comma[] = {"a_m", "b,m", "c_m"};
static const char* names_repeated[] = {"a_m", "b_m", "a_m"};
static char long_name[4097];
static hs_winch_plugin table;

HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) {
  const char* fault = getenv("HEAVESIM_BAD_TABLE");
  drum_inertia_kg = 1344.0;
  drum_damping_Nspm = 0.0;
  const hs_winch_plugin good = {HEAVESIM_WINCH_ABI_VERSION, "bad-table", sizeof(double), init, step, 0,
                                3, names, telemetry, 1, save_state, restore_state, 0};
  table = good;
  if (!fault) return &table;
  if (!strcmp(fault, "telemetry_names_null")) table.telemetry_names = NULL;
  if (!strcmp(fault, "telemetry_name_null")) table.telemetry_names = names_with_null;
  if (!strcmp(fault, "telemetry_count_huge")) table.telemetry_count = 1000000;
  if (!strcmp(fault, "telemetry_comma")) table.telemetry_names = names_with_comma;
  if (!strcmp(fault, "telemetry_repeated")) table.telemetry_names = names_repeated;
  if (!strcmp(fault, "state_bytes_max")) table.state_bytes = SIZE_MAX;
  if (!strcmp(fault, "name_null")) table.name = NULL;
  if (!strcmp(fault, "name_long")) {
    memset(long_name, 'x', sizeof long_name - 1);
    table.name = long_name;
  }
  if (!strcmp(fault, "step_null")) table.step = NULL;
  if (!strcmp(fault, "save_without_restore")) table.restore_state = NULL;
  if (!strcmp(fault, "drum_inertia_inf")) {
    drum_inertia_kg = INFINITY;
    table.drum = drum;
  }
  if (!strcmp(fault, "drum_damping_nan")) {
    drum_damping_Nspm = NAN;
    table.drum = drum;
  }
  return &table;
}
