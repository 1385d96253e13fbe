// The rope between the winch and the load as a one-sided Bullet joint constraint on the
// load's prismatic joint. Private to the engine block (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace heavesim::engine_detail {

/// Keeps the prismatic joint coordinate q (boom tip -> load along the joint's axis) within
/// |q| <= l of the paid-out length with a speculative, pull-only velocity row on
/// |q|' - l_dot (q < 0 when a slack load has been flung over the tip):
///   target = (l - |q|) / dt        while slack (|q| < l): catches exactly at l
///   target = erp (l - |q|) / dt    while taut: Baumgarte drift correction
/// with the impulse limited to [-max, 0] (a rope pulls, it never pushes).
///
/// l is either kinematic (SetTarget: the winch holds a commanded length and rate) or the
/// coordinate of a drum joint on a second multibody (the drive's reflected inertia):
/// then the row's Jacobian is +1 on q and -1 on l, and Bullet solves the rope tension,
/// the drum's acceleration and the load's motion together in one step. Bullet's
/// btMultiBodyJointMotor has symmetric limits, no slack and one body, so it cannot be
/// reused.
class WinchConstraint final : public btMultiBodyConstraint {
 public:
  /// Kinematic winch: l from SetTarget.
  WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse);
  /// Drum joint: l is `drum`'s link `drum_link` coordinate.
  WinchConstraint(btMultiBody* body, int prismatic_link, btMultiBody* drum, int drum_link, btScalar max_impulse);

  void SetTarget(btScalar length_m, btScalar rate_mps) {
    length_m_ = length_m;
    rate_mps_ = rate_mps;
  }
  void SetErp(btScalar erp) { erp_ = erp; }

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  bool has_drum() const { return m_bodyB != m_bodyA; }
  btScalar length_m_ = 0;
  btScalar rate_mps_ = 0;
  btScalar erp_ = 0.2;
};

}  // namespace heavesim::engine_detail
