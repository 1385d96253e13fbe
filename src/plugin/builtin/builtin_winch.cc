// Every control period: reference l_ref(k..k+Np) -> motor angles (Formula 15, radians)
//                       -> position controller -> speed reference W
// Every physics step:   the drum joint's position and speed (from the engine) -> the
//                       shaft; speed loop + current loop + PMSM -> the motor's mean
//                       torque, as the force on the engine's drum joint (ABI 3)
#include "plugin/builtin/builtin_winch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "common/state_archive.h"
#include "drive/drive.h"

namespace heavesim {
namespace {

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
constexpr std::uint32_t kStateFormat = 4;  // 2: DriveState has the step's mean torque; 3: saturated flag; 4: the mpc's last plan

struct Builtin {
  std::optional<Drive> drive;
  std::unique_ptr<PositionController> controller;
  double initial_length_m = 0.0;
  double rope_per_motor_rad = 1.0;  // r / G
  RopeReflection reflection;
  std::vector<double> reference_rad;
  double speed_command_rad_s = 0.0;
  bool saturated = false;  // voltage or current limit met since the last control period
  PositionControlOutput last;
  double solve_s = 0.0;
};

int Fail(char* error, std::size_t error_bytes, const std::string& message) {
  std::snprintf(error, error_bytes, "%s", message.c_str());
  return 1;
}

int InitFromText(void*, const char*, uint64_t, double, double, char* error, size_t error_bytes) {
  return Fail(error, error_bytes, "the built-in winch is configured by heavesim itself (typed parameters)");
}

int Step(void* state, const hs_winch_measurements* in, hs_winch_command* out) {
  auto* b = static_cast<Builtin*>(state);
  // the encoder: the shaft is where the engine's drum joint is (with a kinematic host
  // that is the length this plugin commanded, so the same)
  b->drive->SyncShaft((in->drum_paid_out_m - b->initial_length_m) / b->rope_per_motor_rad,
                      in->drum_rate_mps / b->rope_per_motor_rad);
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
    pc.drive_saturated = b->saturated;
    b->saturated = false;
    // the host's reference is already the rope length, l_ref = (z_A - z*) / (cos a cos b)
    // (sim/winch_loop.h): the motor angle follows it one to one, so b = T in Formulas
    // 24-25. Passing c here as well would project the swing twice.
    pc.projection = 1.0;
    pc.reference_rad = b->reference_rad.data();
    pc.reference_count = n;
    const auto t0 = std::chrono::steady_clock::now();
    b->last = b->controller->Step(pc);
    b->solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    b->speed_command_rad_s = b->last.speed_command_rad_s;
  }
  const DriveOutput& o = b->drive->Step(b->speed_command_rad_s, in->rope_tension_N, in->dt_s);
  b->saturated = b->saturated || o.voltage_limited || o.current_limited;
  out->winch_length_m = b->initial_length_m + o.rope_paid_out_m;
  out->winch_rate_mps = o.rope_rate_mps;
  out->winch_force_N = o.mean_torque_Nm * b->reflection.force_per_torque_pm;
  return std::isfinite(out->winch_length_m) && std::isfinite(out->winch_force_N) ? 0 : 1;
}

int Drum(const void* state, hs_winch_drum* out) {
  const auto* b = static_cast<const Builtin*>(state);
  out->reflected_inertia_kg = b->reflection.mass_kg;
  out->reflected_damping_Nspm = b->reflection.damping_Nspm;
  return 1;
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

// the drive's state struct, the controller's own state, and what Step keeps between
// control periods; the wall-clock solve time is not state
std::vector<std::uint8_t> Save(const Builtin& b) {
  StateWriter w;
  w.Put(b.drive->state());
  b.controller->SaveState(w);
  w.PutVector(b.reference_rad);
  w.Put(b.speed_command_rad_s);
  w.Put(b.saturated);
  PositionControlOutput last;  // memcpy keeps the padding bytes as they are in b.last
  std::memcpy(static_cast<void*>(&last), &b.last, sizeof last);
  last.info.solve_time_s = 0.0;  // wall clock: the same run saves the same bytes
  w.Put(last);
  return w.Take();
}

size_t SaveState(const void* state, void* buffer, size_t capacity) {
  try {
    const std::vector<std::uint8_t> bytes = Save(*static_cast<const Builtin*>(state));
    if (buffer && capacity >= bytes.size()) std::memcpy(buffer, bytes.data(), bytes.size());
    return bytes.size();
  } catch (...) {
    return 0;
  }
}

// a DriveState restored as its bytes: its index, counts and flags must be ones a drive makes
void CheckDriveState(const DriveState& s, const DriveParams& params) {
  const auto flag = [](const bool& f, const char* what) {
    unsigned char byte;
    std::memcpy(&byte, &f, 1);
    if (byte > 1) throw StateError(std::string("saved drive state: ") + what + " is " + std::to_string(byte) + ", not a flag");
  };
  flag(s.voltage_limited, "voltage_limited");
  flag(s.current_limited, "current_limited");
  if (s.next_change < 0 || static_cast<std::size_t>(s.next_change) > params.schedule.size())
    throw StateError("saved drive state: next_change is " + std::to_string(s.next_change) + ", outside 0.." +
                     std::to_string(params.schedule.size()) + " (the motor parameter changes)");
  if (s.tick < 0 || s.voltage_limit_count < 0 || s.current_limit_count < 0)
    throw StateError("saved drive state: a negative step count");
  // each value goes into the next sub-step's integration, and from there into the engine
  const double values[] = {s.motor.i_d_A, s.motor.i_q_A, s.motor.speed_rad_s, s.motor.angle_rad,
                           s.current_loop.integral_d_V, s.current_loop.integral_q_V, s.speed_loop.integral_A,
                           s.speed_loop.reference_lag_rad_s, s.speed_loop.ramped_reference_rad_s, s.u_d_V, s.u_q_V,
                           s.i_q_ref_A, s.load_torque_Nm, s.step_mean_torque_Nm, s.unsimulated_s};
  for (const double v : values)
    if (!std::isfinite(v)) throw StateError("saved drive state: a value is " + std::to_string(v) + ", not finite");
  if (!(s.electrical.R_s_ohm > 0.0 && s.electrical.L_d_H > 0.0 && s.electrical.L_q_H > 0.0) ||
      !std::isfinite(s.electrical.R_s_ohm + s.electrical.L_d_H + s.electrical.L_q_H))
    throw StateError("saved drive state: the motor's resistance and inductances must be finite and > 0");
  if (s.unsimulated_s < 0.0) throw StateError("saved drive state: a negative unsimulated time");
}

int RestoreState(void* state, const void* buffer, size_t bytes, char* error, size_t error_bytes) {
  auto* b = static_cast<Builtin*>(state);
  try {
    StateReader r(static_cast<const std::uint8_t*>(buffer), bytes);
    const DriveState drive = r.Get<DriveState>();
    CheckDriveState(drive, b->drive->params());
    b->drive->set_state(drive);
    b->controller->LoadState(r);
    r.GetVectorOfSize(b->reference_rad, "the saved horizon");
    r.Get(b->speed_command_rad_s);
    if (!std::isfinite(b->speed_command_rad_s)) return Fail(error, error_bytes, "saved state: the speed command is not finite");
    r.Get(b->saturated);
    r.Get(b->last);
    if (!r.AtEnd()) return Fail(error, error_bytes, "saved state is longer than this plugin writes");
    return 0;
  } catch (const std::exception& e) {
    return Fail(error, error_bytes, e.what());
  }
}

const hs_winch_plugin kPlugin = {
    HEAVESIM_WINCH_ABI_VERSION, "heavesim-builtin", sizeof(Builtin), InitFromText, Step, Destroy,
    kTelemetryCount, kTelemetry, Telemetry, kStateFormat, SaveState, RestoreState, Drum,
};

}  // namespace

const hs_winch_plugin* BuiltinWinchTable() { return &kPlugin; }

int InitBuiltinWinch(void* state, const BuiltinWinchConfig& config, double initial_length_m,
                     double initial_tension_N, char* error, std::size_t error_bytes) {
  auto* b = new (state) Builtin();
  try {
    ControllerParams controller = config.controller;
    controller.seed = config.seed;
    b->drive.emplace(config.drive);
    b->drive->HoldLoad(initial_tension_N);
    b->controller = MakeController(controller);
    b->initial_length_m = initial_length_m;
    b->rope_per_motor_rad = RopePerMotorRadian(config.drive.winch);
    b->reflection = ReflectOntoRope(config.drive.winch, b->drive->shaft_inertia_kg_m2());
    b->reference_rad.assign(static_cast<std::size_t>(PreviewHorizon(controller)) + 1, 0.0);
    return 0;
  } catch (const std::exception& e) {
    b->~Builtin();  // the host destroys only a state whose init succeeded
    return Fail(error, error_bytes, e.what());
  }
}

}  // namespace heavesim
