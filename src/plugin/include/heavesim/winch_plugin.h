/* HeaveSim winch plugin ABI, version 1.
 *
 * A winch plugin is a shared library that exports one C function,
 *     const hs_winch_plugin* heavesim_winch_plugin(void);
 * returning a table of function pointers (as MuJoCo's mjpPlugin). HeaveSim loads it
 * with dlopen(RTLD_NOW | RTLD_LOCAL) from the path a scenario names
 * (control.plugin), checks abi_version, allocates state_bytes for the plugin's state
 * (the host owns that buffer, 16-byte aligned and zeroed), and then, every physics
 * step, hands the plugin what the hardware measures and takes back the winch command.
 * HeaveSim's own drive and controllers (PI, ADRC, MPTP, PSO-MPTP) are a plugin of
 * exactly this kind (libheavesim_winch.so).
 *
 * Units are SI; the world frame has x east, y north, z up. Plain C99, so a plugin can
 * be written in C, C++ or anything with a C FFI. Change the ABI only by adding a new
 * version number.
 */
#ifndef HEAVESIM_WINCH_PLUGIN_H_
#define HEAVESIM_WINCH_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HEAVESIM_WINCH_ABI_VERSION 1u
#define HEAVESIM_WINCH_ENTRY_POINT "heavesim_winch_plugin"

#if defined(__GNUC__)
#define HEAVESIM_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define HEAVESIM_PLUGIN_EXPORT
#endif

/* What the hardware measures at one physics step (after the sensor models: noise,
 * delay, sample rate), plus the reference the host's predictor gives. */
typedef struct hs_winch_measurements {
  double time_s;               /* simulated time at the start of this step */
  double dt_s;                 /* length of this step */
  /* winch and rope: load cell and rope-length counter */
  double rope_tension_N;
  double rope_length_m;        /* boom tip to load centre */
  /* motion reference unit: hull CoG pose and motion; boom tip from the crane geometry */
  double hull_position_m[3];
  double hull_roll_pitch_yaw_rad[3];
  double hull_velocity_mps[3];
  double boom_tip_m[3];
  double boom_tip_velocity_mps[3];
  /* load tracker */
  double load_position_m[3];
  double alpha_rad;            /* inner swing angle (paper Formula 4) */
  double beta_rad;             /* outer swing angle */
  /* the set-point and the reference: the rope length that keeps the load on its
   * set-point trajectory, now and over the horizon at the control period */
  int control_due;             /* 1 at the steps where a new control period starts */
  double control_period_s;
  const double* reference_length_m;  /* l_ref(k), l_ref(k+1), ..., reference_count values */
  int reference_count;
  double payout_length_m;      /* the pay-out profile (rope.speed_mps) at this time */
  double payout_rate_mps;
} hs_winch_measurements;

/* What the plugin commands for this step: the paid-out (unstretched) rope length the
 * winch drum holds at the end of the step, and its rate. */
typedef struct hs_winch_command {
  double winch_length_m;
  double winch_rate_mps;
} hs_winch_command;

typedef struct hs_winch_plugin {
  uint32_t abi_version;        /* HEAVESIM_WINCH_ABI_VERSION */
  const char* name;
  size_t state_bytes;          /* size of the state buffer the host allocates */
  /* config_yaml: the scenario's `drive` and `control` sections (YAML text), seed: the
   * scenario's seed, initial_length_m / initial_tension_N: the rope at t = 0. Returns 0
   * on success, else writes a message (at most error_bytes, NUL-terminated). */
  int (*init)(void* state, const char* config_yaml, uint64_t seed, double initial_length_m,
              double initial_tension_N, char* error, size_t error_bytes);
  /* Returns 0, or non-zero to stop the run (the host reports it as a fault). */
  int (*step)(void* state, const hs_winch_measurements* in, hs_winch_command* out);
  void (*destroy)(void* state);
  /* optional: extra columns for timeseries.csv (names with SI unit suffixes) */
  int telemetry_count;
  const char* const* telemetry_names;
  void (*telemetry)(const void* state, double* values); /* writes telemetry_count values */
} hs_winch_plugin;

typedef const hs_winch_plugin* (*hs_winch_plugin_entry)(void);

#ifdef __cplusplus
}
#endif

#endif /* HEAVESIM_WINCH_PLUGIN_H_ */
