// The winch as a one-sided Bullet joint constraint on the rope's prismatic joint.
// Private to the engine block (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace heavesim::engine_detail {

/// Keeps the prismatic joint coordinate q (distance boom tip -> load) at or below the
/// paid-out length l: a speculative, pull-only velocity row
///   q_dot_target = l_dot + (l - q) / dt            while slack (q < l): catches exactly at l
///   q_dot_target = l_dot + erp (l - q) / dt        while taut: Baumgarte drift correction
/// with the impulse limited to [-max, 0] (a rope pulls, it never pushes). Bullet's
/// btMultiBodyJointMotor has symmetric limits and no slack, so it cannot be reused.
class WinchConstraint final : public btMultiBodyConstraint {
 public:
  WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse);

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
  btScalar length_m_ = 0;
  btScalar rate_mps_ = 0;
  btScalar erp_ = 0.2;
};

}  // namespace heavesim::engine_detail
