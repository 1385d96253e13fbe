// Internal to src/hydro: the exact integral of a linearly interpolated vertex pressure,
// clipped at p = 0, over triangles. Shared by the wave-force model and by the
// hydrostatics of BuildHullModel (volumes, equilibrium, stiffness), so that the hull is
// in equilibrium under exactly the integration it floats with.
#pragma once

#include <array>
#include <vector>

#include "common/types.h"
#include "hydro/hull_mesh.h"

namespace heavesim::hydro_internal {

struct PressureIntegral {
  Vec3 force_N = Vec3::Zero();    // -integral of p n dA
  Vec3 moment_Nm = Vec3::Zero();  // -integral of p r x n dA, r from the moment point
  double wetted_area_m2 = 0.0;    // area where p > 0
};

/// Integrates max(0, p) over the listed triangles (all when `active` is null). r: vertex
/// positions relative to the moment point (any axes; results come in the same axes);
/// p: pressure per vertex; area: area per triangle (rotation-invariant, precomputed).
PressureIntegral IntegratePositivePressure(const std::vector<std::array<int, 3>>& triangles,
                                           const std::vector<int>* active, const Vec3* r,
                                           const double* p, const double* area);

/// Triangle areas of a mesh.
std::vector<double> TriangleAreas(const HullMesh& mesh);

/// Still-water wrench on a mesh (vertices relative to the moment point) placed at `pose`:
/// p = -rho_g z. Scratch vectors are resized as needed.
PressureIntegral StillWaterWrench(const HullMesh& mesh_about_point,
                                  const std::vector<double>& areas, const Pose& pose, double rho_g,
                                  std::vector<Vec3>& r_scratch, std::vector<double>& p_scratch);

}  // namespace heavesim::hydro_internal
