// HeaveSim's own winch plugin: the PMSM drive (src/drive) under one of the position
// controllers (src/control), behind the same C ABI table a user's plugin exports, but
// compiled into heavesim and configured with typed parameters (no text to parse).
#pragma once

#include <cstddef>
#include <cstdint>

#include "control/position_controller.h"
#include "drive/drive_params.h"
#include "heavesim/winch_plugin.h"

namespace heavesim {

/// The built-in plugin's configuration: the scenario's drive, its position controller
/// (gains, limits converted to motor units, horizon) and the seed of its random stream.
struct BuiltinWinchConfig {
  DriveParams drive;
  ControllerParams controller;
  std::uint64_t seed = 1;
};

/// The ABI table (its `init` refuses text: use InitBuiltinWinch).
const hs_winch_plugin* BuiltinWinchTable();

/// Sets up the state buffer of BuiltinWinchTable() from typed parameters; 0 on success,
/// else writes the message into error.
int InitBuiltinWinch(void* state, const BuiltinWinchConfig& config, double initial_length_m,
                     double initial_tension_N, char* error, std::size_t error_bytes);

}  // namespace heavesim
