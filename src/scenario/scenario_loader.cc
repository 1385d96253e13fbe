#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <string_view>
#include <tuple>
#include <utility>

#include "scenario/scenario_keys.h"
#include "scenario/file_text.h"
#include "scenario/yaml_read.h"
#include "scenario/yaml_tree.h"

namespace heavesim {

namespace {

// A diagnostic is one line of a terminal: control characters (a quoted key with "\n" in
// it, a --set with a carriage return; found by tests/fuzz) are written as escapes, and
// echoes of huge names and values are cut, at a UTF-8 character boundary.
std::string Printable(std::string_view text, size_t max_bytes) {
  std::string out;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  if (out.size() <= max_bytes) return out;
  size_t cut = max_bytes - 3;
  while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80) --cut;
  return out.substr(0, cut) + "...";
}

}  // namespace

std::string Diagnostic::Format() const {
  // long enough for every key of the schema and every message of the loader
  constexpr size_t kMaxPathBytes = 4096, kMaxKeyBytes = 200, kMaxMessageBytes = 1000;
  std::string out = Printable(file, kMaxPathBytes) + ":" + std::to_string(line) + ":" +
                    std::to_string(column) + ": ";
  if (!key.empty()) out += Printable(key, kMaxKeyBytes) + ": ";
  return out + Printable(message, kMaxMessageBytes);
}

namespace {

using namespace scenario_detail;
namespace fs = std::filesystem;

// files extending one another below the loaded one; the shipped chains are 3 deep, and
// a deeper one is generated or a mistake (each level is a file read and a merge)
constexpr size_t kMaxExtendsDepth = 32;

fs::path Identity(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  if (ec) c = fs::absolute(p, ec).lexically_normal();
  return c;
}

std::string Trim(std::string s) {
  const char* ws = " \t";
  s.erase(0, s.find_first_not_of(ws));
  s.erase(s.find_last_not_of(ws) + 1);
  return s;
}

class Loader {
 public:
  std::vector<Diagnostic> errors;

  /// Parses `text` and the chain of files it extends; returns the merged map, or
  /// nothing when `text` itself gave no usable map.
  std::optional<YNode> LoadChain(const std::string& text, const std::string& display_path) {
    auto source = std::make_shared<const Source>(
        Source{display_path, fs::path(display_path).parent_path()});
    YNode root;
    if (!ParseYaml(text, source, ParseOrigin{}, &root, &errors)) return std::nullopt;
    if (root.IsNull()) {
      errors.push_back(MakeDiagnostic(Pos{source, 1, 1}, "", "scenario is empty"));
      return std::nullopt;
    }
    if (root.kind != YNode::Kind::kMap) {
      const std::string got = root.kind == YNode::Kind::kScalar && !root.is_string
                                  ? "the text \"" + Describe(root) + "\""
                                  : Describe(root);
      errors.push_back(MakeDiagnostic(root.pos, "", "a scenario is a map of keys, got " + got));
      return std::nullopt;
    }
    YNode merged;
    merged.kind = YNode::Kind::kMap;
    merged.pos = root.pos;
    if (const YEntry* ext = root.Find("extends")) {
      const YNode target = ext->value;
      root.Erase("extends");
      if (std::optional<YNode> base = LoadBase(target, *source)) merged = std::move(*base);
    }
    MergeInto(&merged, root);
    return merged;
  }

  /// --set a.b.c=value: the value is YAML (scalar or flow), positioned in the
  /// override string so that messages point at it.
  void ApplyOverride(YNode* doc, const std::string& override_text) {
    static const auto source = std::make_shared<const Source>(Source{"--set", fs::path()});
    const size_t eq = override_text.find('=');
    if (eq == std::string::npos) {
      errors.push_back(MakeDiagnostic(Pos{source, 1, 1}, "",
                                      "expected KEY=VALUE, got \"" + override_text + "\""));
      return;
    }
    const std::string key = Trim(override_text.substr(0, eq));
    const Pos value_pos{source, 1, static_cast<int>(eq) + 2};
    std::vector<std::string> segments;
    for (size_t start = 0;;) {
      const size_t dot = key.find('.', start);
      segments.push_back(key.substr(start, dot == std::string::npos ? dot : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    // the schema's keys are ASCII names; the value is checked as YAML text below
    const bool printable = std::all_of(key.begin(), key.end(), [](char c) {
      return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F;
    });
    if (!printable ||
        std::any_of(segments.begin(), segments.end(), [](const auto& s) { return s.empty(); })) {
      errors.push_back(MakeDiagnostic(Pos{source, 1, 1}, key,
                                      "expected KEY=VALUE with KEY like rope.length_m, got \"" +
                                          override_text + "\""));
      return;
    }
    if (segments[0] == "extends") {
      errors.push_back(MakeDiagnostic(value_pos, "extends", "cannot be given with --set"));
      return;
    }
    YNode node;
    const ParseOrigin origin{0, static_cast<int>(eq) + 1, key};
    if (!ParseYaml(override_text.substr(eq + 1), source, origin, &node, &errors)) return;
    // a.b.c=v becomes {a: {b: {c: v}}}, built from the inside out
    for (size_t i = segments.size(); i-- > 0;) {
      YNode map;
      map.kind = YNode::Kind::kMap;
      map.pos = value_pos;
      map.entries.push_back(YEntry{segments[i], value_pos, std::move(node)});
      node = std::move(map);
    }
    MergeInto(doc, node);
  }

  void StartChain(const std::string& path) {
    chain_ = {Identity(path)};
    chain_names_ = {path};
  }

 private:
  std::optional<YNode> LoadBase(const YNode& target, const Source& from) {
    if (target.kind != YNode::Kind::kScalar || target.text.empty()) {
      errors.push_back(MakeDiagnostic(target.pos, "extends",
                                      "expected the path of a scenario file, got " +
                                          Describe(target)));
      return std::nullopt;
    }
    const fs::path written(target.text);
    const fs::path path =
        (written.is_absolute() ? written : from.base_dir / written).lexically_normal();
    const fs::path id = Identity(path);
    if (std::find(chain_.begin(), chain_.end(), id) != chain_.end()) {
      std::string cycle;
      for (const std::string& name : chain_names_) cycle += name + " -> ";
      errors.push_back(MakeDiagnostic(target.pos, "extends", "cycle: " + cycle + path.string()));
      return std::nullopt;
    }
    if (chain_.size() > kMaxExtendsDepth) {
      errors.push_back(MakeDiagnostic(
          target.pos, "extends",
          "too deep: at most " + std::to_string(kMaxExtendsDepth) + " levels of extends below " +
              chain_names_.front() + ", got more"));
      return std::nullopt;
    }
    std::string text, why;
    if (!ReadFileText(path, &text, &why)) {
      errors.push_back(MakeDiagnostic(target.pos, "extends", why));
      return std::nullopt;
    }
    chain_.push_back(id);
    chain_names_.push_back(path.string());
    std::optional<YNode> base = LoadChain(text, path.string());
    chain_.pop_back();
    chain_names_.pop_back();
    // a run is named after the file it was started from, not after its ancestors
    if (base) base->Erase("name");
    return base;
  }

  std::vector<fs::path> chain_;  // files being loaded, outermost first, for cycles
  std::vector<std::string> chain_names_;
};

// by file (in order of first report), then by position; one line per problem
void SortDiagnostics(std::vector<Diagnostic>* diags) {
  std::map<std::string, size_t> rank;
  for (const Diagnostic& d : *diags) rank.emplace(d.file, rank.size());
  std::stable_sort(diags->begin(), diags->end(), [&](const Diagnostic& a, const Diagnostic& b) {
    return std::tuple(rank[a.file], a.line, a.column) < std::tuple(rank[b.file], b.line, b.column);
  });
  std::vector<Diagnostic> unique;
  for (Diagnostic& d : *diags) {
    const std::string text = d.Format();
    if (std::none_of(unique.begin(), unique.end(),
                     [&](const Diagnostic& u) { return u.Format() == text; }))
      unique.push_back(std::move(d));
  }
  *diags = std::move(unique);
}

void SetResolvedPath(YNode* root, std::string_view section, std::string_view key,
                     const std::string& absolute) {
  if (absolute.empty()) return;
  if (YEntry* sec = root->Find(section))
    if (YEntry* value = sec->value.Find(key)) {
      // a file given as a mapping names its path under `file`
      if (value->value.kind == YNode::Kind::kMap) value = value->value.Find("file");
      if (!value) return;
      value->value.text = absolute;
      value->value.is_string = true;
    }
}

YNode Scalar(std::string text) {
  YNode n;
  n.kind = YNode::Kind::kScalar;
  n.text = std::move(text);
  return n;
}

YNode MapOf(std::vector<std::pair<std::string, YNode>> entries) {
  YNode m;
  m.kind = YNode::Kind::kMap;
  for (auto& [key, value] : entries) m.entries.push_back(YEntry{key, Pos{}, std::move(value)});
  return m;
}

ScenarioLoad Load(const std::string* text_in_memory, const std::string& path,
                  const std::vector<std::string>& overrides) {
  ScenarioLoad out;
  Loader loader;
  std::optional<Scenario> candidate;
  try {
    std::string text, why;
    bool have_text = true;
    if (text_in_memory) {
      text = *text_in_memory;
    } else if (!ReadFileText(path, &text, &why)) {
      loader.errors.push_back(Diagnostic{path, 1, 1, "", why});
      have_text = false;
    }
    loader.StartChain(path);
    std::optional<YNode> merged;
    if (have_text) merged = loader.LoadChain(text, path);
    if (merged) {
      for (const std::string& o : overrides) loader.ApplyOverride(&*merged, o);
      Scenario s;
      s.source_path = path;
      s.name = fs::path(path).stem().string();
      ReadContext ctx(&loader.errors);
      ReadScenario(ctx, *merged, &s);
      ctx.ReportUnknowns();
      for (const auto& [key, node] : ctx.given())
        if (node && node->pos.source)
          s.given_at[key] = SourcePosition{node->pos.source->name, node->pos.line, node->pos.column};
      // the resolved document stands on its own: its mesh and plugin paths no longer
      // depend on which file of the extends chain wrote them
      SetResolvedPath(&*merged, "hull", "mesh", s.hull.mesh_path);
      SetResolvedPath(&*merged, "hull", "database", s.hull.database_file.path);
      SetResolvedPath(&*merged, "payload", "mesh", s.payload.mesh_path);
      SetResolvedPath(&*merged, "control", "plugin", s.control.plugin_path);
      out.resolved_yaml = EmitSorted(*merged);
      s.content_hash = Fnv1a64Hex(out.resolved_yaml);
      s.resolved_yaml = out.resolved_yaml;
      candidate = std::move(s);
    }
  } catch (const std::exception& e) {
    loader.errors.push_back(Diagnostic{path, 1, 1, "", std::string("internal error: ") + e.what()});
  } catch (...) {
    loader.errors.push_back(Diagnostic{path, 1, 1, "", "internal error"});
  }
  SortDiagnostics(&loader.errors);
  out.errors = std::move(loader.errors);
  if (out.errors.empty() && candidate) out.scenario = std::move(candidate);
  return out;
}

}  // namespace

// Load() catches everything itself; this is the last line for errors in its handlers
ScenarioLoad LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  try {
    return Load(nullptr, path, overrides);
  } catch (...) {
    ScenarioLoad out;
    out.errors.push_back(Diagnostic{path, 1, 1, "", "internal error"});
    return out;
  }
}

ScenarioLoad LoadScenarioFromString(const std::string& yaml_text, const std::string& virtual_path,
                                    const std::vector<std::string>& overrides) {
  try {
    return Load(&yaml_text, virtual_path, overrides);
  } catch (...) {
    ScenarioLoad out;
    out.errors.push_back(Diagnostic{virtual_path, 1, 1, "", "internal error"});
    return out;
  }
}

Diagnostic DiagnosticAt(const Scenario& scenario, const std::string& key, std::string message) {
  Diagnostic d{scenario.source_path, 1, 1, key, std::move(message)};
  if (auto it = scenario.given_at.find(key); it != scenario.given_at.end()) {
    d.file = it->second.file;
    d.line = it->second.line;
    d.column = it->second.column;
  }
  return d;
}

std::string WinchConfigYaml(const ScenarioLoad& load) {
  return load.ok() ? WinchConfigYaml(*load.scenario) : std::string();
}

std::string WinchConfigYaml(const Scenario& s) {
  // the resolved document parses: it was emitted from a tree that did
  YNode resolved;
  std::vector<Diagnostic> ignored;
  static const auto source = std::make_shared<const Source>(Source{"resolved", fs::path()});
  if (!ParseYaml(s.resolved_yaml, source, ParseOrigin{}, &resolved, &ignored)) return {};
  // the values every check of drive and control compares against, written out even
  // when defaulted, so that this document validates exactly when the whole one did
  YNode doc = MapOf({
      {"seed", Scalar(std::to_string(s.seed))},
      {"duration_s", Scalar(FormatNumber(s.duration_s))},
      {"physics", MapOf({{"rate_Hz", Scalar(FormatNumber(s.physics.rate_hz))},
                         {"output_rate_Hz", Scalar(FormatNumber(s.physics.output_rate_hz))}})},
      {"hull", MapOf({{"hydro_rate_Hz", Scalar(FormatNumber(s.hull.hydro_rate_hz))}})},
      // the load the drive holds: control.speed_cap_mps defaults to the drive's reach
      // holding m g, and the loader checks that the drive can hold it at all
      {"payload", MapOf({{"mass_kg", Scalar(FormatNumber(s.payload.mass_kg))}})},
      {"sea", MapOf({{"gravity_mps2", Scalar(FormatNumber(s.sea.gravity_mps2))}})},
  });
  for (const char* section : {"drive", "control"})
    if (const YEntry* e = resolved.Find(section)) doc.entries.push_back(*e);
  return EmitSorted(doc);
}

}  // namespace heavesim
