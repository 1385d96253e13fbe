// Cross sections of a hull mesh: the wetted half section at a station, as the 2-D
// section solver (hydro/section_solver.h) and the viscous roll damping
// (hydro/roll_damping.h) take it.
#pragma once

#include "hydro/hull_mesh.h"
#include "hydro/section_solver.h"

namespace heavesim {

/// The wetted half section (y >= 0) of the mesh (hull frame) at x = x_m below
/// z = waterline_m, z measured from the waterline, from the keel's centreline point to
/// the waterline. Empty when the plane misses the wetted hull.
HalfSection SliceHalfSection(const HullMesh& mesh, double x_m, double waterline_m);

}  // namespace heavesim
