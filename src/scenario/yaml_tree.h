// A YAML document as a plain tree that remembers where every node and key came from.
// Private to the scenario block. yaml-cpp's own YAML::Node keeps the first of two
// duplicate keys silently and has no key positions, so the strict loader builds this
// tree from the parser's events instead and does its own merging and emitting.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario_loader.h"

namespace heavesim::scenario_detail {

/// Where text came from: the name diagnostics print, and the folder that relative
/// paths written in it (extends, hull.mesh) are resolved against.
struct Source {
  std::string name;                // "scenarios/paper/case1.yaml" or "--set"
  std::filesystem::path base_dir;  // empty: the current directory
};

/// A 1-based position in a source.
struct Pos {
  std::shared_ptr<const Source> source;
  int line = 1;
  int column = 1;
};

struct YEntry;

struct YNode {
  enum class Kind { kNull, kScalar, kList, kMap };
  Kind kind = Kind::kNull;
  Pos pos;
  std::string text;             // kScalar: the text as written, without quotes
  bool is_string = false;       // quoted, block or !!str: never read as a number or bool
  std::vector<YNode> items;     // kList
  std::vector<YEntry> entries;  // kMap, in document order, keys unique after parsing

  bool IsNull() const { return kind == Kind::kNull; }
  const YEntry* Find(std::string_view key) const;
  YEntry* Find(std::string_view key);
  void Erase(std::string_view key);
};

struct YEntry {
  std::string key;
  Pos key_pos;
  YNode value;
};

/// Offsets added to the parser's positions, for text cut out of a longer line (--set).
struct ParseOrigin {
  int line_offset = 0;
  int column_offset = 0;
  std::string key;  // key named by syntax errors, empty for a whole file
};

/// Parses one YAML document into `*out`. Rejects binary and non-UTF-8 text, syntax
/// errors, several documents and duplicate keys, each as a diagnostic. An empty
/// document gives a null node. Returns false when no usable tree came out.
bool ParseYaml(const std::string& text, const std::shared_ptr<const Source>& source,
               const ParseOrigin& origin, YNode* out, std::vector<Diagnostic>* errors);

/// Deep merge: maps merge key by key, everything else (lists too) replaces.
void MergeInto(YNode* base, const YNode& over);

/// Block YAML with the keys of every map sorted, so equal documents give equal text.
std::string EmitSorted(const YNode& root);

/// "a map", "a list", "null", or the scalar as written (strings in quotes, abbreviated).
std::string Describe(const YNode& node);

/// Text a message repeats, cut to its first 40 bytes (at a character boundary) with the
/// length added when it is longer than 60: "10000000000... (401 characters)".
std::string Abbreviate(std::string_view text);

Diagnostic MakeDiagnostic(const Pos& pos, std::string key, std::string message);

std::string JoinKey(const std::string& path, std::string_view key);

}  // namespace heavesim::scenario_detail
