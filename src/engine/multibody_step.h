// A btMultiBodyDynamicsWorld's step for multibodies that neither collide nor sleep.
// Private to the engine block (includes Bullet).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

namespace heavesim::engine_detail {

/// Nothing in HeaveSim collides (the seabed is a force of our own) and nothing sleeps,
/// so most of a btMultiBodyDynamicsWorld's step has no reader: the broadphase and the
/// collision pass, the simulation islands (built from link colliders that exist only
/// for them), the activation states, the profiler's samples. That machinery cost as
/// much as a third of Bullet's time in a closed-loop run. Step makes the calls of
/// btMultiBodyDynamicsWorld::stepSimulation(dt, 0, dt) that move something, in its
/// order (Bullet 3.24: solveExternalForces, solveInternalConstraints,
/// integrateMultiBodyTransforms, clearForces), for a world whose gravity is zero.
/// tests/engine/multibody_step_test.cc holds it, bit for bit, to a world stepped beside it.
/// It does not keep the links' cached world transforms (m_cachedWorldTransform): call
/// forwardKinematics before reading them.
class MultiBodyStepper {
 public:
  /// A world's solver settings with `iterations` solver passes.
  MultiBodyStepper(double time_step_s, int iterations);

  /// One step of `bodies` (in a world's order of addMultiBody) under their applied
  /// forces and `constraints`; the forces are cleared afterwards, as a world does.
  void Step(btMultiBody* const* bodies, int num_bodies, btMultiBodyConstraint* const* constraints,
            int num_constraints);

  const btContactSolverInfo& solver_info() const { return info_; }

 private:
  btMultiBodyConstraintSolver solver_;
  btContactSolverInfo info_;
  // a static object handed to the solver so that it makes its fixed solver body, the
  // side of a row on one multibody (a world's link colliders make it there)
  btCollisionObject fixed_object_;
  // Bullet's scratch space for the articulated-body pass
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace heavesim::engine_detail
