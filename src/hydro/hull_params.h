// The hull block's parameters, with their defaults (scenarios/README.md, `hull`). Plain
// structs: the scenario loader fills them, BuildHullModel and MakeHullForces read them.
#pragma once

#include <optional>
#include <string>

#include "common/types.h"

namespace heavesim {

/// pressure: nonlinear hydrostatics + Froude-Krylov on the wetted surface; linear: the
/// hydrodynamic database's model (linear hydrostatics, excitation X, radiation); paper:
/// Formulas (2) and (3) with linear hydrostatics (docs/hydrodynamics.md).
enum class HullForceModel { kPressure, kLinear, kPaper };

/// Where the hull's frequency-domain coefficients come from (hydro/hydro_database.h).
enum class HullDatabaseSource { kNone, kStripTheory, kFile };

/// How a BEM file writes a harmonic quantity: Re{X e^{+iwt}} (WAMIT, BEMIO, WEC-Sim,
/// HeaveSim) or Re{X e^{-iwt}} (Capytaine's and NEMOH's own output); auto: the format's own,
/// e^{+iwt} for both formats read (hydro/bem_import.h).
enum class DatabaseTimeConvention { kAuto, kExpPlusIwt, kExpMinusIwt };

/// How a BEM file's numbers are scaled: the format's normalisation (BEMIO's A/rho,
/// B/(rho w), X/(rho g); WAMIT's with rho, g and ULEN), or SI values (WAMIT rows only).
enum class DatabaseUnits { kNormalised, kDimensional };

/// `hull.database` given as a file (scenarios/README.md): where the file's origin is in
/// the hull frame and how its numbers are to be read.
struct HullDatabaseFile {
  std::string path;                        // resolved relative to the scenario file
  // the BEM run's global origin (on the still-water plane) in the hull frame; unset: the
  // still waterline above the hull frame's origin (hydro/hull_database_file.h)
  std::optional<Vec3> reference_point_m;
  DatabaseTimeConvention time_convention = DatabaseTimeConvention::kAuto;
  DatabaseUnits units = DatabaseUnits::kNormalised;
  double length_scale_m = 1.0;             // WAMIT's ULEN
  // the density the file's coefficients were made with: BEMIO files carry theirs (a given
  // value is checked against it); SI WAMIT rows need it; normalised WAMIT rows do not
  std::optional<double> water_density_kgpm3;

  bool operator==(const HullDatabaseFile&) const = default;
};

/// Viscous roll damping on top of the linear ratios: the eddies shed at the bilges by
/// Ikeda's sharp-cornered barge formula (hydro/roll_damping.h), or none.
enum class RollEddyDamping { kNone, kIkedaBarge };

/// Which reading of the paper's Formulas (2) and (3) the `paper` force model uses.
enum class PaperForceReading { kCorrected, kLiteral };

/// The ratio model's damping (heave, roll, pitch; fraction of critical), the loader's
/// default for `hull.damping` with `hull.database: none` (scenarios/README.md).
inline constexpr double kRatioModelHeaveDamping = 0.10;
inline constexpr double kRatioModelRollDamping = 0.05;
inline constexpr double kRatioModelPitchDamping = 0.10;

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
  // frequency-domain database: radiation (A(inf) and the memory of B(w)) and excitation
  // in Cummins' equation (hydro/cummins.h). The strip theory by default; none: the
  // constant ratios below
  HullDatabaseSource database = HullDatabaseSource::kStripTheory;
  HullDatabaseFile database_file;      // kFile
  double radiation_memory_s = 20.0;    // length of the radiation kernel's window
  // added mass: translations as a ratio of the hull mass, rotations of the hull inertia
  // (database none only: with a database A(inf) is the added mass, the loader refuses
  // these keys)
  Vec3 added_mass_ratio = Vec3(0.05, 0.3, 1.0);     // surge, sway, heave
  Vec3 added_inertia_ratio = Vec3(0.2, 1.0, 0.3);   // roll, pitch, yaw
  // linear damping as a fraction of critical damping: with a database, viscous damping
  // on top of the radiation memory (none by default); with database none, the ratio
  // model's radiation damping, which the loader sets to kRatioModelDamping unless given
  double heave_damping_ratio = 0.0;
  double roll_damping_ratio = 0.0;
  double pitch_damping_ratio = 0.0;
  // quadratic roll damping from bilge eddies, which potential flow leaves out: on with a
  // database by default; with database none the loader turns it off unless given (the
  // ratio model's roll ratio stands for all of its roll damping)
  RollEddyDamping roll_eddy_damping = RollEddyDamping::kIkedaBarge;
  // soft mooring (surge, sway, yaw) so second-order drift stays bounded
  double mooring_period_s = 60.0;
  double mooring_damping_ratio = 0.3;
  // initial displacement from the static equilibrium (decay tests)
  double initial_heave_m = 0.0;
  double initial_roll_deg = 0.0;
  double initial_pitch_deg = 0.0;

  bool operator==(const HullParams&) const = default;
};

}  // namespace heavesim
