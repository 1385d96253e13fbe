// The engine's insides, shared by its two source files (engine.cc: building and
// stepping; engine_state.cc: saving and restoring): the Bullet objects and the small
// conversions. Included only in src/engine/*.cc.
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

#include "engine/engine.h"
#include "engine/winch_constraint.h"

namespace heavesim {

namespace engine_detail {


constexpr int kRopeLink = 0;  // spherical joint at the boom tip
constexpr int kLoadLink = 1;  // prismatic joint along the rope
constexpr int kDrumLink = 0;  // the drum body's one prismatic joint: rope paid out

inline btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 FromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
inline btQuaternion ToBt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
inline Quat FromBt(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }

inline Vec3 BoxInertia(double mass_kg, const Vec3& size_m) {
  const Vec3 s2 = size_m.cwiseProduct(size_m);
  return mass_kg / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

// Bullet caches each link's world transform; after setting coordinates by hand they
// must be brought up to date before anything reads them
inline void UpdateCachedTransforms(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb.forwardKinematics(scratch_q, scratch_m);
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> lo;
  mb.updateCollisionObjectWorldTransforms(w2l, lo);
}

// the rope points along -z of the rope link's frame
inline const Vec3 kRopeAxisLocal(0.0, 0.0, -1.0);


// Nothing in this world collides: the colliders exist only so that Bullet's islands hold
// the links (mask 0), and the seabed is a force of our own. So Bullet's collision machinery
// is sized and run for a world without contacts:
//   - its pools of 4096 contact manifolds and 4096 collision algorithms, megabytes written
//     at construction, shrink to 16 (a pool that runs out falls back to the heap);
//   - the brute-force broadphase over a few proxies, instead of a dynamic tree rebalanced
//     every step;
//   - the collision pass (AABBs, pairs) and the positions predicted for contacts and
//     continuous collision are skipped: they have no reader. The islands are built from
//     the colliders and the constraints alone.
inline btDefaultCollisionConstructionInfo SmallCollisionPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 16;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 16;
  return info;
}

class ContactFreeWorld final : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void performDiscreteCollisionDetection() override {}
  void predictUnconstraintMotion(btScalar) override {}
};

}  // namespace engine_detail

using namespace engine_detail;

// Owns every Bullet object (declaration order is destruction order in reverse).
struct Engine::Impl {
  EngineDef def;
  btDefaultCollisionConfiguration collision_config{SmallCollisionPools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btSimpleBroadphase broadphase{8};
  btMultiBodyConstraintSolver solver;
  ContactFreeWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btSphereShape marker_shape{0.1};  // colliders only exist so Bullet runs the link constraints
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btMultiBody> drum;  // null: kinematic winch
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<engine_detail::WinchConstraint> winch;
  Wrench hull_wrench;
  double winch_length_m = 0.0;  // kinematic target
  double winch_rate_mps = 0.0;
  double winch_force_N = 0.0;   // drum drive force
  double rope_link_mass_kg = 0.0;
  Vec3 load_inertia_kgm2 = Vec3::Zero();
  double bullet_translational_mass_kg = 0.0;
  Vec3 previous_hull_velocity = Vec3::Zero();
  double last_tension_N = 0.0;
  // load hydrodynamics: the water for the next step, the last step's added mass
  LoadWater load_water;
  double previous_added_mass_kg = 0.0;
  bool hydro_started = false;  // the first step takes its own added mass as the last

  ~Impl() {
    if (winch) world.removeMultiBodyConstraint(winch.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (drum) world.removeMultiBody(drum.get());
    if (body) world.removeMultiBody(body.get());
  }

  // colliders only exist so that Bullet's islands hold the links (mask 0: nothing collides)
  void AddColliders(btMultiBody& mb) {
    for (int link = -1; link < mb.getNumLinks(); ++link) {
      auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, link);
      col->setCollisionShape(&marker_shape);
      world.addCollisionObject(col.get(), /*group=*/0, /*mask=*/0);
      if (link < 0)
        mb.setBaseCollider(col.get());
      else
        mb.getLink(link).m_collider = col.get();
      colliders.push_back(std::move(col));
    }
  }

  double drum_length_m() const { return drum->getJointPos(kDrumLink); }
  double drum_rate_mps() const { return drum->getJointVel(kDrumLink); }
  double paid_out_m() const { return drum ? drum_length_m() : winch_length_m; }
  double paid_out_rate_mps() const { return drum ? drum_rate_mps() : winch_rate_mps; }
};

}  // namespace heavesim
