#include "hydro/frequency_response.h"

#include <Eigen/LU>

namespace heavesim {

Mat6 RigidBodyMass(const HullModel& hull) {
  Mat6 m = Mat6::Zero();
  m.diagonal() << hull.mass_kg, hull.mass_kg, hull.mass_kg, hull.inertia_kgm2.x(), hull.inertia_kgm2.y(),
      hull.inertia_kgm2.z();
  return m;
}

Mat6 RestoringMatrix(const HullModel& hull) {
  Mat6 c = Mat6::Zero();
  c.diagonal() << hull.mooring_stiffness_Npm, hull.mooring_stiffness_Npm, hull.heave_stiffness_Npm,
      hull.roll_stiffness_Nmprad, hull.pitch_stiffness_Nmprad, hull.yaw_mooring_stiffness_Nmprad;
  return c;
}

Mat6 LinearDampingMatrix(const HullModel& hull) {
  Mat6 b = Mat6::Zero();
  b.diagonal() << hull.mooring_damping_Nspm, hull.mooring_damping_Nspm, hull.heave_damping_Nspm,
      hull.roll_damping_Nmsprad, hull.pitch_damping_Nmsprad, hull.yaw_mooring_damping_Nmsprad;
  return b;
}

Vec6c ResponseAmplitude(const HydroDatabase& db, const Mat6& mass, const Mat6& linear_damping,
                        const Mat6& restoring, double omega_rad_s, double heading_rad) {
  using C = std::complex<double>;
  const double w = omega_rad_s;
  const Eigen::Matrix<C, 6, 6> z = (-w * w * (mass + AddedMassAt(db, w)) + restoring).cast<C>() +
                                   C(0.0, w) * (RadiationDampingAt(db, w) + linear_damping).cast<C>();
  return z.partialPivLu().solve(ExcitationAt(db, w, heading_rad));
}

}  // namespace heavesim
