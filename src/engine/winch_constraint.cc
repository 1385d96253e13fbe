#include "engine/winch_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace heavesim::engine_detail {

namespace {
// the island of a link's collider, for a Bullet world; the engine's own stepper has
// neither colliders nor islands (-1) and hands the row to the solver itself
int IslandOf(const btMultiBody* body, int link) {
  const btMultiBodyLinkCollider* col =
      link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return col ? col->getIslandTag() : -1;
}
}  // namespace

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse)
    : btMultiBodyConstraint(body, body, prismatic_link, body->getLink(prismatic_link).m_parent,
                            /*numRows=*/1, /*isUnilateral=*/true, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = max_impulse;
}

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, btMultiBody* drum, int drum_link,
                                 btScalar max_impulse)
    : btMultiBodyConstraint(body, drum, prismatic_link, drum_link, /*numRows=*/1, /*isUnilateral=*/true,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = max_impulse;
}

void WinchConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  // the row acts on the prismatic joint's own velocity coordinate (and the drum's)
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
  if (has_drum()) jacobianB(0)[6 + m_bodyB->getLink(m_linkB).m_dofOffset] = -1;
  m_numDofsFinalized = m_jacSizeBoth;
}

int WinchConstraint::getIslandIdA() const { return IslandOf(m_bodyA, m_linkA); }
int WinchConstraint::getIslandIdB() const { return IslandOf(m_bodyB, m_linkB); }

void WinchConstraint::createConstraintRows(btMultiBodyConstraintArray& rows,
                                           btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_numDofsFinalized != m_jacSizeBoth) return;

  const btScalar q = m_bodyA->getJointPosMultiDof(m_linkA)[0];
  // the rope holds the load at a distance |q| <= l on either side of the boom tip: a slack
  // load flung over the tip (q < 0 along the joint's axis) is caught at q = -l, the row
  // then acting on -q
  const btScalar side = q < 0 ? btScalar(-1) : btScalar(1);
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = side;
  // the drum's motion is in the row's relative velocity; a kinematic winch's is the target
  const btScalar length = has_drum() ? m_bodyB->getJointPosMultiDof(m_linkB)[0] : length_m_;
  const btScalar rate = has_drum() ? btScalar(0) : rate_mps_;
  const btScalar gap = length - side * q;  // > 0: slack
  const btScalar correction = gap > 0 ? gap / info.m_timeStep : erp_ * gap / info.m_timeStep;
  const btScalar target_rate = rate + correction;

  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  const btVector3 zero(0, 0, 0);
  // a pull shortens |q| (and pays the drum out): only negative impulses along the row
  fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero,
                          /*posError=*/0, info, -m_maxAppliedImpulse, 0, false, 1, false, target_rate);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
  const btVector3 axis_world =
      side * quatRotate(link.m_cachedWorldTransform.getRotation(), link.m_axes[0].m_bottomVec);
  row.m_contactNormal1 = axis_world;
  row.m_contactNormal2 = -axis_world;
  row.m_relpos1CrossNormal.setZero();
  row.m_relpos2CrossNormal.setZero();
}

}  // namespace heavesim::engine_detail
