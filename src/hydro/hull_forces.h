// Hull forces: hydrostatics plus Froude-Krylov wave forces.
//   pressure model: integrate p = max(0, WaveField::Pressure) over the instantaneous
//                   wetted part of the hull mesh (triangles clipped at p = 0), any shape.
//   paper model:    the paper's closed forms, Formulas (2) and (3), for a box, plus linear
//                   hydrostatic restoring about the equilibrium (the paper has none).
// inputs: hull pose (hull-frame origin = centre of gravity), time   output: Wrench about the CoG
#pragma once

#include <memory>
#include <vector>

#include "common/types.h"
#include "hydro/hull_mesh.h"
#include "hydro/hull_params.h"
#include "hydro/hydro_database.h"
#include "hydro/pressure_integration.h"
#include "sea/wave_field.h"

namespace heavesim {

/// The hull as the hydrodynamics and the engine see it, derived once from HullParams.
struct HullModel {
  HullMesh mesh_body;          // vertices relative to the centre of gravity (body frame)
  double mass_kg = 0.0;
  Vec3 cog_in_hull_m = Vec3::Zero();        // centre of gravity in the hull (mesh) frame
  Vec3 inertia_kgm2 = Vec3::Zero();         // principal, body axes, about the CoG
  Vec3 added_mass_kg = Vec3::Zero();        // surge, sway, heave
  Vec3 added_inertia_kgm2 = Vec3::Zero();   // roll, pitch, yaw
  double equilibrium_draft_m = 0.0;         // keel depth below still water at rest, level
  double equilibrium_cog_z_m = 0.0;         // world z of the CoG at rest
  // hydrostatic stiffness at equilibrium: heave N/m, roll and pitch N m/rad
  double heave_stiffness_Npm = 0.0;
  double roll_stiffness_Nmprad = 0.0;
  double pitch_stiffness_Nmprad = 0.0;
  // linear radiation damping: N s/m and N m s/rad
  double heave_damping_Nspm = 0.0;
  double roll_damping_Nmsprad = 0.0;
  double pitch_damping_Nmsprad = 0.0;
  // quadratic roll damping M = -B_q |p| p on the body roll rate p, N m s^2/rad^2
  double roll_eddy_damping_Nms2 = 0.0;
  // soft mooring: stiffness and damping in surge/sway (N/m, N s/m) and yaw (N m/rad, N m s/rad)
  double mooring_stiffness_Npm = 0.0;
  double mooring_damping_Nspm = 0.0;
  double yaw_mooring_stiffness_Nmprad = 0.0;
  double yaw_mooring_damping_Nmsprad = 0.0;
  // box dimensions when the hull is a box (the paper model needs them); for a mesh, the
  // extent of its bounds in x and y (the paper model then treats it as that box)
  double length_m = 0.0;
  double beam_m = 0.0;
};

/// Builds the mesh, mass properties, equilibrium and stiffnesses (the loader has
/// already made mesh_path absolute). Throws std::runtime_error on a bad mesh.
HullModel BuildHullModel(const HullParams& params, double rho_kgpm3, double g_mps2);

/// Replaces the hull's added mass by a database's: the diagonal of A(inf) about the CoG
/// (surge..yaw), and remakes the damping (params' ratios of critical, which are then
/// viscous damping on top of the radiation) and the mooring with it.
void UseDatabaseAddedMass(const HullParams& params, const Vec6& added_mass_diagonal, HullModel& hull);

/// The equilibrium pose of the hull frame's CoG in still water (level, at its draft).
Pose EquilibriumPose(const HullModel& hull);

class HullForceModelBase {
 public:
  virtual ~HullForceModelBase() = default;
  /// Hydrostatic + wave (Froude-Krylov) wrench about the CoG, world frame, at time t.
  virtual Wrench Compute(const Pose& cog_pose, double t_s) const = 0;
};

std::unique_ptr<HullForceModelBase> MakeHullForces(const HullParams& params, const HullModel& hull,
                                                   const WaveField& waves);

/// Pressure integration over the wetted surface (the default model).
/// Compute allocates nothing after the first call; it keeps scratch buffers, so one
/// instance must not be used by two threads at once (make one per thread).
class PressureHullForces final : public HullForceModelBase {
 public:
  /// allow_axis_tables false: always the field's per-vertex evaluation (benchmarks, tests).
  PressureHullForces(const HullModel& hull, const WaveField& waves, bool allow_axis_tables = true);
  Wrench Compute(const Pose& cog_pose, double t_s) const override;
  /// Area of the wetted surface in the last Compute, m^2 (diagnostics).
  double last_wetted_area_m2() const { return last_wetted_area_m2_; }
  /// Pressure evaluations (distinct vertices) and triangles integrated in the last Compute.
  int last_pressure_points() const { return static_cast<int>(points_.size()); }
  int last_active_triangles() const { return static_cast<int>(active_.size()); }
  /// Whether the vertex pressures come from the body-axis tables (separable_pressure.h):
  /// meshes with few distinct coordinates per axis, as the box hulls; else the wave
  /// field's own evaluation per vertex.
  bool uses_axis_tables() const { return axis_tables_; }

 private:
  // the dynamic pressure of the points of this call by the body-axis tables
  void TablePressures(const Pose& cog_pose, double t_s) const;

  const HullModel& hull_;
  const WaveField& waves_;
  std::vector<hydro_internal::IntegrationTriangle> triangles_;  // body axes, about the CoG
  mutable std::vector<double> vertex_height_;  // per vertex: world z above the CoG
  mutable std::vector<double> pressure_;      // per vertex, Pa (valid where stamped)
  mutable std::vector<unsigned> stamp_;       // per vertex: call that evaluated it
  mutable unsigned generation_ = 0;
  mutable std::vector<int> active_;           // triangles not certainly dry
  mutable std::vector<int> point_vertex_;     // vertex of each evaluated point
  mutable std::vector<Vec3> points_;          // world positions to evaluate
  mutable std::vector<double> point_pressure_;
  mutable double last_wetted_area_m2_ = 0.0;
  // the body-axis tables (separable_pressure.h): slot 0 is the body axis with the most
  // distinct coordinates, slots 1 and 2 the others, paired; per slot its coordinates
  bool axis_tables_ = false;
  int slot_axis_[3] = {0, 1, 2};
  std::vector<double> slot_coord_[3];
  double slot_step_[3] = {0.0, 0.0, 0.0};  // evenly spaced slots' spacing, else 0
  std::vector<int> pairs_;         // (slot-1 index, slot-2 index) per pair
  std::vector<int> vertex_index_;  // (slot-0 index, pair) per vertex
  std::vector<int> vertex_order_;  // by pair, then slot-0 index: neighbours share table rows
  mutable std::vector<int> point_of_vertex_;  // this call's point of a stamped vertex
  // per wave set (WaveField::EpochComponents): the components' k cos(dir), k sin(dir)
  std::vector<std::vector<double>> epoch_kx_, epoch_ky_;
  std::vector<std::vector<double>> epoch_q_;  // e^{-2 k h} at finite depth, 0 in deep water
  // per call: per component the rates and the three sets' bases, the sets' tables, and
  // the points above and below still water
  mutable std::vector<double> rate_re_[3], rate_im_[3], base_re_[3], base_im_[3];
  mutable std::vector<double> amp_, q_, phase_, kcz_, sin_, cos_, exp_kcz_, table_scratch_;
  struct SetTables {
    std::vector<double> re[3], im[3], pair_re, pair_im;
  };
  mutable SetTables tables_[3];
  struct PointSet {
    std::vector<int> index;  // 2 per point: slot-0 index, pair in `pairs`
    std::vector<int> point;  // into points_
    std::vector<double> sum;
    std::vector<int> pairs;  // the pairs (as pairs_) these points use, in first-use order
    std::vector<unsigned> pair_stamp;  // per pair of pairs_: the call that added it
    std::vector<int> pair_slot;        // ... and its place in `pairs`
  };
  mutable PointSet above_points_, below_points_;
  mutable std::vector<int> direct_point_;  // under the seabed: the field's own evaluation
};

/// The paper's Formulas (2) and (3) plus linear hydrostatics about the equilibrium.
class PaperHullForces final : public HullForceModelBase {
 public:
  PaperHullForces(const HullModel& hull, const WaveField& waves, PaperForceReading reading);
  Wrench Compute(const Pose& cog_pose, double t_s) const override;
  /// Only the wave part (Formulas 2 and 3) in the hull's heading frame (x along the
  /// hull's yaw, z up), moments about the CoG at its equilibrium height.
  /// heading_rel_rad: the mean wave heading (WaveField::HeadingAt) relative to the hull's x
  /// axis (each component keeps its offset from its set's mean; during a change's
  /// cross-fade the old set's mean is offset from the new one's, and each set is weighted
  /// as in WaveField::SetsAt); at_m: world position of the box's waterplane centre,
  /// whose horizontal position references the wave phase (cos w_n t there is the
  /// elevation's phase). At finite depth (sea.depth_m) the formulas take each component's
  /// finite-depth k but keep their deep-water decay e^{k z} (paper_forces.cc says by how
  /// much that is off).
  Wrench WaveWrench(double heading_rel_rad, double t_s, const Vec3& at_m) const;

 private:
  const HullModel& hull_;
  const WaveField& waves_;
  PaperForceReading reading_;
  Vec3 centre_from_cog_m_ = Vec3::Zero();  // box waterplane centre (x, y) from the CoG, body
};

/// Linear hydrostatics about the still-water equilibrium: the buoyancy that balances the
/// weight, -K33 dz, and roll and pitch restoring about the heading-frame axes from the
/// tilt of the body z axis (the paper model's hydrostatics, and the linear model's C x).
Wrench LinearHydrostatics(const HullModel& hull, const Pose& cog_pose, double g_mps2);

/// The linear model's part of the force model: LinearHydrostatics alone (the database
/// gives the waves and the radiation, hydro/cummins.h).
class LinearHullForces final : public HullForceModelBase {
 public:
  LinearHullForces(const HullModel& hull, double g_mps2) : hull_(hull), g_(g_mps2) {}
  Wrench Compute(const Pose& cog_pose, double) const override { return LinearHydrostatics(hull_, cog_pose, g_); }

 private:
  const HullModel& hull_;
  double g_;
};

/// Linear radiation damping (heave, roll, pitch), the quadratic roll eddy damping and the soft mooring (surge, sway,
/// yaw, about the equilibrium pose `rest`), about the CoG, world frame. Cheap: the
/// engine loop evaluates it every physics step.
Wrench DampingAndMooring(const HullModel& hull, const Pose& cog_pose, const Twist& cog_twist,
                         const Pose& rest);

/// Exact linear Froude-Krylov heave force amplitude on a box bottom (deep water):
/// rho g a e^{-k d} L B sinc(k L cos(phi)/2) sinc(k B sin(phi)/2). The oracle of the tests.
double BoxHeaveForceAmplitude(double rho, double g, double a, double k, double draft, double L,
                              double B, double phi);

}  // namespace heavesim
