// Scenario: everything a run needs, as plain structs with SI units in the names.
// Defaults here are the documented defaults of scenarios/README.md; the loader
// (scenario_loader.h) only overwrites what a file or a --set gives.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/types.h"
#include "control/position_controller.h"
#include "drive/drive_params.h"
#include "predict/predictor.h"
#include "sensors/sensors.h"

namespace heavesim {

enum class SeaModel { kRegular, kJonswap, kPiersonMoskowitz };

/// How the wave frequency follows from the period. The paper (after Formula 1)
/// calls omega "the reciprocal of T_w"; physically omega = 2*pi/T_w.
/// What the `a` of the paper's Formula (1) is. The paper defines it as the wave
/// height and calls the sea "level 4" (WMO sea state 4: heights 1.25-2.5 m), but its
/// Formulas (2) and (3) use it as an amplitude.
enum class Formula1Reading { kHeight /* amplitude = a / 2 */, kAmplitude /* amplitude = a */ };

enum class FrequencyReading { kAngular /* w = 2 pi / T */, kPaperReciprocal /* w = 1 / T */ };

/// A change of the sea at a given time (Case 7: heading 45 -> 60 deg at 30 s).
struct SeaChange {
  double at_s = 0.0;
  std::optional<double> heading_deg;
  std::optional<double> amplitude_m;  // regular sea only
  std::optional<double> period_s;     // regular sea only
};

struct SeaParams {
  SeaModel model = SeaModel::kRegular;
  // regular sea: from wind speed through the paper's Formula (1) unless given directly
  double wind_speed_mps = 8.0;
  std::optional<double> amplitude_m;  // overrides Formula (1)'s a
  std::optional<double> period_s;     // overrides Formula (1)'s T_w
  FrequencyReading frequency_reading = FrequencyReading::kAngular;
  Formula1Reading formula1_a = Formula1Reading::kHeight;
  // spectra
  double hs_m = 2.5;
  double tp_s = 8.0;
  double gamma = 3.3;           // JONSWAP peak enhancement
  int components = 64;          // frequency components
  double spreading_s = 0.0;     // cos-2s spreading exponent; 0 = long-crested
  int directions = 1;           // directional bins when spreading_s > 0
  // both
  double heading_deg = 45.0;    // direction the waves travel to, from world +x, counter-clockwise
  double ramp_s = 10.0;         // raised-cosine build-up of the wave amplitudes
  double water_density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.81;
  std::vector<SeaChange> changes;
};

enum class HullForceModel { kPressure, kPaper };

/// Which reading of the paper's Formulas (2) and (3) the `paper` force model uses.
enum class PaperForceReading { kCorrected, kLiteral };

struct HullParams {
  // geometry: a generated box, or a mesh file (OBJ/glTF through assimp)
  double length_m = 40.0;
  double beam_m = 16.0;
  double depth_m = 5.0;                // keel to deck
  std::optional<double> draft_m;       // design draft; sets the mass when mass_kg is absent
  std::string mesh_path;               // empty: box; resolved relative to the scenario file
  double panel_size_m = 2.0;           // target edge length of the hydrodynamic panels
  // mass properties (hull frame: origin at keel, midship, centreline; x bow, y port, z up)
  std::optional<double> mass_kg;       // default: rho * L * B * draft (draft default 2 m)
  std::optional<Vec3> cog_m;           // default: (0, 0, depth) — deck cargo and crane raise KG
  std::optional<Vec3> radii_of_gyration_m;  // default (0.35 B, 0.25 L, 0.26 L)
  // hydrodynamics
  HullForceModel forces = HullForceModel::kPressure;
  PaperForceReading paper_reading = PaperForceReading::kCorrected;
  double hydro_rate_hz = 50.0;         // pressure integration rate; forces extrapolated between
  // added mass: translations as a ratio of the hull mass, rotations of the hull inertia
  Vec3 added_mass_ratio = Vec3(0.05, 0.3, 1.0);     // surge, sway, heave
  Vec3 added_inertia_ratio = Vec3(0.2, 1.0, 0.3);   // roll, pitch, yaw
  // linear radiation damping as a fraction of critical damping
  double heave_damping_ratio = 0.10;
  double roll_damping_ratio = 0.05;
  double pitch_damping_ratio = 0.10;
  // soft mooring (surge, sway, yaw) so second-order drift stays bounded
  double mooring_period_s = 60.0;
  double mooring_damping_ratio = 0.3;
  // initial displacement from the static equilibrium (decay tests)
  double initial_heave_m = 0.0;
  double initial_roll_deg = 0.0;
  double initial_pitch_deg = 0.0;
};

struct CraneParams {
  Vec3 boom_tip_m = Vec3(0.0, 12.0, 34.0);  // hoisting point A in the hull frame
};

struct PayloadParams {
  double mass_kg = 10000.0;
  Vec3 size_m = Vec3(2.0, 2.0, 2.0);  // box, for the inertia and for drawing
};

struct RopeParams {
  double length_m = 25.0;       // initial length, boom tip to load centre
  double speed_mps = 0.0;       // pay-out speed, positive lowers the load (the paper's V)
  double min_length_m = 2.0;    // the winch stops paying in below this
  double max_length_m = 100.0;  // and paying out above this
  double axial_stiffness_N = 0.0;  // EA; 0 = inextensible
  double axial_damping_ratio = 0.05;
  double speed_ramp_s = 2.0;    // winch speed reaches rope.speed_mps over this time
  double max_stretch_fraction = 0.05;  // an elastic rope stretched further: numerical fault
  // initial swing of the load, world frame (inner angle alpha about y, outer beta about x)
  double initial_alpha_deg = 0.0;
  double initial_beta_deg = 0.0;
};

struct PhysicsParams {
  double rate_hz = 1000.0;
  double output_rate_hz = 50.0;
  bool fixed_hull = false;  // hold the hull still (tests; the pendulum on a fixed crane)
  double max_tension_factor = 50.0;  // rope tension above this x payload weight: blow-up
};

/// The winch's sensors (Cases 4-6: white noise on the measured reference).
struct SensorsParams {
  // noise on the measured heave reference: sigma = max(noise_sigma_m, noise_fraction *
  // std of the passive reference), the motion reference unit's "5 cm or 5 %"
  double noise_sigma_m = 0.0;
  double noise_fraction = 0.0;
  double angle_noise_sigma_deg = 0.0;  // on the swing angles
  double delay_s = 0.0;                // transport delay of every channel
  double rate_hz = 100.0;              // sample rate of every channel
  std::vector<Dropout> dropouts;           // no new samples: the controller holds the last
  std::vector<DelayChange> delay_changes;  // step changes of the delay
};

enum class WinchMode {
  kPassive,  // no drive: the winch follows rope.speed_mps kinematically (issue-2 runs)
  kBuiltin,  // HeaveSim's drive + position controller, control.controller
  kPlugin,   // a user's shared library, control.plugin
};

/// The position controller of a scenario that gives no gain keys, as the loader makes
/// it, on the default drive: DefaultControllerParams(kMptp, period_s, the drive's
/// speed-loop w_n), limits LimitsFromRope(speed_max_mps, increment_max_mps, r, G)
/// (160 and 80 rad/s at the defaults).
ControllerParams DefaultScenarioController(double period_s, double speed_max_mps,
                                           double increment_max_mps);

struct ControlParams {
  WinchMode mode = WinchMode::kPassive;  // `control.controller: none` is passive
  std::string plugin_path;                // absolute after loading
  double period_s = 0.01;                 // T, the position loop's period
  double speed_max_mps = 1.0;             // Formula (37): |W| <= 1 m/s of rope
  double increment_max_mps = 0.5;         // |dW| <= 0.5 m/s per control period
  // gains etc.: DefaultControllerParams(kind, period_s, speed-loop bandwidth), then the
  // keys the scenario gives; limits converted to motor units with the drive's r and G
  ControllerParams controller = DefaultScenarioController(period_s, speed_max_mps, increment_max_mps);
};

/// Where a value was written: the file (or "--set") and its 1-based line and column.
struct SourcePosition {
  std::string file;
  int line = 1;
  int column = 1;
};

struct Scenario {
  std::string name;        // from `name:` or the file stem
  std::string source_path; // the file it came from
  std::string content_hash;  // hex FNV-1a 64 of the merged, resolved scenario text
  std::string resolved_yaml; // that text (extends and --set applied): the winch plugin's config
  double duration_s = 60.0;
  std::uint64_t seed = 1;
  SeaParams sea;
  HullParams hull;
  CraneParams crane;
  PayloadParams payload;
  RopeParams rope;
  PhysicsParams physics;
  DriveParams drive;
  ControlParams control;
  PredictorParams predict;
  SensorsParams sensors;
  // where each key of the resolved document was given ("hull.mesh", "sea.changes[0].at_s",
  // sections too); absent: defaulted. For stages that reject a value after loading.
  std::map<std::string, SourcePosition> given_at;
};

}  // namespace heavesim
