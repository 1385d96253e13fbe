#include "scenario/yaml_tree.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

namespace heavesim::scenario_detail {
namespace {

// aliases copy their anchor's subtree; these bound "billion laughs" documents in nodes
// and in the bytes of their scalars and keys (a long string behind few aliases has few
// nodes). A scenario file is at most 1 MiB (file_text.cc), so 8 MiB is eight times the
// text of the largest file; with the node bound it holds the tree under ~60 MB.
constexpr long kMaxNodes = 200000;
constexpr long kMaxTextBytes = 8L << 20;

// thrown at the node or alias that takes the document over a bound
struct TooLarge {
  YAML::Mark mark;
  std::string what;
};

// yaml-cpp reads binary input as odd scalars or worse, so text is checked up front:
// the first byte that is not UTF-8, or a control character YAML forbids, is reported
// with its line and column (counted in characters).
bool CheckText(const std::string& text, const std::shared_ptr<const Source>& source,
               const ParseOrigin& origin, std::vector<Diagnostic>* errors) {
  int line = 1, column = 1;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= n;
    for (int k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xC0) == 0x80;
    // overlong forms and surrogates are not UTF-8 either
    if (ok && len == 2) ok = c >= 0xC2;
    if (ok && len == 3) ok = !(c == 0xE0 && s[i + 1] < 0xA0) && !(c == 0xED && s[i + 1] >= 0xA0);
    if (ok && len == 4) ok = c <= 0xF4 && !(c == 0xF0 && s[i + 1] < 0x90) && !(c == 0xF4 && s[i + 1] >= 0x90);
    const bool control = len == 1 && (c < 0x20 || c == 0x7F) && c != '\t' && c != '\n' && c != '\r';
    if (!ok || control) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      Pos pos{source, line + origin.line_offset, column + (line == 1 ? origin.column_offset : 0)};
      errors->push_back(MakeDiagnostic(
          pos, origin.key,
          std::string(control ? "not a text file: control byte " : "not UTF-8 text: byte ") + hex));
      return false;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
  return true;
}

// yaml-cpp reports a tab in the indentation as "illegal map value" or the like; name it
std::string TabHint(const std::string& text, int line0) {
  if (line0 < 0) return "";
  size_t start = 0;
  for (int i = 0; i < line0 && start != std::string::npos; ++i) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos) return "";
  const size_t content = text.find_first_not_of(" \t", start);
  const size_t end = content == std::string::npos ? text.size() : content;
  if (text.find('\t', start) >= end) return "";
  return " (line " + std::to_string(line0 + 1) + " is indented with a tab; YAML indents with spaces)";
}

class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(std::shared_ptr<const Source> source, const ParseOrigin& origin,
              std::string_view text)
      : source_(std::move(source)), origin_(origin), text_(text) {
    // yaml-cpp counts its positions after a byte order mark
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }

  std::optional<YNode> root;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    YNode n;
    n.pos = ToPos(mark);
    Complete(std::move(n), anchor, Size{1, 0}, mark);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw YAML::ParserException(mark, "unknown alias");
    // checked before the copy: the copy is what would exhaust memory
    CheckBounds(it->second.size, mark);
    Complete(it->second.node, 0, it->second.size, mark);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    YNode n;
    n.kind = YNode::Kind::kScalar;
    n.pos = ToPos(mark);
    n.text = value;
    // "?" is a plain scalar; "!" a quoted or block one; explicit tags resolve in full
    n.is_string = tag == "!" || tag == "tag:yaml.org,2002:str";
    if (tag == "!") CheckClosed(mark);
    const Size size{1, static_cast<long>(value.size())};
    Complete(std::move(n), anchor, size, mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(YNode::Kind::kList, mark, anchor);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(YNode::Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override { Close(); }

 private:
  // what a subtree adds to the document: its nodes and the bytes of its scalars and keys
  struct Size {
    long nodes = 0;
    long text_bytes = 0;
  };
  struct Anchored {
    YNode node;
    Size size;
  };

  struct Frame {
    YNode node;
    YAML::Mark mark;
    YAML::anchor_t anchor = 0;
    Size size{1, 0};
    bool have_key = false;
    std::string key;
    Pos key_pos;
  };

  // yaml-cpp ends a quoted scalar that is never closed at the end of the text without a
  // word, so one stray quote would swallow the rest of the file into a string (found
  // with tests/bad_scenarios/syntax_unclosed_quote.yaml); scan for its closing quote
  void CheckClosed(const YAML::Mark& mark) const {
    if (mark.pos < 0 || static_cast<size_t>(mark.pos) >= text_.size()) return;
    const size_t open = static_cast<size_t>(mark.pos);
    const char quote = text_[open];
    if (quote != '"' && quote != '\'') return;  // a block scalar
    for (size_t i = open + 1; i < text_.size(); ++i) {
      if (quote == '"' && text_[i] == '\\') {
        ++i;  // an escape: \" does not close
      } else if (text_[i] == quote) {
        if (quote == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' is a quote inside single quotes
          continue;
        }
        return;
      }
    }
    throw YAML::ParserException(mark, std::string("the string opened by ") + quote +
                                          " here is never closed (it runs to the end)");
  }

  Pos ToPos(const YAML::Mark& m) const {
    return Pos{source_, m.line + 1 + origin_.line_offset,
               m.column + 1 + (m.line == 0 ? origin_.column_offset : 0)};
  }

  void Open(YNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    CheckBounds(Size{1, 0}, mark);
    total_.nodes += 1;
    Frame f;
    f.node.kind = kind;
    f.node.pos = ToPos(mark);
    f.mark = mark;
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void Close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    // the frame's own node was counted when it opened
    Complete(std::move(f.node), f.anchor, Size{0, 0}, f.mark, f.size);
  }

  void CheckBounds(const Size& more, const YAML::Mark& mark) const {
    if (total_.nodes + more.nodes > kMaxNodes)
      throw TooLarge{mark, "document expands to more than " + std::to_string(kMaxNodes) +
                               " nodes (aliases)"};
    if (total_.text_bytes + more.text_bytes > kMaxTextBytes)
      throw TooLarge{mark, "document expands to more than " + std::to_string(kMaxTextBytes) +
                               " bytes of text (aliases)"};
  }

  // `added` is new to the document (an alias's copy, a scalar, an opened collection's own
  // node); `subtree` is the whole of a closed collection, counted already, for its anchor
  void Complete(YNode n, YAML::anchor_t anchor, const Size& added, const YAML::Mark& mark,
                std::optional<Size> subtree = std::nullopt) {
    CheckBounds(added, mark);
    total_.nodes += added.nodes;
    total_.text_bytes += added.text_bytes;
    const Size size = subtree.value_or(added);
    if (anchor != 0) anchors_[anchor] = Anchored{n, size};
    if (stack_.empty()) {
      root = std::move(n);
      return;
    }
    Frame& top = stack_.back();
    top.size.nodes += size.nodes;
    top.size.text_bytes += size.text_bytes;
    if (top.node.kind == YNode::Kind::kList) {
      top.node.items.push_back(std::move(n));
    } else if (!top.have_key) {
      // keys are names; a list or map used as a key shows up as an unknown key
      if (n.kind == YNode::Kind::kScalar) {
        // a scalar key's bytes came with its scalar event; the key keeps a copy
        top.key = n.text;
      } else {
        top.key = "<";
        top.key += Describe(n);
        top.key += ">";
      }
      top.key_pos = n.pos;
      top.have_key = true;
    } else {
      // yaml-cpp marks an empty value at the next token, often the next key's line
      if (n.IsNull() && n.pos.line > top.key_pos.line && n.pos.column <= top.key_pos.column)
        n.pos = top.key_pos;
      top.node.entries.push_back(YEntry{std::move(top.key), top.key_pos, std::move(n)});
      top.have_key = false;
    }
  }

  std::shared_ptr<const Source> source_;
  ParseOrigin origin_;
  std::string_view text_;  // what the parser reads, for CheckClosed
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Anchored> anchors_;
  Size total_;
};

// keeps the first of duplicate keys (as yaml-cpp would) but reports every later one
void RemoveDuplicates(YNode* node, const std::string& path, std::vector<Diagnostic>* errors) {
  if (node->kind == YNode::Kind::kList) {
    for (size_t i = 0; i < node->items.size(); ++i)
      RemoveDuplicates(&node->items[i], path + "[" + std::to_string(i) + "]", errors);
    return;
  }
  if (node->kind != YNode::Kind::kMap) return;
  std::vector<YEntry> unique;
  for (YEntry& e : node->entries) {
    auto first = std::find_if(unique.begin(), unique.end(),
                              [&](const YEntry& u) { return u.key == e.key; });
    if (first != unique.end()) {
      errors->push_back(MakeDiagnostic(e.key_pos, JoinKey(path, e.key),
                                       "duplicate key (first given at " +
                                           std::to_string(first->key_pos.line) + ":" +
                                           std::to_string(first->key_pos.column) + ")"));
      continue;
    }
    unique.push_back(std::move(e));
  }
  node->entries = std::move(unique);
  for (YEntry& e : node->entries) RemoveDuplicates(&e.value, JoinKey(path, e.key), errors);
}

void Emit(YAML::Emitter& out, const YNode& n) {
  switch (n.kind) {
    case YNode::Kind::kNull:
      out << YAML::Null;
      break;
    case YNode::Kind::kScalar:
      if (n.is_string) out << YAML::DoubleQuoted;
      out << n.text;
      break;
    case YNode::Kind::kList: {
      // vectors such as [x, y, z] read best on one line
      const bool flat = std::all_of(n.items.begin(), n.items.end(), [](const YNode& i) {
        return i.kind == YNode::Kind::kScalar || i.IsNull();
      });
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const YNode& item : n.items) Emit(out, item);
      out << YAML::EndSeq;
      break;
    }
    case YNode::Kind::kMap: {
      std::vector<const YEntry*> sorted;
      for (const YEntry& e : n.entries) sorted.push_back(&e);
      std::sort(sorted.begin(), sorted.end(),
                [](const YEntry* a, const YEntry* b) { return a->key < b->key; });
      out << YAML::BeginMap;
      for (const YEntry* e : sorted) {
        out << YAML::Key << e->key << YAML::Value;
        Emit(out, e->value);
      }
      out << YAML::EndMap;
      break;
    }
  }
}

}  // namespace

const YEntry* YNode::Find(std::string_view key) const {
  for (const YEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

YEntry* YNode::Find(std::string_view key) {
  for (YEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

void YNode::Erase(std::string_view key) {
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                               [&](const YEntry& e) { return e.key == key; }),
                entries.end());
}

bool ParseYaml(const std::string& text, const std::shared_ptr<const Source>& source,
               const ParseOrigin& origin, YNode* out, std::vector<Diagnostic>* errors) {
  if (!CheckText(text, source, origin, errors)) return false;
  auto syntax_error = [&](const YAML::Mark& m, const std::string& what) {
    Pos pos{source, std::max(m.line, 0) + 1 + origin.line_offset,
            std::max(m.column, 0) + 1 + (m.line <= 0 ? origin.column_offset : 0)};
    errors->push_back(MakeDiagnostic(pos, origin.key,
                                     "YAML syntax error: " + what + TabHint(text, m.line)));
  };
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    TreeBuilder builder(source, origin, text);
    if (!parser.HandleNextDocument(builder) || !builder.root) {
      *out = YNode{};
      out->pos = Pos{source, 1 + origin.line_offset, 1 + origin.column_offset};
      return true;
    }
    // a second document would be dropped silently; say so instead
    TreeBuilder rest(source, origin, text);
    if (parser.HandleNextDocument(rest)) {
      Pos where = rest.root ? rest.root->pos : builder.root->pos;
      errors->push_back(MakeDiagnostic(where, origin.key,
                                       "a scenario is one YAML document; found a second"));
    }
    *out = std::move(*builder.root);
  } catch (const YAML::ParserException& e) {
    syntax_error(e.mark, e.msg);
    return false;
  } catch (const TooLarge& e) {
    syntax_error(e.mark, e.what);
    return false;
  }
  RemoveDuplicates(out, origin.key, errors);
  return true;
}

void MergeInto(YNode* base, const YNode& over) {
  if (base->kind != YNode::Kind::kMap || over.kind != YNode::Kind::kMap) {
    *base = over;
    return;
  }
  for (const YEntry& e : over.entries) {
    if (YEntry* mine = base->Find(e.key)) {
      // unknown or bad keys are then reported where they were last given
      mine->key_pos = e.key_pos;
      MergeInto(&mine->value, e.value);
    } else {
      base->entries.push_back(e);
    }
  }
}

std::string EmitSorted(const YNode& root) {
  YAML::Emitter out;
  Emit(out, root);
  return std::string(out.c_str()) + "\n";
}

std::string Describe(const YNode& node) {
  switch (node.kind) {
    case YNode::Kind::kNull: return "null";
    case YNode::Kind::kList: return "a list";
    case YNode::Kind::kMap: return "a map";
    case YNode::Kind::kScalar: break;
  }
  return node.is_string ? "\"" + Abbreviate(node.text) + "\"" : Abbreviate(node.text);
}

std::string Abbreviate(std::string_view text) {
  constexpr size_t kKeep = 40, kMax = 60;
  if (text.size() <= kMax) return std::string(text);
  size_t cut = kKeep;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " characters)";
}

Diagnostic MakeDiagnostic(const Pos& pos, std::string key, std::string message) {
  Diagnostic d;
  d.file = pos.source ? pos.source->name : std::string();
  d.line = pos.line;
  d.column = pos.column;
  d.key = std::move(key);
  d.message = std::move(message);
  return d;
}

std::string JoinKey(const std::string& path, std::string_view key) {
  if (path.empty()) return std::string(key);
  return path + "." + std::string(key);
}

}  // namespace heavesim::scenario_detail
