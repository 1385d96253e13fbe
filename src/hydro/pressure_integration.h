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

/// One triangle of a mesh with what its integral needs that the pressure does not change,
/// in the mesh's axes about the mesh's origin (the moment point): computed once per mesh,
/// so that a call spends its time on the pressures alone.
struct IntegrationTriangle {
  std::array<int, 3> vertex{};
  double area_m2 = 0.0;
  Vec3 vector_area_m2 = Vec3::Zero();  // a = A n, n outward
  // a wholly wet triangle's (int p r dA / A) x a = sum_i p_i wet_arm[i]:
  // wet_arm[i] = (r0 + r1 + r2 + r_i) x a / 12, from the formula in the .cc
  std::array<Vec3, 3> wet_arm{};
};

std::vector<IntegrationTriangle> MakeIntegrationTriangles(const HullMesh& mesh);

/// Integrates max(0, p) over the listed triangles (all when `active` is null).
/// vertices: the mesh's vertices (those MakeIntegrationTriangles saw); p: pressure per
/// vertex. Results in the mesh's axes about its origin: a rotated mesh's wrench is the
/// rotation of these, since (R x) x (R y) = R (x x y).
PressureIntegral IntegratePositivePressure(const std::vector<IntegrationTriangle>& triangles,
                                           const std::vector<int>* active, const Vec3* vertices,
                                           const double* p);

/// Still-water wrench, in world axes about the mesh's origin, on a mesh (vertices about
/// the moment point) placed at `pose`: p = -rho_g z. p_scratch is resized as needed.
PressureIntegral StillWaterWrench(const HullMesh& mesh_about_point,
                                  const std::vector<IntegrationTriangle>& triangles,
                                  const Pose& pose, double rho_g, std::vector<double>& p_scratch);

}  // namespace heavesim::hydro_internal
