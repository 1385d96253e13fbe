// A btMultiBodyDynamicsWorld's step for a multibody that neither collides nor sleeps, with
// the winch row. Private to the engine block (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include "engine/winch_constraint.h"

namespace heavesim::engine_detail {

/// Nothing in HeaveSim collides (the seabed is a force of our own) and nothing sleeps,
/// so most of a btMultiBodyDynamicsWorld's step has no reader: the broadphase and the
/// collision pass, the simulation islands (built from link colliders that exist only
/// for them), the activation states, the profiler's samples. That machinery cost as
/// much as a third of Bullet's time in a closed-loop run. Step makes the calls of
/// btMultiBodyDynamicsWorld::stepSimulation(dt, 0, dt) that move something, in its
/// order (Bullet 3.24: solveExternalForces, solveInternalConstraints,
/// integrateMultiBodyTransforms, clearForces), for a world whose gravity is zero and
/// whose one constraint is the winch row (WinchConstraint::Solve stands in for the
/// solver). tests/engine/multibody_step_test.cc holds it, bit for bit, to a world stepped
/// beside it. It does not keep the links' cached world transforms (m_cachedWorldTransform)
/// or constraint forces: call forwardKinematics before reading the transforms.
class MultiBodyStepper {
 public:
  explicit MultiBodyStepper(double time_step_s) : dt_(time_step_s) {}

  /// One step of `body` under its applied forces and the winch row (none: null); the
  /// forces are cleared afterwards, as a world does.
  void Step(btMultiBody& body, WinchConstraint* winch);

 private:
  btScalar dt_;
  // Bullet's scratch space for the articulated-body pass
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace heavesim::engine_detail
