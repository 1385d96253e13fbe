// Helpers for whoever fills a SceneSnapshot from a run (live, or from timeseries.csv).
#pragma once

#include "render/scene.h"

namespace heavesim::render {

/// The unit quaternion of R = Rz(yaw) Ry(pitch) Rx(roll): the convention of the
/// hull_roll_rad, hull_pitch_rad, hull_yaw_rad columns (sim/recorder.cc, RollPitchYaw).
Quatd FromRollPitchYaw(double roll_rad, double pitch_rad, double yaw_rad);

/// Where to stand the pedestal when the scenario gives only the boom tip (hull frame):
/// under the tip, pulled in to at least margin_m from the deck edges, on the deck.
/// For the paper's tip (0, 12, 34) on a 40 x 16 x 5 m barge: (0, 4, 5).
Vec3d CraneBaseOnDeck(const Vec3d& boom_tip_in_hull_m, double length_m, double beam_m, double deck_z_m,
                      double margin_m = 4.0);

}  // namespace heavesim::render
