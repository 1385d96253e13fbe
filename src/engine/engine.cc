#include "engine/engine.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/winch_constraint.h"

namespace heavesim {

namespace {

constexpr int kRopeLink = 0;  // spherical joint at the boom tip
constexpr int kLoadLink = 1;  // prismatic joint along the rope
constexpr int kDrumLink = 0;  // the drum body's one prismatic joint: rope paid out

btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 FromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btQuaternion ToBt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Quat FromBt(const btQuaternion& q) { return Quat(q.w(), q.x(), q.y(), q.z()); }

Vec3 BoxInertia(double mass_kg, const Vec3& size_m) {
  const Vec3 s2 = size_m.cwiseProduct(size_m);
  return mass_kg / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

// Bullet caches each link's world transform; after setting coordinates by hand they
// must be brought up to date before anything reads them
void UpdateCachedTransforms(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb.forwardKinematics(scratch_q, scratch_m);
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> lo;
  mb.updateCollisionObjectWorldTransforms(w2l, lo);
}

// the rope points along -z of the rope link's frame
const Vec3 kRopeAxisLocal(0.0, 0.0, -1.0);

}  // namespace

SwingAngles SwingAnglesFromRope(const Vec3& r) {
  // Formula (4), corrected (docs/paper-notes.md): r = L (sin a cos b, -sin b, -cos a cos b), z up
  const double length = r.norm();
  SwingAngles out;
  if (length <= 0.0) return out;
  out.beta_rad = std::asin(std::clamp(-r.y() / length, -1.0, 1.0));
  out.alpha_rad = std::atan2(r.x(), -r.z());
  return out;
}

Vec3 RopeVectorFromAngles(double length_m, const SwingAngles& a) {
  return length_m * Vec3(std::sin(a.alpha_rad) * std::cos(a.beta_rad), -std::sin(a.beta_rad),
                         -std::cos(a.alpha_rad) * std::cos(a.beta_rad));
}

// Owns every Bullet object (declaration order is destruction order in reverse).
struct Engine::Impl {
  EngineDef def;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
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

namespace {

// Bullet's defaults are wrong for a crane (docs/toolchain.md): no artificial damping,
// no velocity cap that a swinging 25 m rope could reach
void ClearBulletDefaults(btMultiBody& mb) {
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(1e4);
  mb.setMaxAppliedImpulse(1e30);
  mb.setHasSelfCollision(false);
  mb.setUseGyroTerm(true);
  mb.setCanSleep(false);
}

// The drum: a fixed base and one prismatic joint whose coordinate is the rope paid out.
// It is not a link of the hull's tree on purpose: a link there would be carried by the
// hull's heave and feel it as a pseudo-force on the rope coordinate, which a rotating,
// balanced drum does not (its reaction on the hull, the gear torque, is an internal
// moment of ~1e-4 of the wave moments and is left out).
std::unique_ptr<btMultiBody> MakeDrum(const DrumDef& d, double length_m) {
  auto drum = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), /*fixedBase=*/true, /*canSleep=*/false);
  const btScalar m = d.reflected_mass_kg;
  drum->setupPrismatic(kDrumLink, m, btVector3(m, m, m), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                       btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  drum->finalizeMultiDof();
  ClearBulletDefaults(*drum);
  drum->setJointPos(kDrumLink, length_m);
  return drum;
}

}  // namespace

Engine::Engine(const EngineDef& def) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.def = def;
  if (!(def.time_step_s > 0.0)) throw std::invalid_argument("engine: time step must be > 0");
  // gravity is applied per body by hand (added mass must not weigh anything)
  m.world.setGravity(btVector3(0, 0, 0));

  // hull as floating base: Bullet's single translational mass carries the heave added
  // mass; surge and sway get the difference back as an explicit force in Step()
  m.bullet_translational_mass_kg = def.hull_mass_kg + def.hull_added_mass_kg.z();
  const Vec3 base_inertia = def.hull_inertia_kgm2 + def.hull_added_inertia_kgm2;
  m.body = std::make_unique<btMultiBody>(2, m.bullet_translational_mass_kg, ToBt(base_inertia),
                                         def.hull_fixed, /*canSleep=*/false);
  btMultiBody& mb = *m.body;
  mb.setBasePos(ToBt(def.hull_initial_pose.position_m));
  mb.setWorldToBaseRot(ToBt(def.hull_initial_pose.orientation.conjugate()));

  // link 0: spherical joint at the boom tip; its small mass sits on the pivot so it
  // adds nothing to the swing, only keeps the articulated inertia regular
  m.rope_link_mass_kg = def.rope_link_mass_kg;
  const Vec3 rope_link_inertia = Vec3::Constant(1e-3 * def.rope_link_mass_kg);
  mb.setupSpherical(kRopeLink, def.rope_link_mass_kg, ToBt(rope_link_inertia), -1,
                    btQuaternion::getIdentity(), ToBt(def.boom_tip_from_cog_m), btVector3(0, 0, 0),
                    /*disableParentCollision=*/true);
  // link 1: prismatic along the rope; the load hangs rigidly on the rope line
  m.load_inertia_kgm2 = BoxInertia(def.payload_mass_kg, def.payload_size_m);
  mb.setupPrismatic(kLoadLink, def.payload_mass_kg, ToBt(m.load_inertia_kgm2), kRopeLink,
                    btQuaternion::getIdentity(), ToBt(kRopeAxisLocal), btVector3(0, 0, 0),
                    btVector3(0, 0, 0), true);
  mb.finalizeMultiDof();

  ClearBulletDefaults(mb);

  // initial rope direction: the swing angles are world-frame, the joint is hull-relative
  const Vec3 dir_world = RopeVectorFromAngles(1.0, {def.initial_alpha_rad, def.initial_beta_rad});
  const Vec3 dir_hull = def.hull_initial_pose.orientation.conjugate() * dir_world;
  const Quat joint = Quat::FromTwoVectors(kRopeAxisLocal, dir_hull);
  const btQuaternion jq = ToBt(joint);
  const btScalar jq_xyzw[4] = {jq.x(), jq.y(), jq.z(), jq.w()};
  mb.setJointPosMultiDof(kRopeLink, jq_xyzw);
  // an elastic rope starts stretched by the load's weight (static stretch m g l / EA)
  const double stretch = def.rope_axial_stiffness_N > 0.0
                             ? def.payload_mass_kg * def.gravity_mps2 * def.rope_length_m / def.rope_axial_stiffness_N
                             : 0.0;
  mb.setJointPos(kLoadLink, def.rope_length_m + stretch);

  m.world.addMultiBody(&mb);
  m.AddColliders(mb);
  // forward kinematics so the cached transforms (and the first ReadState) are right
  UpdateCachedTransforms(mb);
  if (def.drum.enabled()) {
    m.drum = MakeDrum(def.drum, def.rope_length_m);
    m.world.addMultiBody(m.drum.get());
    m.AddColliders(*m.drum);
    UpdateCachedTransforms(*m.drum);
  }

  m.winch_length_m = def.rope_length_m;
  if (def.rope_axial_stiffness_N <= 0.0) {
    m.winch = m.drum ? std::make_unique<engine_detail::WinchConstraint>(&mb, kLoadLink, m.drum.get(), kDrumLink, 1e30)
                     : std::make_unique<engine_detail::WinchConstraint>(&mb, kLoadLink, 1e30);
    m.winch->SetTarget(def.rope_length_m, 0.0);
    m.world.addMultiBodyConstraint(m.winch.get());
  }
  // one constraint row (the winch): one solver pass is exact, more only recompute it
  m.world.getSolverInfo().m_numIterations = 1;

  ReadState();
  state_.rope_tension_N = def.payload_mass_kg * def.gravity_mps2;  // at rest; replaced by the first step
  m.previous_hull_velocity = state_.hull_twist.linear_mps;
}

Engine::~Engine() = default;

void Engine::SetHullWrench(const Wrench& wrench) { impl_->hull_wrench = wrench; }

void Engine::SetWinch(double length_m, double rate_mps) {
  if (impl_->drum) throw std::logic_error("engine: SetWinch on a drum winch (use SetWinchForce)");
  impl_->winch_length_m = length_m;
  impl_->winch_rate_mps = rate_mps;
}

void Engine::SetWinchForce(double force_N) {
  if (!impl_->drum) throw std::logic_error("engine: SetWinchForce on a kinematic winch (use SetWinch)");
  impl_->winch_force_N = force_N;
}

bool Engine::has_drum() const { return impl_->drum != nullptr; }

void Engine::Step() {
  Impl& m = *impl_;
  btMultiBody& mb = *m.body;
  const double dt = m.def.time_step_s;
  const double g = m.def.gravity_mps2;
  const btVector3 down(0, 0, -g);

  // hull: hydro wrench + true weight + the surge/sway added-mass correction
  if (!m.def.hull_fixed) {
    Vec3 force = m.hull_wrench.force_N + Vec3(0, 0, -m.def.hull_mass_kg * g);
    const Quat& q_hull = state_.hull_cog.orientation;
    const Vec3 accel_body = q_hull.conjugate() * state_.hull_acceleration_mps2;
    const Vec3 excess = Vec3(m.def.hull_added_mass_kg.z() - m.def.hull_added_mass_kg.x(),
                             m.def.hull_added_mass_kg.z() - m.def.hull_added_mass_kg.y(), 0.0);
    force += q_hull * excess.cwiseProduct(Vec3(accel_body.x(), accel_body.y(), 0.0));
    mb.addBaseForce(ToBt(force));
    mb.addBaseTorque(ToBt(m.hull_wrench.moment_Nm));
  }
  mb.addLinkForce(kRopeLink, down * m.rope_link_mass_kg);
  mb.addLinkForce(kLoadLink, down * m.def.payload_mass_kg);

  // winch
  const double q = mb.getJointPos(kLoadLink);
  const double q_dot = mb.getJointVel(kLoadLink);
  const double l = m.paid_out_m();
  const double l_dot = m.paid_out_rate_mps();
  double elastic_tension = 0.0;
  if (m.winch) {
    m.winch->SetTarget(m.winch_length_m, m.winch_rate_mps);
  } else {
    // OrcaFlex-style winch law: tension = max(0, EA/l (q - l) + c (q_dot - l_dot))
    const double stiffness = m.def.rope_axial_stiffness_N / l;
    const double damping = 2.0 * m.def.rope_axial_damping_ratio * std::sqrt(stiffness * m.def.payload_mass_kg);
    elastic_tension = std::max(0.0, stiffness * (q - l) + damping * (q_dot - l_dot));
    mb.addJointTorque(kLoadLink, -elastic_tension);
    if (m.drum) m.drum->addJointTorque(kDrumLink, elastic_tension);
  }
  // the drive's force and the gearbox's viscous friction (explicit: b dt / M ~ 1e-4)
  if (m.drum) m.drum->addJointTorque(kDrumLink, m.winch_force_N - m.def.drum.reflected_damping_Nspm * l_dot);

  m.world.stepSimulation(dt, 0, dt);

  if (m.winch) {
    m.last_tension_N = -m.winch->getAppliedImpulse(0) / dt;
  } else {
    m.last_tension_N = elastic_tension;
  }
  state_.time_s += dt;
  state_.steps += 1;
  ReadState();
}

void Engine::ReadState() {
  Impl& m = *impl_;
  const btMultiBody& mb = *m.body;
  const double dt = m.def.time_step_s;

  state_.hull_cog.position_m = FromBt(mb.getBasePos());
  state_.hull_cog.orientation = FromBt(mb.getWorldToBaseRot().inverse()).normalized();
  const Vec3 v_hull = FromBt(mb.getBaseVel());
  state_.hull_acceleration_mps2 = (v_hull - m.previous_hull_velocity) / dt;
  m.previous_hull_velocity = v_hull;
  state_.hull_twist.linear_mps = v_hull;
  state_.hull_twist.angular_rad_s = FromBt(mb.getBaseOmega());

  const Quat& q_hull = state_.hull_cog.orientation;
  const Vec3 tip_offset = q_hull * m.def.boom_tip_from_cog_m;
  state_.boom_tip_m = state_.hull_cog.position_m + tip_offset;
  state_.boom_tip_velocity_mps = v_hull + state_.hull_twist.angular_rad_s.cross(tip_offset);

  // rope link orientation = hull * joint rotation; the load sits q along its -z
  const btScalar* jq = mb.getJointPosMultiDof(kRopeLink);
  const Quat joint(jq[3], jq[0], jq[1], jq[2]);
  const Quat rope_orientation = (q_hull * joint).normalized();
  const double q = mb.getJointPos(kLoadLink);
  const Vec3 dir = rope_orientation * kRopeAxisLocal;
  state_.load.position_m = state_.boom_tip_m + q * dir;
  state_.load.orientation = rope_orientation;

  // link velocities from Bullet's own tree recursion (in each link's frame)
  btVector3 omega[3];
  btVector3 vel[3];
  mb.compTreeLinkVelocities(omega, vel);
  state_.load_twist.angular_rad_s = rope_orientation * FromBt(omega[1 + kLoadLink]);
  state_.load_twist.linear_mps = rope_orientation * FromBt(vel[1 + kLoadLink]);

  state_.rope_length_m = q;
  state_.rope_rate_mps = mb.getJointVel(kLoadLink);
  state_.winch_length_m = m.paid_out_m();
  state_.winch_rate_mps = m.paid_out_rate_mps();
  state_.rope_tension_N = m.last_tension_N;
  state_.rope_slack = m.last_tension_N <= 0.0;
}

void Engine::SaveState(StateWriter& out) const {
  const Impl& m = *impl_;
  const btMultiBody& mb = *m.body;
  out.Tag(0x454e4732);  // "ENG2"
  // base: position, world-to-base rotation, linear and angular velocity
  const btVector3 p = mb.getBasePos(), v = mb.getBaseVel(), w = mb.getBaseOmega();
  const btQuaternion q = mb.getWorldToBaseRot();
  for (double x : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z()}) out.Put(x);
  // joints: the spherical joint's quaternion and rates, the prismatic coordinate and rate
  for (int link = 0; link < mb.getNumLinks(); ++link) {
    const btScalar* jq = mb.getJointPosMultiDof(link);
    const btScalar* jv = mb.getJointVelMultiDof(link);
    for (int i = 0; i < mb.getLink(link).m_posVarCount; ++i) out.Put<double>(jq[i]);
    for (int i = 0; i < mb.getLink(link).m_dofCount; ++i) out.Put<double>(jv[i]);
  }
  if (m.drum) {
    out.Put(m.drum_length_m());
    out.Put(m.drum_rate_mps());
  }
  out.Put(m.hull_wrench);
  out.Put(m.winch_length_m);
  out.Put(m.winch_rate_mps);
  out.Put(m.winch_force_N);
  out.Put(m.previous_hull_velocity);
  out.Put(m.last_tension_N);
  out.Put(state_.time_s);
  out.Put(state_.steps);
  out.Put(state_.hull_acceleration_mps2);
}

void Engine::LoadState(StateReader& in) {
  Impl& m = *impl_;
  btMultiBody& mb = *m.body;
  in.ExpectTag(0x454e4732, "the engine");
  double b[13];
  for (double& x : b) in.Get(x);
  mb.setBasePos(btVector3(b[0], b[1], b[2]));
  mb.setWorldToBaseRot(btQuaternion(b[3], b[4], b[5], b[6]));
  mb.setBaseVel(btVector3(b[7], b[8], b[9]));
  mb.setBaseOmega(btVector3(b[10], b[11], b[12]));
  for (int link = 0; link < mb.getNumLinks(); ++link) {
    btScalar jq[4] = {0, 0, 0, 0}, jv[3] = {0, 0, 0};
    for (int i = 0; i < mb.getLink(link).m_posVarCount; ++i) jq[i] = in.Get<double>();
    for (int i = 0; i < mb.getLink(link).m_dofCount; ++i) jv[i] = in.Get<double>();
    mb.setJointPosMultiDof(link, jq);
    mb.setJointVelMultiDof(link, jv);
  }
  if (m.drum) {
    m.drum->setJointPos(kDrumLink, in.Get<double>());
    m.drum->setJointVel(kDrumLink, in.Get<double>());
    UpdateCachedTransforms(*m.drum);
  }
  in.Get(m.hull_wrench);
  in.Get(m.winch_length_m);
  in.Get(m.winch_rate_mps);
  in.Get(m.winch_force_N);
  // the cached link transforms follow the restored coordinates
  UpdateCachedTransforms(mb);
  Vec3 previous_velocity;
  in.Get(previous_velocity);
  in.Get(m.last_tension_N);
  in.Get(state_.time_s);
  in.Get(state_.steps);
  Vec3 acceleration;
  in.Get(acceleration);
  // ReadState derives the acceleration from the previous velocity: give it the saved one
  // that ReadState of the saved step used, then put the saved values back exactly
  m.previous_hull_velocity = previous_velocity;
  ReadState();
  m.previous_hull_velocity = previous_velocity;
  state_.hull_acceleration_mps2 = acceleration;
}

double Engine::LoadEnergy() const {
  const Impl& m = *impl_;
  const double g = m.def.gravity_mps2;
  const Vec3 w_body = state_.load.orientation.conjugate() * state_.load_twist.angular_rad_s;
  const double kinetic = 0.5 * m.def.payload_mass_kg * state_.load_twist.linear_mps.squaredNorm() +
                         0.5 * w_body.dot(m.load_inertia_kgm2.cwiseProduct(w_body));
  const double potential = m.def.payload_mass_kg * g * state_.load.position_m.z() +
                           m.rope_link_mass_kg * g * state_.boom_tip_m.z();
  return kinetic + potential;
}

int Engine::ScalarBytes() { return static_cast<int>(sizeof(btScalar)); }

bool Engine::LibraryLayoutAgrees() {
  // a body constructed inside the library, read back through inline accessors: with a
  // float/double mismatch between headers and library the fields land elsewhere
  btSphereShape shape(1.0);
  btRigidBody::btRigidBodyConstructionInfo info(4.0, nullptr, &shape, btVector3(1, 2, 3));
  btRigidBody rb(info);
  return rb.getInvMass() == btScalar(0.25) && rb.getLocalInertia() == btVector3(1, 2, 3) &&
         rb.getFriction() == info.m_friction;
}

}  // namespace heavesim
