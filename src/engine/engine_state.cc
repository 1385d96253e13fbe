// Engine: saving and restoring the bodies bit for bit, and the checks of the Bullet build.
#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/engine.h"
#include "engine/engine_impl.h"

namespace heavesim {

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
    out.Put<double>(m.drum->length_m);
    out.Put<double>(m.drum->rate_mps);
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
  if (m.def.load_hydrodynamics) {
    out.Put(m.load_water.elevation_m);
    out.Put(m.load_water.velocity_mps);
    out.Put(m.load_water.acceleration_mps2);
    out.Put(m.previous_added_mass_kg);
    out.Put(m.hydro_started);
    out.Put(state_.load_submerged_volume_m3);
    out.Put(state_.load_added_mass_kg);
    out.Put(state_.load_hydro_force_N);
  }
  if (m.def.seabed.enabled) out.Put(state_.load_contact_force_N);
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
    m.drum->length_m = in.Get<double>();
    m.drum->rate_mps = in.Get<double>();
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
  state_.steps = in.GetIndex<long>(0, long{1} << 48, "the engine's step count");
  Vec3 acceleration;
  in.Get(acceleration);
  // ReadState derives the acceleration from the previous velocity: give it the saved one
  // that ReadState of the saved step used, then put the saved values back exactly
  m.previous_hull_velocity = previous_velocity;
  ReadState();
  m.previous_hull_velocity = previous_velocity;
  state_.hull_acceleration_mps2 = acceleration;
  if (m.def.load_hydrodynamics) {
    in.Get(m.load_water.elevation_m);
    in.Get(m.load_water.velocity_mps);
    in.Get(m.load_water.acceleration_mps2);
    in.Get(m.previous_added_mass_kg);
    in.Get(m.hydro_started);
    in.Get(state_.load_submerged_volume_m3);
    in.Get(state_.load_added_mass_kg);
    in.Get(state_.load_hydro_force_N);
    // the Bullet mass the saved engine carried into its next step
    const double mass_kg = m.def.payload_mass_kg + state_.load_added_mass_kg;
    if (!std::isfinite(mass_kg) || !(mass_kg > 0.0))
      throw StateError("checkpoint state: the load's mass with its added mass is " + std::to_string(mass_kg) + " kg");
    mb.getLink(kLoadLink).m_mass = mass_kg;
  }
  if (m.def.seabed.enabled) in.Get(state_.load_contact_force_N);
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
