// Typed, strict reading of a YNode tree: every getter checks the type and the range
// and reports with the value's position; every map remembers which keys were asked
// for, so the keys nobody asked for are reported as unknown, with a suggestion.
// Private to the scenario block.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/types.h"
#include "scenario/yaml_tree.h"

namespace heavesim::scenario_detail {

/// Allowed interval of a number. Non-finite numbers are always out of range.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, Range{}.hi, true, false}; }
  static Range NonNegative() { return {0.0, Range{}.hi, false, false}; }
  static Range Closed(double a, double b) { return {a, b, false, false}; }
  static Range Open(double a, double b) { return {a, b, true, true}; }
  bool Contains(double v) const;
  std::string Describe() const;  // "> 0", ">= 0", "in [0, 30]", "in (-90, 90)"
};

/// Shortest text that reads back as the same double: 25, 0.2, 1312000.
std::string FormatNumber(double v);

/// The same, but whole numbers below 1e15 written out in full, for limits and counts in
/// messages: 100000, not 1e+05.
std::string FormatWhole(double v);

/// Damerau (optimal string alignment) distance, for did-you-mean suggestions.
int EditDistance(std::string_view a, std::string_view b);

/// The closest candidate within a typo's reach of `word`, or empty.
std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

class ReadContext {
 public:
  explicit ReadContext(std::vector<Diagnostic>* errors) : errors_(errors) {}

  void Error(const Pos& pos, const std::string& key, std::string message);
  /// True when `path` itself was reported: checks across keys then stay quiet
  /// rather than compare against a default the bad value left in place.
  bool HadError(const std::string& path) const { return bad_.count(path) > 0; }
  /// True when `section` or any key below it (`section.x`, `section[0]`) was reported.
  bool HadErrorIn(const std::string& section) const;

  /// Where each leaf value was given (absent: defaulted), for checks across keys.
  const YNode* Given(const std::string& path) const;
  const std::map<std::string, const YNode*>& given() const { return given_; }
  void NoteGiven(const std::string& path, const YNode* node) { given_[path] = node; }

  /// Every key the schema asked for, as dotted paths (list items as `list[].key`).
  const std::set<std::string>& known_paths() const { return known_; }
  void NoteKnown(const std::string& path) { known_.insert(path); }

  /// Unknown keys are reported once the whole schema has been walked, so that a key
  /// given at the wrong level can point to where it belongs.
  void NoteUnknown(const YEntry& entry, const std::string& map_path,
                   std::vector<std::string> keys_here);
  /// A key path the schema used to spell differently: an unknown key at `old_path` is
  /// reported as renamed, with `new_path` as the suggestion.
  void NoteRenamed(const std::string& old_path, const std::string& new_path) {
    renamed_[old_path] = new_path;
  }
  void ReportUnknowns();

 private:
  struct Unknown {
    Pos pos;
    std::string map_path;
    std::string key;
    std::vector<std::string> keys_here;
  };
  std::vector<Diagnostic>* errors_;
  std::set<std::string> bad_;
  std::map<std::string, const YNode*> given_;
  std::set<std::string> known_;
  std::vector<Unknown> unknowns_;
  std::map<std::string, std::string> renamed_;
};

// Readers of a single node; each reports and returns false on a bad value.
bool ReadNumber(ReadContext& ctx, const YNode& node, const std::string& path, Range range,
                double* out);
bool ReadInteger(ReadContext& ctx, const YNode& node, const std::string& path, long long lo,
                 long long hi, long long* out);
bool ReadUnsigned(ReadContext& ctx, const YNode& node, const std::string& path,
                  std::uint64_t* out);
bool ReadBool(ReadContext& ctx, const YNode& node, const std::string& path, bool* out);
bool ReadString(ReadContext& ctx, const YNode& node, const std::string& path, std::string* out);
bool ReadVec3(ReadContext& ctx, const YNode& node, const std::string& path, Range each,
              Vec3* out);
/// Index into `names`, or -1 after reporting.
int ReadChoice(ReadContext& ctx, const YNode& node, const std::string& path,
               const std::vector<std::string>& names);

/// One map of the schema. A missing section (or one given as null) reads as empty,
/// so that every getter still runs, leaves its default and registers its key.
/// Getters leave *out untouched when the key is absent or its value is bad, and
/// return the value node when it was given.
class MapView {
 public:
  MapView(ReadContext* ctx, const YNode* node, std::string path);
  MapView(const MapView&) = delete;
  MapView& operator=(const MapView&) = delete;
  ~MapView();  // reports the keys nobody asked for

  const std::string& path() const { return path_; }
  const YNode* node() const { return node_; }
  std::string KeyPath(std::string_view key) const { return JoinKey(path_, key); }

  /// The value node of `key` (null when absent), marking the key as valid here.
  const YNode* Find(std::string_view key);
  /// A nested map of the schema.
  MapView Section(std::string_view key);

  const YNode* Number(std::string_view key, double* out, Range range);
  /// Optional numbers also accept null, which clears an inherited value.
  const YNode* Number(std::string_view key, std::optional<double>* out, Range range);
  const YNode* Integer(std::string_view key, int* out, int lo, int hi);
  const YNode* Unsigned(std::string_view key, std::uint64_t* out);
  const YNode* Bool(std::string_view key, bool* out);
  const YNode* String(std::string_view key, std::string* out);
  const YNode* Vector3(std::string_view key, Vec3* out, Range each);
  const YNode* Vector3(std::string_view key, std::optional<Vec3>* out, Range each);
  template <class E>
  const YNode* Enum(std::string_view key, E* out,
                    std::initializer_list<std::pair<const char*, E>> names);

 private:
  ReadContext* ctx_;
  const YNode* node_;  // a map, or null when absent
  std::string path_;
  std::vector<std::string> asked_;
};

template <class E>
const YNode* MapView::Enum(std::string_view key, E* out,
                           std::initializer_list<std::pair<const char*, E>> names) {
  const YNode* v = Find(key);
  if (!v) return nullptr;
  std::vector<std::string> words;
  for (const auto& [word, value] : names) words.emplace_back(word);
  const int i = ReadChoice(*ctx_, *v, KeyPath(key), words);
  if (i >= 0) *out = (names.begin() + i)->second;
  return v;
}

}  // namespace heavesim::scenario_detail
