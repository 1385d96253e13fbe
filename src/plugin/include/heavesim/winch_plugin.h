/* HeaveSim winch plugin ABI, version 3 (version 1 and 2 plugins still load).
 *
 * A winch plugin is a shared library that exports one C function,
 *     const hs_winch_plugin* heavesim_winch_plugin(void);
 * returning a table of function pointers (as MuJoCo's mjpPlugin). HeaveSim loads it
 * with dlopen(RTLD_NOW | RTLD_LOCAL) from the path a scenario names
 * (control.plugin), checks abi_version, allocates state_bytes for the plugin's state
 * (the host owns that buffer, 16-byte aligned and zeroed), and then, every physics
 * step, hands the plugin what the hardware measures and takes back the winch command.
 * HeaveSim's own drive and controllers (PI, ADRC, MPTP, PSO-MPTP) are a plugin of
 * exactly this kind (a table compiled into heavesim, src/plugin/builtin).
 *
 * Units are SI; the world frame has x east, y north, z up. Plain C99, so a plugin can
 * be written in C, C++ or anything with a C FFI. Change the ABI only by adding a new
 * version number.
 *
 * Version 2 appends optional checkpointing to the table: a plugin that fills
 * save_state and restore_state can be checkpointed and resumed (heavesim run
 * --checkpoint / --resume); one that leaves them NULL, or a version 1 plugin, still
 * runs, and asking to checkpoint a run that uses it is refused with a clear message.
 * The host reads the version 2 fields only from a table that says abi_version >= 2.
 *
 * The host checks the table before it uses any field, and refuses a plugin whose table
 * breaks a bound below with "PATH: FIELD: ..." (src/plugin/plugin_host.h,
 * CheckedPluginTable): name non-NULL, 1 to 128 printable ASCII characters; state_bytes
 * at most 1 GiB; init and step non-NULL; telemetry_count 0 to 256, telemetry_names and
 * telemetry non-NULL when it is not 0, each name non-NULL, distinct, 1 to 64 letters,
 * digits, '_' or '.'; save_state and restore_state both set or both NULL; a drum's
 * reflected_inertia_kg finite in (0, 1e12] and reflected_damping_Nspm finite in [0, 1e12].
 *
 * Version 3 lets a plugin put its drive's mechanics into the engine. A plugin whose
 * `drum` entry fills hs_winch_drum (and returns 1) gets a drum joint: the engine
 * simulates the rope paid out as a coordinate with the drive's inertia and friction
 * reflected onto the rope, and the plugin commands winch_force_N, the force its motor
 * puts on that coordinate; rope tension, drum acceleration and load motion are then
 * solved together in each step. It reads the drum's position and rate (its encoder)
 * from drum_paid_out_m and drum_rate_mps. A plugin without `drum` (or a version 1 or 2
 * plugin) commands winch_length_m and winch_rate_mps, and the winch follows them
 * kinematically. The version 3 fields of the measurements and of the command come
 * after the older ones, so an older plugin never sees them.
 */
#ifndef HEAVESIM_WINCH_PLUGIN_H_
#define HEAVESIM_WINCH_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HEAVESIM_WINCH_ABI_VERSION 3u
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
  /* ---- version 3: the drum joint's rope paid out and its rate (positive pays out),
   * at the start of this step; with no drum, the winch's commanded length and rate */
  double drum_paid_out_m;
  double drum_rate_mps;
} hs_winch_measurements;

/* What the plugin commands for this step. Without a drum: the paid-out (unstretched)
 * rope length the winch holds at the end of the step, and its rate. With a drum: the
 * host zeroes winch_force_N before each call and applies it over the step. */
typedef struct hs_winch_command {
  double winch_length_m;
  double winch_rate_mps;
  /* ---- version 3 */
  double winch_force_N;        /* the motor's force on the drum joint, positive pays out */
} hs_winch_command;

/* The drive's mechanics referred to the rope (version 3): with gear ratio G, drum
 * radius r, shaft inertia J at the motor and viscous friction b at the motor, the
 * engine's drum joint gets mass J G^2 / r^2 and damping b G^2 / r^2. */
typedef struct hs_winch_drum {
  double reflected_inertia_kg;
  double reflected_damping_Nspm;
} hs_winch_drum;

typedef struct hs_winch_plugin {
  uint32_t abi_version;        /* HEAVESIM_WINCH_ABI_VERSION */
  const char* name;            /* 1 to 128 printable ASCII characters */
  size_t state_bytes;          /* size of the state buffer the host allocates, at most 1 GiB */
  /* config_yaml: the plugin's own configuration, the scenario's `drive` and `control`
   * sections as YAML text (with the seed, duration and rates they are checked against);
   * seed: the scenario's seed, initial_length_m / initial_tension_N: the rope at t = 0.
   * Returns 0 on success, else writes a message (at most error_bytes, NUL-terminated). */
  int (*init)(void* state, const char* config_yaml, uint64_t seed, double initial_length_m,
              double initial_tension_N, char* error, size_t error_bytes);
  /* Returns 0, or non-zero to stop the run (the host reports it as a fault). */
  int (*step)(void* state, const hs_winch_measurements* in, hs_winch_command* out);
  void (*destroy)(void* state);
  /* optional: extra columns for timeseries.csv (names with SI unit suffixes; at most
   * 256 distinct names of 1 to 64 letters, digits, '_' or '.') */
  int telemetry_count;
  const char* const* telemetry_names;
  void (*telemetry)(const void* state, double* values); /* writes telemetry_count values */

  /* ---- version 2: optional checkpointing (both NULL: cannot be checkpointed) ---- */
  uint32_t state_format_version;  /* the plugin's own version of what save_state writes */
  /* Writes the state into buffer when capacity is enough, and returns the bytes it
   * needs (so a first call with capacity 0 asks the size); returns 0 on failure. */
  size_t (*save_state)(const void* state, void* buffer, size_t capacity);
  /* Restores a state written by save_state of the same state_format_version into a
   * state that init has set up with the same configuration. Returns 0 on success,
   * else writes a message; the host then refuses the checkpoint. */
  int (*restore_state)(void* state, const void* buffer, size_t bytes, char* error, size_t error_bytes);

  /* ---- version 3: optional drum in the engine (NULL: kinematic winch) ---- */
  /* Called once after init. Returns 1 and fills *out to get a drum joint, 0 for a
   * kinematic winch. */
  int (*drum)(const void* state, hs_winch_drum* out);
} hs_winch_plugin;

/* The size of a version 1 table: the fields up to and including telemetry. */
#define HEAVESIM_WINCH_V1_TABLE_BYTES (offsetof(hs_winch_plugin, state_format_version))
/* The size of a version 2 table: up to and including restore_state. */
#define HEAVESIM_WINCH_V2_TABLE_BYTES (offsetof(hs_winch_plugin, drum))

typedef const hs_winch_plugin* (*hs_winch_plugin_entry)(void);

#ifdef __cplusplus
}
#endif

#endif /* HEAVESIM_WINCH_PLUGIN_H_ */
