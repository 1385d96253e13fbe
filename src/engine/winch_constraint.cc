#include "engine/winch_constraint.h"

namespace heavesim::engine_detail {

// What Bullet's articulated-body pass computes for the joint of a fixed-base, one-link
// prismatic multibody with no damping, gravity or link forces: every spatial term but
// the joint's own is zero, so q_ddot = (1/D) (tau - 0) with D = m, and the velocity
// takes q_ddot dt (btMultiBody::applyDeltaVeeMultiDof, clamped to the cap)
void DrumJoint::StepFree(btScalar dt) {
  rate_mps += (inverse_mass() * force_N) * dt;
  btClamp(rate_mps, -max_rate_mps, max_rate_mps);
  force_N = 0;
}

// the solver's pass: the joint's response to a unit impulse on the row, -1/D, times the
// impulse, left in the joint's pending delta (from zero), which the step then adds to
// the velocity (btMultiBody::processDeltaVeeMultiDof2)
void DrumJoint::TakeImpulse(btScalar impulse) {
  const btScalar pending = btScalar(0) + -inverse_mass() * impulse;
  rate_mps += pending * btScalar(1);
  btClamp(rate_mps, -max_rate_mps, max_rate_mps);
}

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, btScalar max_impulse)
    : body_(body), link_(prismatic_link), max_impulse_(max_impulse) {
  const int n = 6 + body->getNumDofs();
  jacobian_.resize(n, btScalar(0));
  response_.resize(n, btScalar(0));
}

WinchConstraint::WinchConstraint(btMultiBody* body, int prismatic_link, DrumJoint* drum, btScalar max_impulse)
    : WinchConstraint(body, prismatic_link, max_impulse) {
  drum_ = drum;
}

// Each line below is a line of Bullet 3.24's btMultiBodyConstraint::fillMultiBodyConstraint
// and btMultiBodyConstraintSolver::resolveSingleConstraintRowGeneric for this row (a
// Jacobian on joint coordinates, no position error, relaxation and damping 1, no CFM, one
// pass from a zero impulse), in their order, so that the impulse has their bits
void WinchConstraint::Solve(btScalar dt) {
  const int n = 6 + body_->getNumDofs();
  const btScalar q = body_->getJointPosMultiDof(link_)[0];
  // the rope holds the load at a distance |q| <= l on either side of the boom tip: a slack
  // load flung over the tip (q < 0 along the joint's axis) is caught at q = -l, the row
  // then acting on -q
  const btScalar side = q < 0 ? btScalar(-1) : btScalar(1);
  jacobian_[6 + body_->getLink(link_).m_dofOffset] = side;
  // the drum's motion is in the row's relative velocity; a kinematic winch's is the target
  const btScalar length = drum_ ? drum_->length_m : length_m_;
  const btScalar rate = drum_ ? btScalar(0) : rate_mps_;
  const btScalar gap = length - side * q;  // > 0: slack
  const btScalar correction = gap > 0 ? gap / dt : erp_ * gap / dt;
  const btScalar target_rate = rate + correction;

  // the load's response to a unit impulse on the row, its effective mass and the row's
  // relative velocity
  body_->calcAccelerationDeltasMultiDof(&jacobian_[0], &response_[0], scratch_r_, scratch_v_);
  const btScalar* velocity = body_->getVelocityVector();
  btScalar load_diagonal = 0, relative_rate = 0;
  for (int i = 0; i < n; ++i) relative_rate += velocity[i] * jacobian_[i];
  for (int i = 0; i < n; ++i) load_diagonal += jacobian_[i] * response_[i];
  btScalar diagonal_inverse;
  if (drum_) {
    // the drum's side, as Bullet fills a second multibody's: its Jacobian -1 on l, its
    // response -1/m, so the diagonal gains 1/m and the relative velocity -l dot (after
    // the drum base's six zero terms, which the + 0 keeps)
    diagonal_inverse = btScalar(1) / (load_diagonal + drum_->inverse_mass());
    relative_rate = (relative_rate + btScalar(0)) + -drum_->rate_mps;
  } else {
    // the other side is the solver's fixed body: nothing to add
    const btScalar d = load_diagonal + btScalar(0);
    diagonal_inverse = d > SIMD_EPSILON ? btScalar(1) / d : btScalar(0);
  }
  // right-hand side: a zero position error's impulse (-0) and the velocity error's
  const btScalar rhs = btScalar(-0.0) + (target_rate - relative_rate) * btScalar(1) * diagonal_inverse;

  // one pass from a zero impulse: the pending deltas are zero, so the impulse is the
  // right-hand side, clamped to a pull
  btScalar delta_impulse = rhs;
  const btScalar lower = -max_impulse_, upper = 0;
  const btScalar sum = btScalar(0) + delta_impulse;
  if (sum < lower) {
    delta_impulse = lower - btScalar(0);
    applied_impulse_ = lower;
  } else if (sum > upper) {
    delta_impulse = upper - btScalar(0);
    applied_impulse_ = upper;
  } else {
    applied_impulse_ = sum;
  }
  body_->applyDeltaVeeMultiDof2(&response_[0], delta_impulse);
  if (drum_) drum_->TakeImpulse(delta_impulse);
}

}  // namespace heavesim::engine_detail
