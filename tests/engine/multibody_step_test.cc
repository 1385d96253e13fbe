// MultiBodyStepper against the Bullet world it stands in for: the engine's bodies (a
// floating hull with a spherical rope joint and a prismatic load joint; the drum on a
// fixed base) built twice, one copy stepped by a btMultiBodyDynamicsWorld (with the link
// colliders its islands need), the other by MultiBodyStepper, under the same forces. The
// stepper claims the world's arithmetic, so the comparison is exact (EXPECT_EQ on
// doubles, no tolerance): a Bullet release that changes its world step fails here first.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/multibody_step.h"
#include "engine/winch_constraint.h"

namespace heavesim::engine_detail {
namespace {

constexpr double kDt = 1e-3;
constexpr double kRopeLength = 25.0;
constexpr double kLoadMass = 1000.0;

// the engine's two multibodies and its winch row (src/engine/engine.cc, smaller numbers)
struct Rig {
  std::unique_ptr<btMultiBody> hull;
  std::unique_ptr<btMultiBody> drum;
  std::unique_ptr<WinchConstraint> winch;

  explicit Rig(bool with_drum) {
    hull = std::make_unique<btMultiBody>(2, 2.0e6, btVector3(3e8, 4e8, 5e8), /*fixedBase=*/false,
                                         /*canSleep=*/false);
    hull->setupSpherical(0, 1.0, btVector3(1e-3, 1e-3, 1e-3), -1, btQuaternion::getIdentity(),
                         btVector3(10, 0, 30), btVector3(0, 0, 0), true);
    hull->setupPrismatic(1, kLoadMass, btVector3(200, 200, 200), 0, btQuaternion::getIdentity(),
                         btVector3(0, 0, -1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    hull->finalizeMultiDof();
    Quiet(*hull);
    const btQuaternion tilt(btVector3(1, 0.5, 0).normalized(), 0.2);
    const btScalar q[4] = {tilt.x(), tilt.y(), tilt.z(), tilt.w()};
    hull->setJointPosMultiDof(0, q);
    hull->setJointPos(1, kRopeLength);
    if (with_drum) {
      drum = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), /*fixedBase=*/true, /*canSleep=*/false);
      drum->setupPrismatic(0, 1344.0, btVector3(1344, 1344, 1344), -1, btQuaternion::getIdentity(),
                           btVector3(0, 0, 1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
      drum->finalizeMultiDof();
      Quiet(*drum);
      drum->setJointPos(0, kRopeLength);
      winch = std::make_unique<WinchConstraint>(hull.get(), 1, drum.get(), 0, 1e30);
    } else {
      winch = std::make_unique<WinchConstraint>(hull.get(), 1, 1e30);
    }
  }

  static void Quiet(btMultiBody& mb) {
    mb.setLinearDamping(0);
    mb.setAngularDamping(0);
    mb.setMaxCoordinateVelocity(1e4);
    mb.setMaxAppliedImpulse(1e30);
    mb.setUseGyroTerm(true);
    mb.setCanSleep(false);
  }

  // a rolling, heaving hull, the load's weight, a winch that reels and pays out hard
  // enough for the rope to go slack and be caught again
  void ApplyForces(int step) {
    const double t = step * kDt;
    hull->addBaseForce(btVector3(1e5 * std::sin(0.7 * t), 2e5 * std::cos(0.5 * t), 3e6 * std::sin(0.9 * t)));
    hull->addBaseTorque(btVector3(4e7 * std::sin(0.6 * t), 1e7 * std::cos(0.8 * t), 2e6 * std::sin(0.3 * t)));
    hull->addLinkForce(0, btVector3(0, 0, -9.81));
    hull->addLinkForce(1, btVector3(300.0 * std::sin(2.0 * t), 0, -kLoadMass * 9.81));
    const double pull = 2.0e4 * std::sin(3.0 * t);
    if (drum) {
      drum->addJointTorque(0, pull);
    } else {
      winch->SetTarget(kRopeLength + 0.8 * std::sin(3.0 * t), 2.4 * std::cos(3.0 * t));
    }
  }

  std::vector<double> Coordinates() const {
    std::vector<double> out;
    const btVector3 p = hull->getBasePos(), v = hull->getBaseVel(), w = hull->getBaseOmega();
    const btQuaternion r = hull->getWorldToBaseRot();
    for (double x : {p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z(), r.x(), r.y(), r.z(), r.w()})
      out.push_back(x);
    for (int link = 0; link < 2; ++link) {
      for (int i = 0; i < hull->getLink(link).m_posVarCount; ++i) out.push_back(hull->getJointPosMultiDof(link)[i]);
      for (int i = 0; i < hull->getLink(link).m_dofCount; ++i) out.push_back(hull->getJointVelMultiDof(link)[i]);
    }
    if (drum) {
      out.push_back(drum->getJointPos(0));
      out.push_back(drum->getJointVel(0));
    }
    out.push_back(winch->getAppliedImpulse(0));
    return out;
  }
};

// a Bullet world as its examples build one, with zero gravity and link colliders that
// collide with nothing (what the engine stepped before MultiBodyStepper)
struct World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape marker{0.1};
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  Rig* rig;

  explicit World(Rig* r) : rig(r) {
    world.setGravity(btVector3(0, 0, 0));
    world.getSolverInfo().m_numIterations = 1;
    Add(*rig->hull);
    if (rig->drum) Add(*rig->drum);
    world.addMultiBodyConstraint(rig->winch.get());
  }
  ~World() {
    world.removeMultiBodyConstraint(rig->winch.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (rig->drum) world.removeMultiBody(rig->drum.get());
    world.removeMultiBody(rig->hull.get());
  }
  void Add(btMultiBody& mb) {
    world.addMultiBody(&mb);
    for (int link = -1; link < mb.getNumLinks(); ++link) {
      auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
      col->setCollisionShape(&marker);
      world.addCollisionObject(col.get(), 0, 0);
      if (link < 0)
        mb.setBaseCollider(col.get());
      else
        mb.getLink(link).m_collider = col.get();
      colliders.push_back(std::move(col));
    }
  }
};

void ExpectSameTrajectory(bool with_drum) {
  Rig in_world(with_drum), stepped(with_drum);
  World world(&in_world);
  MultiBodyStepper stepper(kDt, 1);
  int slack_steps = 0;
  for (int k = 0; k < 4000; ++k) {
    in_world.ApplyForces(k);
    stepped.ApplyForces(k);
    world.world.stepSimulation(kDt, 0, kDt);
    btMultiBody* bodies[2] = {stepped.hull.get(), stepped.drum.get()};
    btMultiBodyConstraint* constraints[1] = {stepped.winch.get()};
    stepper.Step(bodies, with_drum ? 2 : 1, constraints, 1);
    const std::vector<double> a = in_world.Coordinates(), b = stepped.Coordinates();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "coordinate " << i << " at step " << k;
    slack_steps += a.back() == 0.0 ? 1 : 0;
  }
  // the comparison covered both of the rope's states
  EXPECT_GT(slack_steps, 10);
  EXPECT_LT(slack_steps, 3990);
}

TEST(MultiBodyStepper, StepsTheDrumRigAsABulletWorldDoes) { ExpectSameTrajectory(true); }

TEST(MultiBodyStepper, StepsTheKinematicWinchRigAsABulletWorldDoes) { ExpectSameTrajectory(false); }

}  // namespace
}  // namespace heavesim::engine_detail
