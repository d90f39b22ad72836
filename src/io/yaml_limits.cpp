#include "src/io/yaml_limits.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "src/io/input_error.hpp"

namespace floatdyn {

namespace {

bool starts_with(const std::string& text, std::string_view prefix) {
  return text.size() >= prefix.size() && std::string_view(text).substr(0, prefix.size()) == prefix;
}

// 1-based line and column of a byte offset.
std::pair<int, int> line_and_column(const std::string& text, std::size_t offset) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, static_cast<int>(offset - line_start) + 1};
}

// What binary or non-UTF-8 data the text is, if it is recognisably not UTF-8 text.
std::optional<std::string> foreign_format(const std::string& text) {
  using namespace std::string_view_literals;
  if (starts_with(text, "\x89HDF\r\n\x1a\n"sv)) return "an HDF5 file (floatdyn's result files are HDF5)";
  if (starts_with(text, "\x00\x00\xfe\xff"sv) || starts_with(text, "\xff\xfe\x00\x00"sv))
    return "UTF-32 text (save the file as UTF-8)";
  if (starts_with(text, "\xfe\xff"sv) || starts_with(text, "\xff\xfe"sv)) return "UTF-16 text (save the file as UTF-8)";
  // ASCII in UTF-16 without a byte-order mark: every other byte is NUL.
  if (text.size() >= 2 && (text[0] == '\0') != (text[1] == '\0'))
    return "UTF-16 text without a byte-order mark (save the file as UTF-8)";
  return std::nullopt;
}

// Length of the UTF-8 sequence starting at text[i], or 0 if it is not a valid one (overlong forms,
// surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0u; };
  const auto continuation = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xbf) {
    return byte(k) >= lo && byte(k) <= hi;
  };
  const unsigned lead = byte(0);
  if (lead < 0x80) return 1;
  if (lead >= 0xc2 && lead <= 0xdf) return continuation(1) ? 2 : 0;
  if (lead == 0xe0) return continuation(1, 0xa0) && continuation(2) ? 3 : 0;
  if (lead == 0xed) return continuation(1, 0x80, 0x9f) && continuation(2) ? 3 : 0;
  if (lead >= 0xe1 && lead <= 0xef) return continuation(1) && continuation(2) ? 3 : 0;
  if (lead == 0xf0) return continuation(1, 0x90) && continuation(2) && continuation(3) ? 4 : 0;
  if (lead == 0xf4) return continuation(1, 0x80, 0x8f) && continuation(2) && continuation(3) ? 4 : 0;
  if (lead >= 0xf1 && lead <= 0xf3) return continuation(1) && continuation(2) && continuation(3) ? 4 : 0;
  return 0;
}

// The shape of a node with its aliases expanded: node count and height (a scalar 0, a collection one
// more than its highest item).
struct Shape {
  std::size_t nodes = 0;
  std::size_t height = 0;
};

// Follows the parser's events and refuses recursive aliases, deep nesting and too many nodes as soon
// as they appear, so that the cost is linear in the text whatever the aliases expand to.
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& source) : source_(source) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, "~"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Collection& c : open_)
      if (c.anchor == anchor)
        fail(mark, "the alias *" + c.anchor_name +
                       " refers to a node that contains it (a recursive alias); expected aliases of complete nodes");
    const auto found = anchored_.find(anchor);
    if (found == anchored_.end()) return;  // the parser reports an undefined alias
    add(mark, found->second);
    item_done(found->second.height == 0 ? "*" : "?");
  }

 private:
  struct Collection {
    YAML::anchor_t anchor;
    std::string anchor_name;
    bool is_map;
    std::size_t nodes_before;
    std::size_t highest_item = 0;
    bool at_key = true;      // a map: the next item is a key
    std::string key;         // a map: the key of the value being read
    std::size_t index = 0;   // a sequence: the index of the item being read
  };

  // The key path of the node being read, as InputNode writes it ("mooring.lines[2].type").
  std::string path() const {
    std::string out;
    for (const Collection& c : open_) {
      if (!c.is_map)
        out += "[" + std::to_string(c.index) + "]";
      else if (!c.at_key)
        out += (out.empty() ? "" : ".") + c.key;
    }
    return out;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    const std::string at = path();
    throw InputError(source_, mark.line + 1, mark.column + 1, at.empty() ? message : at + ": " + message);
  }

  // A node of the given expanded shape at the current place.
  void add(const YAML::Mark& mark, const Shape& shape) {
    nodes_ += shape.nodes;
    if (nodes_ > max_yaml_nodes)
      fail(mark, "expected at most " + std::to_string(max_yaml_nodes) +
                     " nodes with aliases expanded, got more (an alias bomb?)");
    if (open_.size() + shape.height > max_yaml_depth)
      fail(mark, "expected collections nested at most " + std::to_string(max_yaml_depth) +
                     " deep with aliases expanded, got deeper");
    if (!open_.empty()) open_.back().highest_item = std::max(open_.back().highest_item, shape.height);
  }

  // The enclosing collection moves past an item; text is the item if it was a map key.
  void item_done(const std::string& text) {
    if (open_.empty()) return;
    Collection& c = open_.back();
    if (!c.is_map) {
      ++c.index;
    } else {
      if (c.at_key) c.key = text;
      c.at_key = !c.at_key;
    }
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value) {
    add(mark, {1, 0});
    if (anchor != YAML::NullAnchor) anchored_[anchor] = {1, 0};
    anchor_name_.clear();
    item_done(value);
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    add(mark, {1, 1});
    open_.push_back({anchor, anchor_name_, is_map, nodes_ - 1, 0, true, "", 0});
    anchor_name_.clear();
  }

  void close() {
    const Collection done = open_.back();
    open_.pop_back();
    const Shape shape{nodes_ - done.nodes_before, done.highest_item + 1};
    if (done.anchor != YAML::NullAnchor) anchored_[done.anchor] = shape;
    if (!open_.empty()) open_.back().highest_item = std::max(open_.back().highest_item, shape.height);
    item_done("?");
  }

  const std::string& source_;
  std::vector<Collection> open_;
  std::map<YAML::anchor_t, Shape> anchored_;
  std::string anchor_name_;
  std::size_t nodes_ = 0;
};

}  // namespace

void check_yaml_text(const std::string& text, const std::string& source) {
  if (text.size() > max_yaml_bytes)
    throw InputError(source, "", "expected at most " + std::to_string(max_yaml_bytes) + " bytes of YAML, got " +
                                     std::to_string(text.size()));
  if (const auto format = foreign_format(text)) throw InputError(source, "", "expected YAML text, got " + *format);
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '\0') {
      const auto [line, column] = line_and_column(text, i);
      throw InputError(source, line, column, "expected YAML text, got a NUL byte (a binary file?)");
    }
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      const auto [line, column] = line_and_column(text, i);
      throw InputError(source, line, column,
                       "expected UTF-8 text, got a byte that is not UTF-8 (save the file as UTF-8)");
    }
    i += length;
  }
}

void check_yaml_structure(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  StructureCheck check(source);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const YAML::Exception&) {
    // A syntax error: reported by the parse that follows.
  }
}

}  // namespace floatdyn
