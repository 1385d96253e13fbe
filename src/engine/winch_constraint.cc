#include "engine/winch_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace heavesim::engine_detail {

namespace {
// the island of a link's collider, for a Bullet world; the engine's own stepper has
// neither colliders nor islands (-1) and hands the row to the solver itself
int IslandOf(const btMultiBody* body, int link) {
  if (!body) return -1;
  const btMultiBodyLinkCollider* col =
      link < 0 ? body->getBaseCollider() : body->getLink(link).m_collider;
  return col ? col->getIslandTag() : -1;
}
}  // namespace

// What Bullet's articulated-body pass computes for the joint of a fixed-base, one-link
// prismatic multibody with no damping, gravity or link forces: every spatial term but
// the joint's own is zero, so q_ddot = (1/D) (tau - 0) with D = m, and the velocity
// takes q_ddot dt (btMultiBody::applyDeltaVeeMultiDof, clamped to the cap)
void DrumJoint::StepFree(btScalar dt) {
  rate_mps += (inverse_mass() * force_N) * dt;
  btClamp(rate_mps, -max_rate_mps, max_rate_mps);
  force_N = 0;
}

// the solver's write-back: the joint's response to a unit impulse on the row, -1/D,
// times the impulse
void DrumJoint::TakeImpulse(btScalar impulse) {
  rate_mps += -inverse_mass() * impulse;
  btClamp(rate_mps, -max_rate_mps, max_rate_mps);
}

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse)
    : btMultiBodyConstraint(body, nullptr, prismatic_link, -1, /*numRows=*/1, /*isUnilateral=*/true,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
  m_maxAppliedImpulse = max_impulse;
}

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, DrumJoint* drum, btScalar max_impulse)
    : WinchConstraint(body, prismatic_link, max_impulse) {
  drum_ = drum;
}

void WinchConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  // the row acts on the prismatic joint's own velocity coordinate
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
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
  btScalar* jacobian = jacobianA(0);
  jacobian[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = side;
  // the drum's motion is in the row's relative velocity; a kinematic winch's is the target
  const btScalar length = drum_ ? drum_->length_m : length_m_;
  const btScalar rate = drum_ ? btScalar(0) : rate_mps_;
  const btScalar gap = length - side * q;  // > 0: slack
  const btScalar correction = gap > 0 ? gap / info.m_timeStep : erp_ * gap / info.m_timeStep;
  const btScalar target_rate = rate + correction;

  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  // the other side of the row is the solver's fixed body (it moves nothing)
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  const btVector3 zero(0, 0, 0);
  // a pull shortens |q| (and pays the drum out): only negative impulses along the row
  const btScalar load_rate = fillMultiBodyConstraint(row, data, jacobian, nullptr, zero, zero, zero, zero,
                                                     /*posError=*/0, info, -m_maxAppliedImpulse, 0, false, 1,
                                                     false, target_rate);
  if (drum_) {
    // the drum's side, as Bullet fills a second multibody's: its Jacobian -1 on l, its
    // response -1/m, so the diagonal gains 1/m and the relative velocity -l dot (after
    // the base's six zero terms, which the + 0 keeps)
    const btScalar* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    btScalar load_diagonal = 0;
    for (int i = 0; i < m_jacSizeA; ++i) load_diagonal += jacobian[i] * response[i];
    row.m_jacDiagABInv = btScalar(1) / (load_diagonal + drum_->inverse_mass());
    const btScalar relative_rate = (load_rate + btScalar(0)) + -drum_->rate_mps;
    row.m_rhs = (target_rate - relative_rate) * row.m_jacDiagABInv;
  }
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  // the row is on joint coordinates: no Cartesian normal or lever arm (Bullet writes these
  // only into its constraint-force bookkeeping, which nothing reads)
  row.m_contactNormal1.setZero();
  row.m_contactNormal2.setZero();
  row.m_relpos1CrossNormal.setZero();
  row.m_relpos2CrossNormal.setZero();
}

}  // namespace heavesim::engine_detail
