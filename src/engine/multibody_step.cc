#include "engine/multibody_step.h"

namespace heavesim::engine_detail {

void MultiBodyStepper::Step(btMultiBody& body, WinchConstraint* winch) {
  // solveExternalForces: the velocities under the applied forces alone (Featherstone's
  // articulated-body pass). The world's forwardKinematics and clearConstraintForces before
  // it are left out: they refresh only the links' cached world transforms and the
  // constraint-force bookkeeping, which the pass does not read (it reads the
  // parent-relative caches that stepPositionsMultiDof refreshes) and nothing of
  // HeaveSim's reads either (the winch row is on joint coordinates)
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt_, scratch_r_, scratch_v_, scratch_m_,
                                                            /*isConstraintPass=*/false,
                                                            /*jointFeedbackInWorldSpace=*/false,
                                                            /*jointFeedbackInJointFrame=*/false);
  // solveInternalConstraints: the row's impulse and the velocity change it makes
  if (winch) winch->Solve(dt_);
  body.processDeltaVeeMultiDof2();
  // integrateMultiBodyTransforms (the split velocities are zero without split impulses,
  // but the world adds and removes them, and so the bytes follow it)
  body.addSplitV();
  body.stepPositionsMultiDof(dt_);
  body.substractSplitV();
  // clearForces
  body.clearForcesAndTorques();
}

}  // namespace heavesim::engine_detail
