#include "scenario/scenario_keys.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "hydro/bem_import.h"
#include "scenario/scenario_keys_sections.h"

namespace heavesim::scenario_detail {

namespace fs = std::filesystem;

void CheckOrder(ReadContext& ctx, const std::string& lo_path, double lo, const std::string& hi_path,
                double hi, bool allow_equal) {
  if (ctx.HadError(lo_path) || ctx.HadError(hi_path)) return;
  if (lo < hi || (allow_equal && lo == hi)) return;
  if (const YNode* n = ctx.Given(lo_path)) {
    ctx.Error(n->pos, lo_path,
              std::string(allow_equal ? "must be <= " : "must be < ") + hi_path + " (" +
                  FormatNumber(hi) + "), got " + n->text);
  } else if (const YNode* m = ctx.Given(hi_path)) {
    ctx.Error(m->pos, hi_path,
              std::string(allow_equal ? "must be >= " : "must be > ") + lo_path + " (" +
                  FormatNumber(lo) + "), got " + m->text);
  }
}

void ReadChangeTime(ReadContext& ctx, MapView& item_view, const YNode& item,
                    std::optional<double>* previous_at_s, double* at_s) {
  const YNode* at = item_view.Find("at_s");
  if (!at) {
    ctx.Error(item.pos, item_view.KeyPath("at_s"), "required key is missing");
  } else if (ReadNumber(ctx, *at, item_view.KeyPath("at_s"), Range::NonNegative(), at_s)) {
    // a block applies its changes in order; an unsorted list is most likely a typo
    if (*previous_at_s && *at_s <= **previous_at_s)
      ctx.Error(at->pos, item_view.KeyPath("at_s"),
                "must be > " + FormatNumber(**previous_at_s) + " (changes are in time order), got " + at->text);
    *previous_at_s = *at_s;
  }
}

bool ReadExistingFile(ReadContext& ctx, const YNode& node, const std::string& path,
                      std::string* resolved) {
  std::string text;
  if (!ReadString(ctx, node, path, &text)) return false;
  const fs::path written(text);
  const fs::path joined = written.is_absolute() ? written : node.pos.source->base_dir / written;
  std::error_code ec;
  const fs::path absolute = fs::absolute(joined, ec).lexically_normal();
  if (ec || !fs::exists(absolute, ec)) {
    ctx.Error(node.pos, path, "file not found: " + absolute.string());
    return false;
  }
  if (!fs::is_regular_file(absolute, ec)) {
    ctx.Error(node.pos, path, "not a regular file: " + absolute.string());
    return false;
  }
  *resolved = absolute.string();
  return true;
}

void ReportBlockError(ReadContext& ctx, const FieldError& error, const std::string& section,
                      const std::vector<std::pair<std::string, std::string>>& renames,
                      const Pos& fallback) {
  // the block's field path, e.g. "drive.motor.electrical.R_s_ohm", to the key path
  std::string key = error.field_path;
  for (const auto& [from, to] : renames)
    if (key.compare(0, from.size(), from) == 0) {
      key = to + key.substr(from.size());
      break;
    }
  const YNode* at = ctx.Given(key);
  if (!at) at = ctx.Given(section);
  ctx.Error(at ? at->pos : fallback, key, error.message);
}

namespace {

// draft the hydro block assumes when neither hull.mass_kg nor hull.box.draft_m is given
constexpr double kDefaultDraftM = 2.0;

// Upper bounds where a finite but huge value would make a run hang or exhaust memory
// rather than fail: the loop steps duration x rate times, the hull block allocates its
// panels up front.
constexpr double kMaxDurationS = 86400.0;       // a day of simulated time
constexpr double kMaxPhysicsRateHz = 1e5;       // 100 x the default step rate
constexpr double kMaxBoxSideM = 1000.0;         // twice the longest ship afloat
constexpr double kMaxBoxTriangles = 1e6;        // 1000 x the default box's 976

// triangles of the generated box: two per panel, n = ceil(side / panel) panels a side
// (MakeBoxHull in src/hydro/hull_mesh.cc)
double BoxTriangles(double length_m, double beam_m, double depth_m, double panel_m) {
  const auto n = [&](double side) { return std::max(1.0, std::ceil(side / panel_m - 1e-9)); };
  const double nx = n(length_m), ny = n(beam_m), nz = n(depth_m);
  return 4.0 * (nx * ny + ny * nz + nz * nx);
}

std::string Approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void ReadMesh(ReadContext& ctx, const YNode& node, HullParams* p) {
  // relative to the file that wrote it, which under extends need not be the loaded one
  std::string resolved;
  if (ReadExistingFile(ctx, node, "hull.mesh", &resolved)) p->mesh_path = resolved;
}

// hull.database: none, strip_theory (the default), or a BEM file read here, so that a
// file the import cannot read is an error at the key (the model reads it again when it
// compiles)
void ReadDatabase(ReadContext& ctx, MapView& hull, const SeaParams& sea, HullParams* p) {
  const YNode* node = hull.Find("database");
  if (!node || node->IsNull()) return;
  std::string text;
  if (!ReadString(ctx, *node, "hull.database", &text)) return;
  if (text == "none") {
    p->database = HullDatabaseSource::kNone;
    return;
  }
  if (text == "strip_theory") {
    p->database = HullDatabaseSource::kStripTheory;
    return;
  }
  std::string resolved;
  if (!ReadExistingFile(ctx, *node, "hull.database", &resolved)) return;
  BemImportOptions options;
  options.rho_kgpm3 = sea.water_density_kgpm3;
  options.g_mps2 = sea.gravity_mps2;
  try {
    const HydroDatabase db = ReadHydroDatabaseFile(resolved, options);
    ValidateHydroDatabase(db);
    if (db.froude_krylov.empty() && p->forces == HullForceModel::kPressure)
      ctx.Error(node->pos, "hull.database",
                "has no Froude-Krylov part: hull.forces pressure integrates it itself and takes only the "
                "diffraction part X - X_FK from the database (give hull.forces: linear, or a file with it)");
  } catch (const std::exception& e) {
    ctx.Error(node->pos, "hull.database",
              std::string("none, strip_theory, or a readable BEM file; cannot read ") + resolved + ": " + e.what());
    return;
  }
  p->database = HullDatabaseSource::kFile;
  p->database_path = resolved;
}

// with a database, A(inf) is the added mass and the radiation memory the damping (an
// explicit damping ratio is viscous damping on top); without one, the ratio model's
// damping is the default
void CheckDatabaseKeys(ReadContext& ctx, const YNode* forces, HullParams* p) {
  if (p->database == HullDatabaseSource::kNone) {
    if (p->forces == HullForceModel::kLinear && forces)
      ctx.Error(forces->pos, "hull.forces", "linear needs a hydrodynamic database: give hull.database");
    if (!ctx.Given("hull.damping.heave")) p->heave_damping_ratio = kRatioModelHeaveDamping;
    if (!ctx.Given("hull.damping.roll")) p->roll_damping_ratio = kRatioModelRollDamping;
    if (!ctx.Given("hull.damping.pitch")) p->pitch_damping_ratio = kRatioModelPitchDamping;
    return;
  }
  if (const YNode* added = ctx.Given("hull.added_mass"))
    ctx.Error(added->pos, "hull.added_mass",
              "not with a hydrodynamic database (hull.database, strip_theory unless given): the added mass "
              "is the database's A(inf); give hull.database: none for the constant ratios");
}

void ReadHull(ReadContext& ctx, MapView& hull, const SeaParams& sea, HullParams* p) {
  const YNode* box_node = hull.Find("box");
  {
    MapView box(&ctx, box_node, "hull.box");
    const Range side{0.0, kMaxBoxSideM, true, false};
    box.Number("length_m", &p->length_m, side);
    box.Number("beam_m", &p->beam_m, side);
    box.Number("depth_m", &p->depth_m, side);
    box.Number("draft_m", &p->draft_m, Range::Positive());
  }
  const YNode* mesh = hull.Find("mesh");
  if (mesh && !mesh->IsNull()) ReadMesh(ctx, *mesh, p);
  hull.Number("panel_size_m", &p->panel_size_m, Range::Positive());
  const YNode* mass = hull.Number("mass_kg", &p->mass_kg, Range::Positive());
  hull.Vector3("cog_m", &p->cog_m, Range::Any());
  hull.Vector3("radii_of_gyration_m", &p->radii_of_gyration_m, Range::Positive());
  const YNode* forces = hull.Enum("forces", &p->forces,
                                  {{"pressure", HullForceModel::kPressure},
                                   {"linear", HullForceModel::kLinear},
                                   {"paper", HullForceModel::kPaper}});
  ReadDatabase(ctx, hull, sea, p);
  // at most ten minutes of memory: a ship's kernel has died out long before
  hull.Number("radiation_memory_s", &p->radiation_memory_s, Range{0.0, 600.0, true, false});
  hull.Enum("paper_reading", &p->paper_reading,
            {{"corrected", PaperForceReading::kCorrected},
             {"literal", PaperForceReading::kLiteral}});
  hull.Number("hydro_rate_Hz", &p->hydro_rate_hz, Range::Positive());
  {
    MapView added = hull.Section("added_mass");
    added.Number("surge", &p->added_mass_ratio[0], Range::NonNegative());
    added.Number("sway", &p->added_mass_ratio[1], Range::NonNegative());
    added.Number("heave", &p->added_mass_ratio[2], Range::NonNegative());
    added.Number("roll", &p->added_inertia_ratio[0], Range::NonNegative());
    added.Number("pitch", &p->added_inertia_ratio[1], Range::NonNegative());
    added.Number("yaw", &p->added_inertia_ratio[2], Range::NonNegative());
  }
  {
    MapView damping = hull.Section("damping");
    damping.Number("heave", &p->heave_damping_ratio, Range::NonNegative());
    damping.Number("roll", &p->roll_damping_ratio, Range::NonNegative());
    damping.Number("pitch", &p->pitch_damping_ratio, Range::NonNegative());
  }
  {
    MapView mooring = hull.Section("mooring");
    mooring.Number("period_s", &p->mooring_period_s, Range::Positive());
    mooring.Number("damping_ratio", &p->mooring_damping_ratio, Range::NonNegative());
  }
  {
    MapView initial = hull.Section("initial");
    initial.Number("heave_m", &p->initial_heave_m, Range::Open(-10.0, 10.0));
    initial.Number("roll_deg", &p->initial_roll_deg, Range::Open(-45.0, 45.0));
    initial.Number("pitch_deg", &p->initial_pitch_deg, Range::Open(-45.0, 45.0));
  }
  CheckDatabaseKeys(ctx, forces, p);

  const bool has_box = box_node && !box_node->IsNull();
  const bool has_mesh = mesh && !mesh->IsNull();
  const YNode* given_mass = ctx.Given("hull.mass_kg");
  const YNode* given_draft = ctx.Given("hull.box.draft_m");
  if (given_mass && given_draft)
    ctx.Error(mass->pos, "hull.mass_kg", "give hull.mass_kg or hull.box.draft_m, not both");
  if (has_mesh && has_box)
    ctx.Error(mesh->pos, "hull.mesh", "give hull.box or hull.mesh, not both");
  if (has_mesh && !given_mass)
    ctx.Error(mesh->pos, "hull.mesh", "a mesh hull needs hull.mass_kg (no box draft to take it from)");
  if (has_mesh && p->forces == HullForceModel::kPaper && forces)
    ctx.Error(forces->pos, "hull.forces", "paper (closed-form box forces) needs a box hull, not hull.mesh");
  if (has_mesh) return;

  // the hull block builds every panel of the box before the first step
  const bool sizes_ok = !ctx.HadError("hull.box.length_m") && !ctx.HadError("hull.box.beam_m") &&
                        !ctx.HadError("hull.box.depth_m") && !ctx.HadError("hull.panel_size_m");
  if (sizes_ok) {
    const double triangles = BoxTriangles(p->length_m, p->beam_m, p->depth_m, p->panel_size_m);
    if (triangles > kMaxBoxTriangles) {
      const YNode* at = ctx.Given("hull.panel_size_m");
      const std::string key = at ? "hull.panel_size_m" : "hull.box";
      if (!at) at = ctx.Given("hull.box");
      // over the limit, a size or the panel was given: the hull section exists
      ctx.Error(at ? at->pos : hull.node()->pos, key,
                "makes " + FormatWhole(triangles) + " triangles of the box hull (at most " +
                    FormatWhole(kMaxBoxTriangles) + "); give a larger hull.panel_size_m, got " +
                    FormatNumber(p->panel_size_m) + " m on a " + FormatNumber(p->length_m) +
                    " x " + FormatNumber(p->beam_m) + " x " + FormatNumber(p->depth_m) + " m box");
    }
  }
  if (ctx.HadError("hull.box.depth_m")) return;

  // the box must float with freeboard left, whichever way its draft is set
  const double depth = p->depth_m;
  if (p->draft_m && given_draft && !ctx.HadError("hull.box.draft_m")) {
    CheckOrder(ctx, "hull.box.draft_m", *p->draft_m, "hull.box.depth_m", depth, false);
  } else if (p->mass_kg && given_mass && !ctx.HadError("hull.mass_kg")) {
    const double draft = *p->mass_kg / (sea.water_density_kgpm3 * p->length_m * p->beam_m);
    if (draft >= depth)
      ctx.Error(given_mass->pos, "hull.mass_kg",
                "floats the box at a draft of " + Approx(draft) +
                    " m, not less than hull.box.depth_m (" + FormatNumber(depth) + "), got " +
                    given_mass->text);
  } else if (!given_mass && !given_draft && depth <= kDefaultDraftM) {
    if (const YNode* n = ctx.Given("hull.box.depth_m"))
      ctx.Error(n->pos, "hull.box.depth_m",
                "must be > 2 (the default draft; give hull.box.draft_m or hull.mass_kg), got " +
                    n->text);
  }
}

void ReadRope(MapView& rope, RopeParams* p) {
  rope.Number("length_m", &p->length_m, Range::Positive());
  rope.Number("speed_mps", &p->speed_mps, Range::Any());
  rope.Number("min_length_m", &p->min_length_m, Range::Positive());
  rope.Number("max_length_m", &p->max_length_m, Range::Positive());
  rope.Number("axial_stiffness_N", &p->axial_stiffness_N, Range::NonNegative());
  rope.Number("axial_damping_ratio", &p->axial_damping_ratio, Range::NonNegative());
  rope.Number("speed_ramp_s", &p->speed_ramp_s, Range::NonNegative());
  rope.Number("max_stretch_fraction", &p->max_stretch_fraction, Range::Positive());
  // at +-90 deg the load would hang level with the boom tip
  rope.Number("initial_alpha_deg", &p->initial_alpha_deg, Range::Open(-90.0, 90.0));
  rope.Number("initial_beta_deg", &p->initial_beta_deg, Range::Open(-90.0, 90.0));
}

// A built-in drive must at least hold its payload still: the current that balances the
// static weight, m g r / (G eta K_t), within the inverter's limit. `heavesim size` checks
// the rest (speed, voltage, acceleration, power) against the scenario's sea.
void CheckDriveHoldsPayload(ReadContext& ctx, const Scenario& s, const Pos& fallback) {
  if (s.control.mode != WinchMode::kBuiltin || ctx.HadErrorIn("drive") || ctx.HadErrorIn("payload") ||
      ctx.HadErrorIn("sea"))
    return;
  const double hover_A = SizeDrive(s.drive, s.payload.mass_kg, 0.0, 0.0, s.sea.gravity_mps2).hover_current_A;
  const double limit_A = s.drive.inverter.current_limit_A;
  if (hover_A <= limit_A) return;
  char what[256];
  std::snprintf(what, sizeof what,
                "the drive cannot hold the payload: its weight needs a hover current m g r / (G eta K_t) of %.4g A, "
                "above drive.inverter.current_limit_A = %.4g A (a lighter payload or a bigger drive; heavesim size)",
                hover_A, limit_A);
  // blame what the scenario set: the payload, else the drive's limit, else the controller
  for (const char* key : {"payload.mass_kg", "drive.inverter.current_limit_A", "drive.winch.gear_ratio",
                          "drive.winch.drum_radius_m", "drive.motor.psi_f_Wb", "control.controller"}) {
    if (const YNode* n = ctx.Given(key)) {
      ctx.Error(n->pos, key, what);
      return;
    }
  }
  ctx.Error(fallback, "payload.mass_kg", what);
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& RenamedKeys() {
  // the unit-suffix rule of scenarios/README.md: SI symbols in SI case, run together
  static const std::vector<std::pair<std::string, std::string>> kRenamed = {
      {"physics.rate_hz", "physics.rate_Hz"},
      {"physics.output_rate_hz", "physics.output_rate_Hz"},
      {"hull.hydro_rate_hz", "hull.hydro_rate_Hz"},
      {"sensors.rate_hz", "sensors.rate_Hz"},
      {"drive.motor.rotor_inertia_kg_m2", "drive.motor.rotor_inertia_kgm2"},
      {"drive.winch.drum_inertia_kg_m2", "drive.winch.drum_inertia_kgm2"},
      {"drive.winch.viscous_friction_Nm_s_rad", "drive.winch.viscous_friction_Nmsprad"},
      {"drive.current_loop.bandwidth_rad_s", "drive.current_loop.bandwidth_radps"},
      {"drive.speed_loop.natural_frequency_rad_s", "drive.speed_loop.natural_frequency_radps"},
      {"control.pi.kp_1_s", "control.pi.kp_1ps"},
      {"control.pi.ki_1_s2", "control.pi.ki_1ps2"},
      {"control.adrc.controller_bandwidth_rad_s", "control.adrc.controller_bandwidth_radps"},
      {"control.adrc.observer_bandwidth_rad_s", "control.adrc.observer_bandwidth_radps"},
  };
  return kRenamed;
}

void ReadScenario(ReadContext& ctx, const YNode& root, Scenario* s) {
  for (const auto& [old_path, new_path] : RenamedKeys()) ctx.NoteRenamed(old_path, new_path);
  MapView top(&ctx, &root, "");
  top.String("name", &s->name);
  // consumed by the loader before this; listed so that typos of it get a suggestion
  top.Find("extends");
  top.Number("duration_s", &s->duration_s, Range{0.0, kMaxDurationS, true, false});
  top.Unsigned("seed", &s->seed);
  {
    MapView sea = top.Section("sea");
    ReadSea(ctx, sea, &s->sea);
  }
  {
    MapView hull = top.Section("hull");
    ReadHull(ctx, hull, s->sea, &s->hull);
  }
  {
    MapView crane = top.Section("crane");
    crane.Vector3("boom_tip_m", &s->crane.boom_tip_m, Range::Any());
  }
  {
    MapView payload = top.Section("payload");
    ReadPayload(ctx, payload, &s->payload);
  }
  {
    MapView rope = top.Section("rope");
    ReadRope(rope, &s->rope);
  }
  {
    MapView lift = top.Section("lift");
    ReadLift(ctx, lift, *s, &s->lift);
  }
  {
    MapView physics = top.Section("physics");
    physics.Number("rate_Hz", &s->physics.rate_hz, Range{0.0, kMaxPhysicsRateHz, true, false});
    physics.Number("output_rate_Hz", &s->physics.output_rate_hz, Range::Positive());
    physics.Bool("fixed_hull", &s->physics.fixed_hull);
    // the hanging load pulls with its weight: a factor <= 1 would fault at rest
    physics.Number("max_tension_factor", &s->physics.max_tension_factor,
                   Range{1.0, Range{}.hi, true, false});
  }
  // the winch: control reads the drive (defaults, limits) and the physics step
  {
    MapView drive = top.Section("drive");
    ReadDrive(ctx, drive, root.pos, &s->drive);
  }
  {
    MapView control = top.Section("control");
    ReadControl(ctx, control, *s, root.pos, &s->control);
  }
  {
    MapView predict = top.Section("predict");
    ReadPredict(ctx, predict, s->control.period_s, &s->predict);
  }
  {
    MapView sensors = top.Section("sensors");
    ReadSensors(ctx, sensors, &s->sensors);
  }

  // the winch limits bracket the start length; the multi-rate loop needs the physics
  // step to be the fastest rate
  const RopeParams& r = s->rope;
  CheckOrder(ctx, "rope.min_length_m", r.min_length_m, "rope.length_m", r.length_m, false);
  CheckOrder(ctx, "rope.length_m", r.length_m, "rope.max_length_m", r.max_length_m, false);
  CheckOrder(ctx, "physics.output_rate_Hz", s->physics.output_rate_hz, "physics.rate_Hz",
             s->physics.rate_hz, true);
  CheckOrder(ctx, "hull.hydro_rate_Hz", s->hull.hydro_rate_hz, "physics.rate_Hz",
             s->physics.rate_hz, true);
  CheckDriveHoldsPayload(ctx, *s, root.pos);
}

std::vector<std::string> ScenarioKeyPaths() {
  std::vector<Diagnostic> ignored;
  ReadContext ctx(&ignored);
  YNode empty;
  empty.kind = YNode::Kind::kMap;
  Scenario s;
  ReadScenario(ctx, empty, &s);
  return {ctx.known_paths().begin(), ctx.known_paths().end()};
}

}  // namespace heavesim::scenario_detail
