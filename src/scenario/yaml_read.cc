#include "scenario/yaml_read.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <regex>

namespace heavesim::scenario_detail {
namespace {

enum class NumberText { kNotANumber, kFinite, kNonFinite };

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// YAML 1.2 core-schema numbers, plus the spellings of inf and nan people type, so
// that those are reported as out of range rather than as "not a number"
NumberText ParseNumberText(std::string_view t, double* v) {
  std::string_view body = t;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
  const std::string word = Lower(body);
  if (word == ".inf" || word == "inf" || word == "infinity" || word == ".nan" || word == "nan")
    return NumberText::kNonFinite;
  size_t i = 0, digits = 0;
  while (i < body.size() && IsDigit(body[i])) ++i, ++digits;
  if (i < body.size() && body[i] == '.') {
    ++i;
    while (i < body.size() && IsDigit(body[i])) ++i, ++digits;
  }
  if (digits == 0) return NumberText::kNotANumber;
  if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
    ++i;
    if (i < body.size() && (body[i] == '+' || body[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < body.size() && IsDigit(body[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return NumberText::kNotANumber;
  }
  if (i != body.size()) return NumberText::kNotANumber;
  // from_chars does not take a leading '+', and unlike strtod ignores the locale
  const std::string_view digits_text = t[0] == '+' ? t.substr(1) : t;
  const auto r = std::from_chars(digits_text.data(), digits_text.data() + digits_text.size(), *v);
  if (r.ec == std::errc::result_out_of_range) return NumberText::kNonFinite;
  return std::isfinite(*v) ? NumberText::kFinite : NumberText::kNonFinite;
}

bool IsIntegerText(std::string_view t) {
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  return !t.empty() && std::all_of(t.begin(), t.end(), IsDigit);
}

// for type errors: quote scalars, and say when quotes made a number a string
std::string Got(const YNode& node) {
  if (node.kind != YNode::Kind::kScalar) return Describe(node);
  return (node.is_string ? "the string \"" : "\"") + Abbreviate(node.text) + "\"";
}

// "unit" suffixes are often left out or mistyped: duration vs duration_s
std::string_view Stem(std::string_view key) {
  const size_t cut = key.rfind('_');
  return cut == std::string_view::npos || cut == 0 ? key : key.substr(0, cut);
}

std::string NormalizeIndices(const std::string& path) {
  static const std::regex index(R"(\[[0-9]+\])");
  return std::regex_replace(path, index, "[]");
}

std::string LastSegment(const std::string& path) {
  const size_t cut = path.find_last_of(".]");
  return cut == std::string::npos ? path : path.substr(cut + 1);
}

}  // namespace

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::Describe() const {
  // bounds read as written in the README: 100000, not 1e+05
  const auto text = FormatWhole;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + text(lo) + ", " + text(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + text(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + text(hi);
  return "finite";
}

std::string FormatNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string FormatWhole(double v) {
  return v == std::trunc(v) && std::abs(v) < 1e15 ? std::to_string(static_cast<long long>(v))
                                                   : FormatNumber(v);
}

int EditDistance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  // no typo of a key is this long, and the distance table grows with the word
  if (word.size() > 64) return {};
  const int reach = word.size() <= 3 ? 1 : std::max<int>(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int best_d = reach + 1;
  for (const std::string& c : candidates) {
    const int d = std::min(EditDistance(word, c), EditDistance(word, Stem(c)));
    if (d < best_d && d < static_cast<int>(c.size())) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

void ReadContext::Error(const Pos& pos, const std::string& key, std::string message) {
  bad_.insert(key);
  errors_->push_back(MakeDiagnostic(pos, key, std::move(message)));
}

bool ReadContext::HadErrorIn(const std::string& section) const {
  for (auto it = bad_.lower_bound(section); it != bad_.end(); ++it) {
    if (it->compare(0, section.size(), section) != 0) break;
    if (it->size() == section.size() || (*it)[section.size()] == '.' ||
        (*it)[section.size()] == '[')
      return true;
  }
  return false;
}

const YNode* ReadContext::Given(const std::string& path) const {
  auto it = given_.find(path);
  return it == given_.end() || it->second->IsNull() ? nullptr : it->second;
}

void ReadContext::NoteUnknown(const YEntry& entry, const std::string& map_path,
                              std::vector<std::string> keys_here) {
  unknowns_.push_back(Unknown{entry.key_pos, map_path, entry.key, std::move(keys_here)});
}

void ReadContext::ReportUnknowns() {
  for (const Unknown& u : unknowns_) {
    const std::string key = JoinKey(u.map_path, u.key);
    if (const auto r = renamed_.find(key); r != renamed_.end()) {
      Error(u.pos, key, "unknown key (renamed); did you mean \"" + r->second + "\"?");
      continue;
    }
    const std::string near = ClosestMatch(u.key, u.keys_here);
    if (!near.empty()) {
      Error(u.pos, key, "unknown key; did you mean \"" + JoinKey(u.map_path, near) + "\"?");
      continue;
    }
    // the same name one level up or down: a key put in the wrong section
    std::vector<std::string> elsewhere;
    for (const std::string& p : known_)
      if (LastSegment(p) == u.key && p.find("[]") == std::string::npos) elsewhere.push_back(p);
    if (!elsewhere.empty()) {
      std::string list;
      for (size_t i = 0; i < elsewhere.size(); ++i)
        list += (i ? " or \"" : "\"") + elsewhere[i] + "\"";
      Error(u.pos, key, "unknown key here; did you mean " + list + "?");
      continue;
    }
    std::string valid;
    for (size_t i = 0; i < u.keys_here.size(); ++i) valid += (i ? ", " : "") + u.keys_here[i];
    Error(u.pos, key, "unknown key; valid keys here: " + valid);
  }
  unknowns_.clear();
}

bool ReadNumber(ReadContext& ctx, const YNode& node, const std::string& path, Range range,
                double* out) {
  double v = 0.0;
  const NumberText kind = node.kind == YNode::Kind::kScalar && !node.is_string
                              ? ParseNumberText(node.text, &v)
                              : NumberText::kNotANumber;
  if (kind == NumberText::kNotANumber) {
    ctx.Error(node.pos, path, "expected a number, got " + Got(node));
    return false;
  }
  if (kind == NumberText::kNonFinite || !range.Contains(v)) {
    const std::string want = range.Describe();
    ctx.Error(node.pos, path,
              (kind == NumberText::kNonFinite
                   ? (want == "finite" ? std::string("must be finite") : "must be finite and " + want)
                   : "must be " + want) +
                  ", got " + Abbreviate(node.text));
    return false;
  }
  *out = v;
  return true;
}

bool ReadInteger(ReadContext& ctx, const YNode& node, const std::string& path, long long lo,
                 long long hi, long long* out) {
  double ignored = 0.0;
  if (node.kind != YNode::Kind::kScalar || node.is_string) {
    ctx.Error(node.pos, path, "expected an integer, got " + Got(node));
    return false;
  }
  if (!IsIntegerText(node.text)) {
    ctx.Error(node.pos, path,
              ParseNumberText(node.text, &ignored) == NumberText::kNotANumber
                  ? "expected an integer, got " + Got(node)
                  : "must be an integer, got " + Abbreviate(node.text));
    return false;
  }
  long long v = 0;
  std::string_view t = node.text;
  if (t[0] == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || v < lo || v > hi) {
    const bool open_top = hi == std::numeric_limits<long long>::max();
    ctx.Error(node.pos, path,
              (open_top ? "must be >= " + std::to_string(lo)
                        : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]") +
                  ", got " + Abbreviate(node.text));
    return false;
  }
  *out = v;
  return true;
}

bool ReadUnsigned(ReadContext& ctx, const YNode& node, const std::string& path,
                  std::uint64_t* out) {
  // negative and non-integer text gets the same messages as any integer
  if (node.kind != YNode::Kind::kScalar || node.is_string || !IsIntegerText(node.text) ||
      node.text[0] == '-') {
    long long probe = 0;
    if (!ReadInteger(ctx, node, path, 0, std::numeric_limits<long long>::max(), &probe))
      return false;
    *out = static_cast<std::uint64_t>(probe);
    return true;
  }
  std::string_view t = node.text;
  if (t[0] == '+') t.remove_prefix(1);
  std::uint64_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc()) {
    ctx.Error(node.pos, path, "must be < 2^64, got " + Abbreviate(node.text));
    return false;
  }
  *out = v;
  return true;
}

bool ReadBool(ReadContext& ctx, const YNode& node, const std::string& path, bool* out) {
  const std::string word = node.kind == YNode::Kind::kScalar && !node.is_string ? Lower(node.text) : "";
  // only YAML 1.2's spellings: yes/no/on/off are YAML 1.1 and surprise people
  if (word == "true" || word == "false") {
    *out = word == "true";
    return true;
  }
  ctx.Error(node.pos, path, "expected true or false, got " + Got(node));
  return false;
}

bool ReadString(ReadContext& ctx, const YNode& node, const std::string& path, std::string* out) {
  if (node.kind != YNode::Kind::kScalar) {
    ctx.Error(node.pos, path, "expected a string, got " + Describe(node));
    return false;
  }
  if (node.text.empty()) {
    ctx.Error(node.pos, path, "must not be empty");
    return false;
  }
  *out = node.text;
  return true;
}

bool ReadVec3(ReadContext& ctx, const YNode& node, const std::string& path, Range each,
              Vec3* out) {
  if (node.kind != YNode::Kind::kList) {
    ctx.Error(node.pos, path, "expected a list of 3 numbers [x, y, z], got " + Got(node));
    return false;
  }
  if (node.items.size() != 3) {
    ctx.Error(node.pos, path,
              "expected 3 numbers [x, y, z], got " + std::to_string(node.items.size()));
    return false;
  }
  Vec3 v;
  bool ok = true;
  for (int i = 0; i < 3; ++i)
    ok = ReadNumber(ctx, node.items[i], path + "[" + std::to_string(i) + "]", each, &v[i]) && ok;
  if (ok) *out = v;
  return ok;
}

int ReadChoice(ReadContext& ctx, const YNode& node, const std::string& path,
               const std::vector<std::string>& names) {
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
  if (node.kind != YNode::Kind::kScalar) {
    ctx.Error(node.pos, path, "expected one of " + list + ", got " + Describe(node));
    return -1;
  }
  for (size_t i = 0; i < names.size(); ++i)
    if (node.text == names[i]) return static_cast<int>(i);
  const std::string near = ClosestMatch(node.text, names);
  ctx.Error(node.pos, path,
            "must be one of " + list + "; got \"" + Abbreviate(node.text) + "\"" +
                (near.empty() ? "" : " (did you mean " + near + "?)"));
  return -1;
}

MapView::MapView(ReadContext* ctx, const YNode* node, std::string path)
    : ctx_(ctx), node_(nullptr), path_(std::move(path)) {
  if (!node || node->IsNull()) return;
  if (node->kind != YNode::Kind::kMap) {
    ctx_->Error(node->pos, path_, "expected a map of keys, got " + Got(*node));
    return;
  }
  node_ = node;
}

MapView::~MapView() {
  if (!node_) return;
  for (const YEntry& e : node_->entries)
    if (std::find(asked_.begin(), asked_.end(), e.key) == asked_.end())
      ctx_->NoteUnknown(e, path_, asked_);
}

const YNode* MapView::Find(std::string_view key) {
  asked_.emplace_back(key);
  const std::string path = KeyPath(key);
  ctx_->NoteKnown(NormalizeIndices(path));
  if (!node_) return nullptr;
  const YEntry* e = node_->Find(key);
  if (!e) return nullptr;
  ctx_->NoteGiven(path, &e->value);
  return &e->value;
}

MapView MapView::Section(std::string_view key) {
  const YNode* v = Find(key);
  return MapView(ctx_, v, KeyPath(key));
}

const YNode* MapView::Number(std::string_view key, double* out, Range range) {
  const YNode* v = Find(key);
  if (v) ReadNumber(*ctx_, *v, KeyPath(key), range, out);
  return v;
}

const YNode* MapView::Number(std::string_view key, std::optional<double>* out, Range range) {
  const YNode* v = Find(key);
  if (!v) return nullptr;
  double x = 0.0;
  if (v->IsNull()) {
    out->reset();
  } else if (ReadNumber(*ctx_, *v, KeyPath(key), range, &x)) {
    *out = x;
  }
  return v;
}

const YNode* MapView::Integer(std::string_view key, int* out, int lo, int hi) {
  const YNode* v = Find(key);
  long long x = 0;
  if (v && ReadInteger(*ctx_, *v, KeyPath(key), lo, hi, &x)) *out = static_cast<int>(x);
  return v;
}

const YNode* MapView::Unsigned(std::string_view key, std::uint64_t* out) {
  const YNode* v = Find(key);
  if (v) ReadUnsigned(*ctx_, *v, KeyPath(key), out);
  return v;
}

const YNode* MapView::Bool(std::string_view key, bool* out) {
  const YNode* v = Find(key);
  if (v) ReadBool(*ctx_, *v, KeyPath(key), out);
  return v;
}

const YNode* MapView::String(std::string_view key, std::string* out) {
  const YNode* v = Find(key);
  if (v) ReadString(*ctx_, *v, KeyPath(key), out);
  return v;
}

const YNode* MapView::Vector3(std::string_view key, Vec3* out, Range each) {
  const YNode* v = Find(key);
  if (v) ReadVec3(*ctx_, *v, KeyPath(key), each, out);
  return v;
}

const YNode* MapView::Vector3(std::string_view key, std::optional<Vec3>* out, Range each) {
  const YNode* v = Find(key);
  if (!v) return nullptr;
  Vec3 x;
  if (v->IsNull()) {
    out->reset();
  } else if (ReadVec3(*ctx_, *v, KeyPath(key), each, &x)) {
    *out = x;
  }
  return v;
}

}  // namespace heavesim::scenario_detail
