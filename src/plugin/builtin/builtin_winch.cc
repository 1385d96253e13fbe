// HeaveSim's own winch plugin: the PMSM drive (src/drive) under one of the position
// controllers (src/control), behind the same C ABI a user's plugin uses.
//   every control period: reference l_ref(k..k+Np) -> motor angles (Formula 15, radians)
//                         -> position controller -> speed reference W
//   every physics step:   speed loop + current loop + PMSM + drum -> paid-out rope length
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <vector>

#include "control/position_controller.h"
#include "drive/drive.h"
#include "heavesim/winch_plugin.h"
#include "scenario/scenario_loader.h"

namespace {

using namespace heavesim;

const char* const kTelemetry[] = {
    "speed_command_mps",    // W as rope speed
    "speed_increment_mps",  // dW as rope speed per control period
    "motor_speed_rad_s", "motor_angle_rad", "i_d_A", "i_q_A", "u_d_V", "u_q_V",
    "torque_Nm", "load_torque_Nm", "electrical_power_W",
    "voltage_limited", "current_limited",
    "timing_solve_s",       // wall time of the controller's solve: summary only, not CSV
    "solve_iterations",
};
constexpr int kTelemetryCount = sizeof(kTelemetry) / sizeof(kTelemetry[0]);

struct Builtin {
  ControlParams control;
  std::optional<Drive> drive;
  std::unique_ptr<PositionController> controller;
  double initial_length_m = 0.0;
  double rope_per_motor_rad = 1.0;  // r / G
  std::vector<double> reference_rad;
  double speed_command_rad_s = 0.0;
  PositionControlOutput last;
  double solve_s = 0.0;
};

int Init(void* state, const char* config_yaml, uint64_t seed, double initial_length_m, double initial_tension_N,
         char* error, size_t error_bytes) {
  auto fail = [&](const std::string& message) {
    std::snprintf(error, error_bytes, "%s", message.c_str());
    return 1;
  };
  try {
    const ScenarioLoad load = LoadScenarioFromString(config_yaml, "<winch plugin config>");
    if (!load.ok()) return fail(load.errors.empty() ? "bad configuration" : load.errors.front().Format());
    auto* b = new (state) Builtin();
    b->control = load.scenario->control;
    b->control.controller.seed = seed;
    b->drive.emplace(load.scenario->drive);
    b->drive->HoldLoad(initial_tension_N);
    b->controller = MakeController(b->control.controller);
    b->initial_length_m = initial_length_m;
    b->rope_per_motor_rad = RopePerMotorRadian(load.scenario->drive.winch);
    b->reference_rad.assign(static_cast<std::size_t>(b->control.controller.mptp.prediction_horizon) + 1, 0.0);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

int Step(void* state, const hs_winch_measurements* in, hs_winch_command* out) {
  auto* b = static_cast<Builtin*>(state);
  const DriveOutput& now = b->drive->output();
  if (in->control_due) {
    // Formula (15) in radians: motor angle = rope length change * G / r
    const int n = std::min<int>(in->reference_count, static_cast<int>(b->reference_rad.size()));
    for (int i = 0; i < n; ++i)
      b->reference_rad[i] = (in->reference_length_m[i] - b->initial_length_m) / b->rope_per_motor_rad;
    PositionControlInput pc;
    pc.time_s = in->time_s;
    pc.period_s = in->control_period_s;
    pc.motor_angle_rad = now.motor_angle_rad;
    pc.motor_speed_rad_s = now.motor_speed_rad_s;
    pc.projection = std::clamp(std::cos(in->alpha_rad) * std::cos(in->beta_rad), 0.1, 1.0);
    pc.reference_rad = b->reference_rad.data();
    pc.reference_count = n;
    const auto t0 = std::chrono::steady_clock::now();
    b->last = b->controller->Step(pc);
    b->solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b->speed_command_rad_s = b->last.speed_command_rad_s;
  }
  const DriveOutput& o = b->drive->Step(b->speed_command_rad_s, in->rope_tension_N, in->dt_s);
  out->winch_length_m = b->initial_length_m + o.rope_paid_out_m;
  out->winch_rate_mps = o.rope_rate_mps;
  return std::isfinite(out->winch_length_m) ? 0 : 1;
}

void Destroy(void* state) { static_cast<Builtin*>(state)->~Builtin(); }

void Telemetry(const void* state, double* v) {
  const auto* b = static_cast<const Builtin*>(state);
  const DriveOutput& o = b->drive->output();
  const double r_over_g = b->rope_per_motor_rad;
  const double values[kTelemetryCount] = {
      b->last.speed_command_rad_s * r_over_g, b->last.increment_rad_s * r_over_g,
      o.motor_speed_rad_s, o.motor_angle_rad, o.i_d_A, o.i_q_A, o.u_d_V, o.u_q_V,
      o.electromagnetic_torque_Nm, o.load_torque_Nm, o.electrical_power_W,
      o.voltage_limited ? 1.0 : 0.0, o.current_limited ? 1.0 : 0.0,
      b->solve_s, static_cast<double>(b->last.info.iterations)};
  std::memcpy(v, values, sizeof values);
}

const hs_winch_plugin kPlugin = {
    HEAVESIM_WINCH_ABI_VERSION, "heavesim-builtin", sizeof(Builtin), Init, Step, Destroy,
    kTelemetryCount, kTelemetry, Telemetry,
};

}  // namespace

extern "C" HEAVESIM_PLUGIN_EXPORT const hs_winch_plugin* heavesim_winch_plugin(void) { return &kPlugin; }
