#include "hydro/cummins.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace heavesim {
namespace {

double YawOf(const Quat& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Matrix3d Yaw(double yaw_rad) { return Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace

HullDatabaseModel MakeHullDatabaseModel(const HydroDatabase& database, const HullModel& hull,
                                        HullForceModel forces, double dt_s, double window_s) {
  ValidateHydroDatabase(database);
  HullDatabaseModel m;
  m.database = MovedTo(database, hull.cog_in_hull_m);
  switch (forces) {
    case HullForceModel::kLinear: m.excitation = DatabaseExcitation::kTotal; break;
    case HullForceModel::kPaper: m.excitation = DatabaseExcitation::kNone; break;
    case HullForceModel::kPressure:
      // the pressure integral is Froude-Krylov already: only diffraction may be added
      if (m.database.froude_krylov.empty())
        throw std::invalid_argument("hydrodynamic database" +
                                    (database.source.empty() ? std::string() : " " + database.source) +
                                    " has no Froude-Krylov part: hull.forces pressure integrates it already and "
                                    "adds only the diffraction part X - X_FK (use hull.forces: linear)");
      m.excitation = DatabaseExcitation::kDiffraction;
      break;
  }
  m.passivity = DampingPassivityOf(m.database);
  m.kernel = MakeRadiationKernel(m.database, dt_s, window_s);
  m.fit = FitErrorOf(m.database, m.kernel);
  // the engine's mass is diagonal: what of A(inf) it leaves out, against M + A(inf)
  Vec6 rigid;
  rigid << hull.mass_kg, hull.mass_kg, hull.mass_kg, hull.inertia_kgm2.x(), hull.inertia_kgm2.y(),
      hull.inertia_kgm2.z();
  const Mat6& a = m.database.added_mass_infinite;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j)
        m.added_mass_coupling_left_out =
            std::max(m.added_mass_coupling_left_out,
                     std::abs(a(i, j)) / std::sqrt((rigid(i) + a(i, i)) * (rigid(j) + a(j, j))));
  return m;
}

WaveExcitation::WaveExcitation(const HydroDatabase& database, DatabaseExcitation part, const WaveField& waves,
                               const Pose& rest, double update_interval_s)
    : db_(database),
      part_(part),
      waves_(waves),
      reference_m_(rest.position_m),
      rest_yaw_rad_(YawOf(rest.orientation)),
      interval_s_(update_interval_s) {
  if (part_ == DatabaseExcitation::kNone) return;
  // every sea state the field has, made once here: the first and one per scheduled change
  for (int e = 0; e < waves_.EpochCount(); ++e) states_.push_back(MakeState(waves_.EpochComponents(e)));
  const double w_lo = db_.omega_rad_s.front(), w_hi = db_.omega_rad_s.back();
  for (const WaveComponent& c : waves_.ComponentsAt(0.0))
    if (c.omega_rad_s < w_lo * (1 - 1e-9) || c.omega_rad_s > w_hi * (1 + 1e-9)) ++outside_;
}

WaveExcitation::SeaState WaveExcitation::MakeState(const std::vector<WaveComponent>& comps) const {
  // the coefficients c_i of one sea state, heading frame at rest
  SeaState s;
  const int n = static_cast<int>(comps.size());
  s.omega.resize(n);
  s.re.resize(6, n);
  s.im.resize(6, n);
  for (int i = 0; i < n; ++i) {
    const WaveComponent& c = comps[i];
    const double heading = c.direction_rad - rest_yaw_rad_;
    Vec6c x = ExcitationAt(db_, c.omega_rad_s, heading);
    if (part_ == DatabaseExcitation::kDiffraction) x -= ExcitationAt(db_, c.omega_rad_s, heading, true);
    // elevation a cos(k . p - w t + ph) = Re{a e^{-i (k . p + ph)} e^{i w t}} at the reference
    const double kx = c.wavenumber_rad_m * std::cos(c.direction_rad), ky = c.wavenumber_rad_m * std::sin(c.direction_rad);
    const std::complex<double> a =
        std::polar(c.amplitude_m, -(kx * reference_m_.x() + ky * reference_m_.y() + c.phase_rad));
    const Vec6c coefficient = x * a;
    s.omega(i) = c.omega_rad_s;
    s.re.col(i) = coefficient.real();
    s.im.col(i) = coefficient.imag();
  }
  s.step_cos = (s.omega * interval_s_).array().cos();
  s.step_sin = (s.omega * interval_s_).array().sin();
  s.cos.resize(n);
  s.sin.resize(n);
  return s;
}

void WaveExcitation::AdvanceTo(const SeaState& s, long n) const {
  if (s.update == n) return;
  if (s.update != n - 1 || n % kReseedUpdates == 0) {
    // from the seed at the last multiple of kReseedUpdates, exact there
    const long seed = n - n % kReseedUpdates;
    const Eigen::ArrayXd phase = s.omega.array() * (static_cast<double>(seed) * interval_s_);
    s.cos = phase.cos();
    s.sin = phase.sin();
    s.update = seed;
  }
  const Eigen::Index count = s.omega.size();
  for (; s.update < n; ++s.update) {
    for (Eigen::Index i = 0; i < count; ++i) {
      const double c = s.cos(i) * s.step_cos(i) - s.sin(i) * s.step_sin(i);
      s.sin(i) = s.sin(i) * s.step_cos(i) + s.cos(i) * s.step_sin(i);
      s.cos(i) = c;
    }
  }
}

Vec6 WaveExcitation::At(double t_s) const {
  if (part_ == DatabaseExcitation::kNone) return Vec6::Zero();
  // the field's sets at t with their weights (none before the start-up ramp begins)
  WaveField::WeightedSet sets[2];
  const int n_sets = waves_.SetsAt(t_s, sets);
  // on the update grid (to round-off in t) the recurrence, else the phases exactly
  const double updates = interval_s_ > 0.0 ? t_s / interval_s_ : -1.0;
  const long n = std::llround(updates);
  const bool on_grid = interval_s_ > 0.0 && t_s >= 0.0 && std::abs(updates - static_cast<double>(n)) < 1e-6;
  Vec6 total = Vec6::Zero();
  for (int k = 0; k < n_sets; ++k) {
    const SeaState& s = states_[sets[k].epoch];
    if (on_grid) {
      AdvanceTo(s, n);
    } else {
      s.cos = (s.omega.array() * t_s).cos();
      s.sin = (s.omega.array() * t_s).sin();
      s.update = -2;  // not a grid state: the next grid call reseeds
    }
    // Re{c e^{i w t}} = Re c cos(w t) - Im c sin(w t)
    total += sets[k].weight * (s.re * s.cos.matrix() - s.im * s.sin.matrix());
  }
  return total;
}

CumminsForces::CumminsForces(const HullDatabaseModel& model, const WaveField& waves, const Pose& rest)
    : model_(model),
      memory_(model.kernel),
      excitation_(model.database, model.excitation, waves, rest, model.kernel.dt_s) {}

Wrench CumminsForces::Update(const Pose& cog_pose, const Twist& cog_twist, double t_s) {
  // the heading frame: the database's axes for small roll and pitch
  const Eigen::Matrix3d rz = Yaw(YawOf(cog_pose.orientation));
  Vec6 v;
  v.head<3>() = rz.transpose() * cog_twist.linear_mps;
  v.tail<3>() = rz.transpose() * cog_twist.angular_rad_s;
  const Vec6 f = excitation_.At(t_s) - memory_.Push(v);
  Wrench w;
  w.force_N = rz * f.head<3>();
  w.moment_Nm = rz * f.tail<3>();
  return w;
}

}  // namespace heavesim
