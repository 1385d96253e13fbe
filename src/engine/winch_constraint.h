// The rope between the winch and the load as a one-sided constraint row on the load's
// prismatic joint, solved as Bullet's multibody solver solves it, and the winch drum it
// pulls against. Private to the engine block (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace heavesim::engine_detail {

/// The winch drum as the one coordinate it has: the rope paid out, l, with the drive's
/// reflected mass m. A rotor on fixed bearings needs no multibody of its own; this steps
/// it with the arithmetic Bullet spends on a one-joint prismatic multibody on a fixed
/// base (its articulated-body pass, its part of the solver's pass, the position step), so
/// tests/engine/multibody_step_test.cc holds the two equal bit for bit. It saves the
/// second multibody's articulated-body pass, its response to the row and its solver
/// bookkeeping (docs/benchmarks.md, "the winch row and the drum without Bullet's solver").
struct DrumJoint {
  btScalar mass_kg = 0;
  btScalar length_m = 0;  // l
  btScalar rate_mps = 0;  // l dot
  btScalar force_N = 0;   // along l, summed over the step; StepFree clears it
  btScalar max_rate_mps = 1e4;  // the engine's coordinate-velocity cap (engine.cc)

  void AddForce(btScalar f) { force_N += f; }
  /// Bullet's 1 / D of the joint (D = S^T I S = m)
  btScalar inverse_mass() const { return btScalar(1) / mass_kg; }
  /// The velocity under the applied force alone: l dot += (F / m) dt.
  void StepFree(btScalar dt);
  /// The rope row's impulse (its Jacobian is -1 on l): l dot -= impulse / m.
  void TakeImpulse(btScalar impulse);
  /// l += dt l dot.
  void StepPosition(btScalar dt) { length_m += dt * rate_mps; }
};

/// Keeps the prismatic joint coordinate q (boom tip -> load along the joint's axis) within
/// |q| <= l of the paid-out length with a speculative, pull-only velocity row on
/// |q|' - l_dot (q < 0 when a slack load has been flung over the tip):
///   target = (l - |q|) / dt        while slack (|q| < l): catches exactly at l
///   target = erp (l - |q|) / dt    while taut: Baumgarte drift correction
/// with the impulse limited to [-max, 0] (a rope pulls, it never pushes).
///
/// l is either kinematic (SetTarget: the winch holds a commanded length and rate) or a
/// DrumJoint's coordinate (the drive's reflected inertia): then the row's Jacobian is +1
/// on q and -1 on l, and the rope tension, the drum's acceleration and the load's motion
/// are solved together in one step, the drum's 1/m in the row's diagonal as a second
/// multibody's would be.
///
/// Solve is what Bullet's btMultiBodyConstraintSolver does with this one row in its one
/// pass (exact for a single row): the load's response to a unit impulse from Bullet's
/// articulated-body algorithm (calcAccelerationDeltasMultiDof), the row's effective mass
/// and right-hand side as fillMultiBodyConstraint forms them, the clamped impulse, and its
/// velocity change left in the bodies' pending deltas (applyDeltaVeeMultiDof2), for the
/// step's processDeltaVeeMultiDof2. The solver's setup around that one row (solver bodies,
/// pools, islands, write-back) cost 0.3 us of a 1.64 us Bullet step (docs/benchmarks.md,
/// "the winch row and the drum without Bullet's solver"). tests/engine/multibody_step_test.cc
/// holds Solve, bit for bit, to the solver in a Bullet world with the row as a
/// btMultiBodyConstraint. Bullet's btMultiBodyJointMotor has symmetric limits, no slack and
/// no second coordinate, so it could not be reused either way.
class WinchConstraint {
 public:
  /// Kinematic winch: l from SetTarget.
  WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse);
  /// Drum winch: l is drum->length_m; the caller steps the drum (DrumJoint's order).
  WinchConstraint(btMultiBody* body, int prismatic_link, DrumJoint* drum, btScalar max_impulse);

  void SetTarget(btScalar length_m, btScalar rate_mps) {
    length_m_ = length_m;
    rate_mps_ = rate_mps;
  }

  /// After the articulated-body pass of a step of dt: the row's impulse, and its velocity
  /// change on the body (pending) and on the drum.
  void Solve(btScalar dt);
  /// The impulse of the last Solve, N s (<= 0: a pull).
  btScalar applied_impulse() const { return applied_impulse_; }

 private:
  btMultiBody* body_;
  int link_;
  DrumJoint* drum_ = nullptr;
  btScalar max_impulse_;
  btScalar length_m_ = 0;
  btScalar rate_mps_ = 0;
  btScalar erp_ = 0.2;  // Baumgarte factor of the taut row
  btScalar applied_impulse_ = 0;
  // the row's Jacobian on the body's 6 + n velocity coordinates, the body's response to
  // it, and Bullet's scratch space for the response
  btAlignedObjectArray<btScalar> jacobian_, response_, scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
};

}  // namespace heavesim::engine_detail
