#include "sim/sizing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "drive/drive_params.h"

namespace heavesim {


bool SizingReport::sized() const {
  return std::all_of(lines.begin(), lines.end(), [](const SizingLine& l) { return l.margin() >= kSizingMargin; });
}

std::vector<std::string> SizingReport::Warnings() const {
  // one line: what the sea needs, and each limit that stops the drive giving it
  std::vector<std::string> shortfalls;
  char b[240];
  for (const SizingLine& l : lines) {
    if (!l.follows_sea) continue;
    std::vector<std::string> limits;
    if (l.what == "rope speed" && l.sea_need > speed_limit_mps * (1.0 + 1e-9)) {
      std::snprintf(b, sizeof b, "%s allows %.3g", speed_limit_key.c_str(), speed_limit_mps);
      limits.emplace_back(b);
    }
    if (l.sea_need > l.capability) {
      std::snprintf(b, sizeof b, "the drive gives %.4g (%s)", l.capability, l.limited_by.c_str());
      limits.emplace_back(b);
    }
    if (limits.empty()) continue;
    std::snprintf(b, sizeof b, "%s %.4g %s (", l.what.c_str(), l.sea_need, l.unit.c_str());
    std::string text = b;
    for (std::size_t i = 0; i < limits.size(); ++i) text += (i ? ", " : "") + limits[i];
    shortfalls.push_back(text + ")");
  }
  if (shortfalls.empty()) return {};
  std::string line = "the drive cannot follow the sea: it needs ";
  for (std::size_t i = 0; i < shortfalls.size(); ++i) line += (i ? "; " : "") + shortfalls[i];
  return {line + "; heavesim size prints the table"};
}

std::string SizingReport::Table() const {
  std::string out;
  char b[256];
  std::snprintf(b, sizeof b, "%-18s %-6s %10s %10s %10s %7s  %s\n", "", "unit", "sea needs", "within W", "drive",
                "margin", "drive limited by");
  out += b;
  for (const SizingLine& l : lines) {
    std::snprintf(b, sizeof b, "%-18s %-6s %10.4g %10.4g %10.4g %7.2f  %s%s\n", l.what.c_str(), l.unit.c_str(),
                  l.sea_need, l.need, l.capability, l.margin(), l.limited_by.c_str(),
                  l.margin() < kSizingMargin ? "  << below the margin" : "");
    out += b;
  }
  std::snprintf(b, sizeof b,
                "within W: the sea's needs with the rope speed clipped at %s = %.3g m/s\n"
                "margin: drive / within W; hover current %.4g A; sized by the rule (every margin >= %.2g): %s\n",
                speed_limit_key.c_str(), speed_limit_mps, hover_current_A, kSizingMargin, sized() ? "yes" : "no");
  out += b;
  return out;
}

namespace {

// the peaks along the reference, with the rope speed clipped at `speed_cap_mps`
struct Peaks {
  double v = 0, a = 0, i = 0, torque = 0, u = 0, p = 0;
};

Peaks PeaksAlong(const Scenario& s, const std::vector<double>& l, double speed_cap_mps) {
  const DriveParams& d = s.drive;
  const double T = s.control.period_s;
  const double k = d.winch.gear_ratio / d.winch.drum_radius_m;  // motor rad per rope m
  const double j = ShaftInertia(d.winch, d.motor.rotor_inertia_kgm2);
  const double kt = TorqueConstant(d.motor);
  const double load_torque = LoadTorqueAtMotor(d.winch, s.payload.mass_kg * s.sea.gravity_mps2);
  Peaks pk;
  for (std::size_t n = 1; n + 1 < l.size(); ++n) {
    const double v = std::clamp((l[n + 1] - l[n - 1]) / (2.0 * T), -speed_cap_mps, speed_cap_mps);
    const double a = (l[n + 1] - 2.0 * l[n] + l[n - 1]) / (T * T);
    const double w = v * k;
    const double torque = j * a * k - load_torque + d.winch.viscous_friction_Nmsprad * w;
    const double i = torque / kt;
    const double u_q = d.motor.electrical.R_s_ohm * i + d.motor.pole_pairs * w * d.motor.psi_f_Wb;
    pk.v = std::max(pk.v, std::abs(v));
    pk.a = std::max(pk.a, std::abs(a));
    pk.i = std::max(pk.i, std::abs(i));
    pk.torque = std::max(pk.torque, std::abs(torque));
    pk.u = std::max(pk.u, SteadyStateVoltage(d, w, i));
    pk.p = std::max(pk.p, std::abs(1.5 * u_q * i));
  }
  return pk;
}

}  // namespace

SizingReport SizeDriveForSea(const Scenario& s, const PassiveRecord& record) {
  const DriveParams& d = s.drive;
  const double kt = TorqueConstant(d.motor);
  const Peaks sea = PeaksAlong(s, record.reference_m, std::numeric_limits<double>::infinity());
  // the speed the position loop may command: Formula (37)'s on W, or only the cap on W~
  const ControlParams& c = s.control;
  const double bound = c.limit_mode == LimitMode::kDeviation ? c.speed_cap_mps : std::min(c.speed_max_mps, c.speed_cap_mps);
  const Peaks within = PeaksAlong(s, record.reference_m, bound);

  const DriveReach reach = ReachOfDrive(d, s.payload.mass_kg * s.sea.gravity_mps2);
  SizingReport r;
  r.hover_current_A = reach.hover_current_A;
  r.speed_limit_mps = bound;
  r.speed_limit_key = bound < c.speed_max_mps || c.limit_mode == LimitMode::kDeviation ? "control.speed_cap_mps"
                                                                                      : "control.speed_max_mps";
  const double i_lim = d.inverter.current_limit_A;
  r.lines.push_back({"rope speed", "m/s", sea.v, within.v, reach.rope_speed_mps, "voltage while hoisting", true});
  r.lines.push_back({"rope acceleration", "m/s^2", sea.a, within.a, reach.rope_acceleration_mps2,
                     reach.ramp_binds ? "drive.speed_loop.max_acceleration_mps2" : "current limit, hoisting"});
  r.lines.push_back({"motor current", "A", sea.i, within.i, i_lim, "drive.inverter.current_limit_A"});
  r.lines.push_back({"motor torque", "N m", sea.torque, within.torque, kt * i_lim, "K_t x current limit"});
  r.lines.push_back({"voltage |u_dq|", "V", sea.u, within.u, VoltageLimit(d), "drive.inverter.dc_bus_V / sqrt(3)",
                     true});
  r.lines.push_back({"electrical power", "kW", sea.p / 1e3, within.p / 1e3, 1.5 * VoltageLimit(d) * i_lim / 1e3,
                     "1.5 x voltage x current limit"});
  return r;
}

}  // namespace heavesim
