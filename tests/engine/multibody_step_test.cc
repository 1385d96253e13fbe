// MultiBodyStepper, WinchConstraint and DrumJoint against the Bullet world they stand in
// for: the engine's bodies (a floating hull with a spherical rope joint and a prismatic
// load joint) built twice under the same forces. One copy is stepped by a
// btMultiBodyDynamicsWorld (with the link colliders its islands need), its rope a
// btMultiBodyConstraint solved by Bullet's multibody solver, and, for the drum rig, the
// drum as Bullet would carry it: a second multibody on a fixed base, the row's other
// side. The other copy is stepped as the engine steps it: MultiBodyStepper, the engine's
// own solve of the row and a DrumJoint. The engine claims the world's arithmetic, so the
// comparison is exact (EXPECT_EQ on doubles, no tolerance): a Bullet release that changes
// its world step, its solver or its multibody pass fails here first.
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
constexpr double kDrumMass = 1344.0;

// The rope's row as a Bullet constraint, for the world (the engine's row before it solved
// the row itself): +side on the load's joint; with a drum multibody -1 on its joint and the
// drum's motion in the relative velocity, without one the solver's fixed body on the other
// side and the commanded length and rate in the target
class BulletWinchRow final : public btMultiBodyConstraint {
 public:
  BulletWinchRow(btMultiBody* body, btMultiBody* drum)
      : btMultiBodyConstraint(body, drum, 1, drum ? 0 : -1, 1, true, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
    m_maxAppliedImpulse = 1e30;
  }
  void SetTarget(btScalar length_m, btScalar rate_mps) {
    length_m_ = length_m;
    rate_mps_ = rate_mps;
  }
  void finalizeMultiDof() override {
    allocateJacobiansMultiDof();
    jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
    if (m_bodyB) jacobianB(0)[6 + m_bodyB->getLink(m_linkB).m_dofOffset] = -1;
    m_numDofsFinalized = m_jacSizeBoth;
  }
  int getIslandIdA() const override { return m_bodyA->getLink(m_linkA).m_collider->getIslandTag(); }
  int getIslandIdB() const override {
    return m_bodyB ? m_bodyB->getLink(m_linkB).m_collider->getIslandTag() : -1;
  }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    const btScalar q = m_bodyA->getJointPosMultiDof(m_linkA)[0];
    const btScalar side = q < 0 ? btScalar(-1) : btScalar(1);
    jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = side;
    const btScalar length = m_bodyB ? m_bodyB->getJointPosMultiDof(m_linkB)[0] : length_m_;
    const btScalar rate = m_bodyB ? btScalar(0) : rate_mps_;
    const btScalar gap = length - side * q;
    const btScalar target_rate = rate + (gap > 0 ? gap / info.m_timeStep : btScalar(0.2) * gap / info.m_timeStep);
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_solverBodyIdA = data.m_fixedBodyId;
    row.m_solverBodyIdB = data.m_fixedBodyId;
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(row, data, jacobianA(0), m_bodyB ? jacobianB(0) : nullptr, zero, zero, zero, zero, 0,
                            info, -m_maxAppliedImpulse, 0, false, 1, false, target_rate);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 0;
    row.m_contactNormal2.setZero();
    row.m_relpos2CrossNormal.setZero();
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  btScalar length_m_ = 0, rate_mps_ = 0;
};

// the engine's multibody, its drum and its winch row (src/engine/engine.cc, smaller
// numbers); as_bullet_drum: the drum as Bullet's own second multibody (the world's copy)
struct Rig {
  std::unique_ptr<btMultiBody> hull;
  std::unique_ptr<btMultiBody> drum_body;  // the world's drum
  std::unique_ptr<DrumJoint> drum;         // the engine's drum
  std::unique_ptr<BulletWinchRow> world_winch;
  std::unique_ptr<WinchConstraint> winch;

  Rig(bool with_drum, bool as_bullet_drum) {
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
    if (as_bullet_drum) {
      if (with_drum) {
        drum_body = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), /*fixedBase=*/true, /*canSleep=*/false);
        drum_body->setupPrismatic(0, kDrumMass, btVector3(kDrumMass, kDrumMass, kDrumMass), -1,
                                  btQuaternion::getIdentity(), btVector3(0, 0, 1), btVector3(0, 0, 0),
                                  btVector3(0, 0, 0), true);
        drum_body->finalizeMultiDof();
        Quiet(*drum_body);
        drum_body->setJointPos(0, kRopeLength);
      }
      world_winch = std::make_unique<BulletWinchRow>(hull.get(), drum_body.get());
    } else if (with_drum) {
      drum = std::make_unique<DrumJoint>();
      drum->mass_kg = kDrumMass;
      drum->length_m = kRopeLength;
      drum->max_rate_mps = 1e4;
      winch = std::make_unique<WinchConstraint>(hull.get(), 1, drum.get(), 1e30);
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
    const double length = kRopeLength + 0.8 * std::sin(3.0 * t), rate = 2.4 * std::cos(3.0 * t);
    if (drum_body) drum_body->addJointTorque(0, pull);
    if (drum) drum->AddForce(pull);
    if (world_winch && !drum_body) world_winch->SetTarget(length, rate);
    if (winch && !drum) winch->SetTarget(length, rate);
  }

  double Impulse() const { return world_winch ? world_winch->getAppliedImpulse(0) : winch->applied_impulse(); }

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
    if (drum_body) {
      out.push_back(drum_body->getJointPos(0));
      out.push_back(drum_body->getJointVel(0));
    }
    if (drum) {
      out.push_back(drum->length_m);
      out.push_back(drum->rate_mps);
    }
    out.push_back(Impulse());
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
    if (rig->drum_body) Add(*rig->drum_body);
    world.addMultiBodyConstraint(rig->world_winch.get());
  }
  ~World() {
    world.removeMultiBodyConstraint(rig->world_winch.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (rig->drum_body) world.removeMultiBody(rig->drum_body.get());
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
  Rig in_world(with_drum, /*as_bullet_drum=*/true), stepped(with_drum, /*as_bullet_drum=*/false);
  World world(&in_world);
  MultiBodyStepper stepper(kDt);
  int slack_steps = 0;
  for (int k = 0; k < 4000; ++k) {
    in_world.ApplyForces(k);
    stepped.ApplyForces(k);
    world.world.stepSimulation(kDt, 0, kDt);
    // the engine's order (Engine::Step)
    if (stepped.drum) stepped.drum->StepFree(kDt);
    stepper.Step(*stepped.hull, stepped.winch.get());
    if (stepped.drum) stepped.drum->StepPosition(kDt);
    const std::vector<double> a = in_world.Coordinates(), b = stepped.Coordinates();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "coordinate " << i << " at step " << k;
    slack_steps += a.back() == 0.0 ? 1 : 0;
  }
  // the comparison covered both of the rope's states
  EXPECT_GT(slack_steps, 10);
  EXPECT_LT(slack_steps, 3990);
}

TEST(MultiBodyStepper, StepsTheDrumRigAsABulletWorldWithADrumMultibodyDoes) { ExpectSameTrajectory(true); }

TEST(MultiBodyStepper, StepsTheKinematicWinchRigAsABulletWorldDoes) { ExpectSameTrajectory(false); }

}  // namespace
}  // namespace heavesim::engine_detail
