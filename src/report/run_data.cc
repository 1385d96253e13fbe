#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/load_hydro.h"
#include "hydro/hull_forces.h"
#include "plot/csv_table.h"
#include "render/snapshot_util.h"
#include "report/report_data.h"
#include "scenario/scenario_loader.h"
#include "sea/wave_field.h"
#include "sim/lift_metrics.h"

namespace heavesim {

namespace fs = std::filesystem;

// the scene's columns first: a run without them cannot be drawn
const std::vector<std::string> kReportColumns = {
    "time_s", "hull_x_m", "hull_y_m", "hull_z_m", "hull_roll_rad", "hull_pitch_rad", "hull_yaw_rad",
    "boom_tip_x_m", "boom_tip_y_m", "boom_tip_z_m", "load_x_m", "load_y_m", "load_z_m", "rope_length_m",
    "rope_tension_N", "wave_elevation_m",
    // the plots'; a passive run has no winch columns
    "alpha_rad", "beta_rad", "load_heave_m", "boom_tip_heave_m", "load_error_m", "setpoint_z_m",
    "speed_command_mps", "motor_speed_rad_s", "i_d_A", "i_q_A"};
constexpr std::size_t kSceneColumns = 16;

namespace {

Scenario ReadRunScenario(const fs::path& dir) {
  const fs::path path = dir / "scenario.yaml";
  std::ifstream in(path);
  if (!in)
    throw ReportError(dir.string() + ": not a run directory (no scenario.yaml; make one with heavesim run)");
  std::stringstream yaml;
  yaml << in.rdbuf();
  ScenarioLoad load = LoadScenarioFromString(yaml.str(), path.string());
  if (!load.ok()) {
    std::string message;
    for (const Diagnostic& d : load.errors) message += (message.empty() ? "" : "\n") + d.Format();
    throw ReportError(message.empty() ? path.string() + ": could not be loaded" : message);
  }
  return std::move(*load.scenario);
}

nlohmann::json ReadSummary(const fs::path& dir) {
  const fs::path path = dir / "summary.json";
  std::ifstream in(path);
  if (!in) throw ReportError(path.string() + ": missing (a run directory has one)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) throw ReportError(path.string() + ": not a JSON object");
  return j;
}

// a number at a JSON pointer of the summary, or null
nlohmann::json NumberAt(const nlohmann::json& summary, const char* pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (!summary.contains(p) || !summary.at(p).is_number()) return nullptr;
  return summary.at(p);
}

// a string at a JSON pointer of the summary, or `fallback` (a summary is a file the user
// may have edited: a wrong type is not a crash)
std::string StringAt(const nlohmann::json& summary, const char* pointer, const std::string& fallback) {
  const nlohmann::json::json_pointer p(pointer);
  if (!summary.contains(p) || !summary.at(p).is_string()) return fallback;
  return summary.at(p).get<std::string>();
}

std::vector<float> Floats(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// the hull's triangles in its body frame (origin at the CoG), three vertices each
nlohmann::json HullData(const Scenario& s, const HullModel& hull) {
  std::vector<float> xyz;
  xyz.reserve(hull.mesh_body.triangles.size() * 9);
  for (const auto& tri : hull.mesh_body.triangles)
    for (int v : tri)
      for (int i = 0; i < 3; ++i) xyz.push_back(static_cast<float>(hull.mesh_body.vertices_m[v][i]));
  // the pedestal stands where render/ stands it (render/snapshot_util.h)
  const render::Vec3d base = render::CraneBaseOnDeck({s.crane.boom_tip_m.x(), s.crane.boom_tip_m.y(), s.crane.boom_tip_m.z()},
                                                     hull.length_m, hull.beam_m, s.hull.depth_m);
  const Vec3 base_body = Vec3(base.x, base.y, base.z) - hull.cog_in_hull_m;
  return {{"triangles", hull.mesh_body.triangles.size()},
          {"vertices_m", Base64Floats(xyz)},
          {"crane_base_m", Floats(base_body)},
          {"mesh", s.hull.mesh_path.empty() ? "box" : fs::path(s.hull.mesh_path).filename().string()},
          {"length_m", hull.length_m},
          {"beam_m", hull.beam_m}};
}

// each set of components as [a, w, kx, ky, phase] per component, and per kept row the
// weight of each set (start-up ramp times cross-fade, WaveField::SetsAt)
nlohmann::json WaveData(const WaveField& waves, const std::vector<double>& time_s,
                        const std::vector<std::size_t>& rows) {
  nlohmann::json epochs = nlohmann::json::array();
  for (int e = 0; e < waves.EpochCount(); ++e) {
    std::vector<float> c;
    for (const WaveComponent& w : waves.EpochComponents(e)) {
      const double kx = w.wavenumber_rad_m * std::cos(w.direction_rad), ky = w.wavenumber_rad_m * std::sin(w.direction_rad);
      for (double v : {w.amplitude_m, w.omega_rad_s, kx, ky, w.phase_rad}) c.push_back(static_cast<float>(v));
    }
    epochs.push_back({{"count", waves.EpochComponents(e).size()}, {"components", Base64Floats(c)}});
  }
  const std::size_t sets = static_cast<std::size_t>(waves.EpochCount());
  std::vector<float> weights(rows.size() * sets, 0.0f);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    WaveField::WeightedSet active[2];
    const int n = waves.SetsAt(time_s[rows[r]], active);
    for (int i = 0; i < n; ++i) weights[r * sets + static_cast<std::size_t>(active[i].epoch)] = static_cast<float>(active[i].weight);
  }
  return {{"epochs", epochs}, {"weights", Base64Floats(weights)}, {"max_elevation_m", waves.MaxElevationBound()}};
}

nlohmann::json EventsData(const std::vector<LiftEvent>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const LiftEvent& e : events) {
    nlohmann::json j = {{"kind", e.kind == LiftEvent::kSlack ? "slack" : "snap"}, {"time_s", e.time_s},
                        {"tension_N", e.tension_N}};
    if (e.kind == LiftEvent::kSlack) j["duration_s"] = e.duration_s;
    out.push_back(j);
  }
  return out;
}

}  // namespace

nlohmann::json RunReportData(const std::string& run_dir, double rate_hz) {
  const fs::path dir(run_dir);
  const Scenario s = ReadRunScenario(dir);
  const nlohmann::json summary = ReadSummary(dir);
  plot::CsvTable table;
  std::string error;
  if (!plot::ReadCsv((dir / "timeseries.csv").string(), &table, &error)) throw ReportError(error);
  for (std::size_t i = 0; i < kSceneColumns; ++i)
    if (!table.Has(kReportColumns[i]))
      throw ReportError((dir / "timeseries.csv").string() + ": no column " + kReportColumns[i]);
  if (table.rows() == 0) throw ReportError((dir / "timeseries.csv").string() + ": no rows");

  const std::vector<double>& time = table.Column("time_s");
  const std::size_t stride = DecimationStride(time, rate_hz);
  const std::vector<std::size_t> rows = DecimatedRows(time.size(), stride);
  // the rate the page has: the run's row rate over the stride
  const double span_s = time.back() - time.front();
  const double kept_rate_hz = span_s > 0 ? double(time.size() - 1) / span_s / double(stride) : rate_hz;
  // column after column, each rows.size() floats
  std::vector<std::string> names;
  std::vector<float> series;
  for (const std::string& name : kReportColumns) {
    if (!table.Has(name)) continue;
    names.push_back(name);
    const std::vector<double>& c = table.Column(name);
    for (std::size_t r : rows) series.push_back(static_cast<float>(c[r]));
  }

  const HullModel hull = BuildHullModel(s.hull, s.sea.water_density_kgpm3, s.sea.gravity_mps2);
  const WaveField waves = WaveField::FromParams(s.sea, s.seed);
  const double g = s.sea.gravity_mps2;
  const double submerged_N = (s.payload.mass_kg - s.sea.water_density_kgpm3 * PayloadVolume(s.payload)) * g;
  const double slack_N = SlackThresholdN(s.lift, s.payload.mass_kg, submerged_N, g);
  const Vec3 payload_box = PayloadBoundingBox(s.payload);

  nlohmann::json j;
  j["format"] = "heavesim-report-1";
  j["kind"] = "run";
  // the run's own name: scenario.yaml's stem is the copy's, not the scenario's
  j["scenario"] = {{"name", StringAt(summary, "/scenario/name", s.name)},
                   {"seed", s.seed},
                   {"duration_s", s.duration_s},
                   {"controller", StringAt(summary, "/compensation/controller", "passive")}};
  // no status, or one of another type: not shown as a result
  j["status"] = StringAt(summary, "/status", "failed");
  j["reason"] = StringAt(summary, "/reason", summary.contains("status") ? "" : "summary.json has no status");
  j["rate_hz"] = kept_rate_hz;
  j["rows"] = rows.size();
  j["csv_rows"] = table.rows();
  j["row_index"] = rows;  // the CSV data row (from 0) each kept row is
  j["columns"] = names;
  j["series"] = Base64Floats(series);
  j["hull"] = HullData(s, hull);
  j["payload_size_m"] = Floats(payload_box);
  j["waves"] = WaveData(waves, time, rows);
  j["limits"] = {{"slack_threshold_N", slack_N},
                 {"mbl_N", s.rope.mbl_N > 0 ? nlohmann::json(s.rope.mbl_N) : nlohmann::json(nullptr)},
                 {"speed_limit_mps", NumberAt(summary, "/compensation/limits/W_limit_mps")},
                 {"current_limit_A", NumberAt(summary, "/compensation/drive_sizing/motor current/drive")}};
  // from every row, not the kept ones: a short slack falls between them
  j["events"] = EventsData(FindLiftEvents(time, table.Column("rope_tension_N"), slack_N, s.lift.snap_window_s));
  j["summary"] = {{"ce_percent", NumberAt(summary, "/compensation/ce_percent")},
                  {"tension_max_N", NumberAt(summary, "/lift/tension_max_N")},
                  {"tension_min_N", NumberAt(summary, "/lift/tension_min_N")},
                  {"daf", NumberAt(summary, "/lift/dynamic_amplification_factor")},
                  {"slack_events", NumberAt(summary, "/lift/slack_events")},
                  {"snap_loads", NumberAt(summary, "/lift/snap_loads")},
                  {"alpha_max_abs_deg", NumberAt(summary, "/alpha_max_abs_deg")},
                  {"beta_max_abs_deg", NumberAt(summary, "/beta_max_abs_deg")}};
  return j;
}

}  // namespace heavesim
