#include "engine/multibody_step.h"

namespace heavesim::engine_detail {

MultiBodyStepper::MultiBodyStepper(double time_step_s, int iterations) {
  // what btMultiBodyDynamicsWorld's constructor sets, and the world's step its time step
  info_.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  info_.m_numIterations = iterations;
  info_.m_timeStep = time_step_s;
}

void MultiBodyStepper::Step(btMultiBody* const* bodies, int num_bodies, btMultiBodyConstraint* const* constraints,
                            int num_constraints) {
  const btScalar dt = info_.m_timeStep;
  // solveExternalForces: each body's velocities under its applied forces alone
  // (Featherstone's articulated-body pass). The world's forwardKinematics before it is left
  // out: it refreshes only the links' cached world transforms, which the pass does not read
  // (it reads the parent-relative caches that stepPositionsMultiDof refreshes) and nothing
  // of HeaveSim's reads either (the winch row is on joint coordinates)
  for (int i = 0; i < num_bodies; ++i) bodies[i]->clearConstraintForces();
  for (int i = 0; i < num_bodies; ++i)
    bodies[i]->computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt, scratch_r_, scratch_v_, scratch_m_,
                                                                   /*isConstraintPass=*/false,
                                                                   info_.m_jointFeedbackInWorldSpace,
                                                                   info_.m_jointFeedbackInJointFrame);
  // solveInternalConstraints: the constraint impulses and the velocity change they make
  // (no manifolds or rigid-body constraints take part; the one static object gives the
  // solver its fixed body)
  if (num_constraints > 0) {
    btCollisionObject* fixed[1] = {&fixed_object_};
    solver_.solveMultiBodyGroup(fixed, 1, nullptr, 0, nullptr, 0, const_cast<btMultiBodyConstraint**>(constraints),
                                num_constraints, info_, nullptr, nullptr);
  }
  for (int i = 0; i < num_bodies; ++i) bodies[i]->processDeltaVeeMultiDof2();
  // integrateMultiBodyTransforms (the split velocities are zero without split impulses,
  // but the world adds and removes them, and so the bytes follow it)
  for (int i = 0; i < num_bodies; ++i) {
    bodies[i]->addSplitV();
    bodies[i]->stepPositionsMultiDof(dt);
    bodies[i]->substractSplitV();
  }
  // clearForces
  for (int i = 0; i < num_bodies; ++i) bodies[i]->clearForcesAndTorques();
}

}  // namespace heavesim::engine_detail
