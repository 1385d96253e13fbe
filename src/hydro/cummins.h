// Cummins' equation from a frequency-domain database (docs/hydrodynamics.md, "The time-
// domain model"), about the hull's centre of gravity, small motions:
//   (M + A(inf)) x'' + int_0^t K(t - tau) x'(tau) dtau + C x = F_exc(t) + F_other
// The engine carries M + diag A(inf) (EngineDef's added mass); this block gives the rest
// of the database's terms at each hydro update:
//   radiation memory  -mu(t) on the hull's velocity (radiation_memory.h)
//   excitation        sum_i Re{c_i e^{i w_i t}}, c_i = a_i X(w_i, beta_i) e^{-i (k_i . x_ref + ph_i)}
//                     precomputed per component of each sea state (the WaveField epoch)
//                     and summed with the field's weights (SetsAt: two states while a
//                     change cross-fades); k_i is the field's, finite depth included,
//                     but X is the database's, at the depth it was computed for (the
//                     strip theory: deep water; a BEM file: its own):
//                     the total X for the linear model, the diffraction part X - X_FK
//                     where the pressure integral already gives Froude-Krylov, none for
//                     the paper's forces (their own FK closed form)
// Both act in the hull's heading frame (x along the hull's yaw, z up): the database's
// axes for a hull that only rolls and pitches a little. C x is the hull force model's
// (LinearHullForces for `linear`, the pressure integral or the paper's hydrostatics).
// inputs: hull pose, twist, time   output: Wrench about the CoG, world frame
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "common/state_archive.h"
#include "hydro/hull_forces.h"
#include "hydro/hydro_database.h"
#include "hydro/radiation_memory.h"
#include "sea/wave_field.h"

namespace heavesim {

/// Which excitation the database adds to the force model's (see above).
enum class DatabaseExcitation { kNone, kDiffraction, kTotal };

/// What a run keeps of the database, built once (sim's Model).
struct HullDatabaseModel {
  HydroDatabase database;  // about the CoG (hull.cog_in_hull_m)
  RadiationKernel kernel;  // sampled at the hydro update interval
  RadiationFitError fit;
  DatabaseExcitation excitation = DatabaseExcitation::kTotal;
  // the largest off-diagonal A(inf)_ij / sqrt((M + A(inf))_ii (M + A(inf))_jj): the
  // coupling the engine's diagonal mass leaves out
  double added_mass_coupling_left_out = 0.0;
  DampingPassivity passivity;  // of the database's B(w) about the CoG
};

/// Moves the database to the CoG, samples the kernel every dt_s over window_s and
/// measures the fit. Throws std::invalid_argument when the database is inconsistent or
/// `forces` is pressure and it has no Froude-Krylov part to tell diffraction from.
HullDatabaseModel MakeHullDatabaseModel(const HydroDatabase& database, const HullModel& hull,
                                        HullForceModel forces, double dt_s, double window_s);

/// Excitation in the heading frame, surge..yaw, from the components in the field at t
/// (start-up ramp and cross-fade included). The coefficients are made once per sea state,
/// all of them in the constructor, so At allocates nothing after its first call.
class WaveExcitation {
 public:
  /// update_interval_s: the interval of the calls At makes cheap (the hydro rate's); 0:
  /// every call evaluates its phases exactly.
  WaveExcitation(const HydroDatabase& database, DatabaseExcitation part, const WaveField& waves,
                 const Pose& rest, double update_interval_s = 0.0);
  /// The excitation at t. At t = n h (h the update interval) the phases e^{i w t} come
  /// from a recurrence: exact at every multiple of kReseedUpdates updates, then rotated
  /// by e^{i w h} once per update, so that a component costs a complex product, not a
  /// sine and cosine. The state at n is a function of n alone (the same products from the
  /// same seed whichever n came before), so runs stay deterministic and a resumed run
  /// matches an uninterrupted one bit for bit.
  Vec6 At(double t_s) const;
  /// Components of the first sea state outside the database's frequencies (ExcitationAt
  /// holds the end values there).
  int components_outside() const { return outside_; }
  /// Updates between exact evaluations of the phases: the recurrence's rounding grows
  /// ~1e-16 per product, so 1000 of them stay near 1e-13 of the amplitude.
  static constexpr long kReseedUpdates = 1000;

 private:
  struct SeaState {
    Eigen::VectorXd omega;
    Eigen::Matrix<double, 6, Eigen::Dynamic> re, im;  // c_i per column
    Eigen::ArrayXd step_cos, step_sin;                 // e^{i w h}
    // e^{i w n h} for the last update n (-1: none yet)
    mutable Eigen::ArrayXd cos, sin;
    mutable long update = -1;
  };
  SeaState MakeState(const std::vector<WaveComponent>& components) const;
  // e^{i w t} of state s at update n, by the recurrence
  void AdvanceTo(const SeaState& s, long n) const;
  const HydroDatabase& db_;
  DatabaseExcitation part_;
  const WaveField& waves_;
  Vec3 reference_m_;   // the CoG at rest, world
  double rest_yaw_rad_ = 0.0;
  double interval_s_ = 0.0;
  int outside_ = 0;
  std::vector<SeaState> states_;  // one per WaveField epoch (EpochComponents)
};

/// The database's terms of Cummins' equation for one run: its state is the radiation
/// memory's velocity history (saved in checkpoints).
class CumminsForces {
 public:
  CumminsForces(const HullDatabaseModel& model, const WaveField& waves, const Pose& rest);
  /// Call once per hydro update (it records the velocity in the memory).
  Wrench Update(const Pose& cog_pose, const Twist& cog_twist, double t_s);
  void SaveState(StateWriter& out) const { memory_.SaveState(out); }
  void LoadState(StateReader& in) { memory_.LoadState(in); }

 private:
  const HullDatabaseModel& model_;
  RadiationMemory memory_;
  WaveExcitation excitation_;
};

}  // namespace heavesim
