#include "rcvsim/editor/toml_text.h"

#include <toml++/toml.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rcvsim {

namespace {

// one step of a path: a key, and an index when it names an array of tables' entry
struct PathStep {
  std::string key;
  std::optional<size_t> index;
};

Result<std::vector<PathStep>> parsePath(std::string_view path) {
  std::vector<PathStep> steps;
  size_t at = 0;
  while (at <= path.size()) {
    const size_t dot = std::min(path.find('.', at), path.size());
    std::string_view part = path.substr(at, dot - at);
    PathStep step;
    if (const size_t open = part.find('['); open != std::string_view::npos) {
      size_t index = 0;
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (part.back() != ']' || ec != std::errc{} || end != digits.data() + digits.size())
        return Error{"", 0, 0, std::string(path), "a bad index in the path"};
      step.index = index;
      part = part.substr(0, open);
    }
    if (part.empty()) return Error{"", 0, 0, std::string(path), "an empty key in the path"};
    step.key = part;
    steps.push_back(std::move(step));
    at = dot + 1;
  }
  return steps;
}

// byte offsets of source positions (toml++ counts columns in code points, from 1)
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) : text_(text) {
    starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  int lines() const { return int(starts_.size()); }
  size_t lineStart(int line) const {
    return line < 1 ? 0 : line > lines() ? text_.size() : starts_[size_t(line - 1)];
  }
  // the start of the line after `line` (the text's end after the last)
  size_t lineEnd(int line) const { return lineStart(line + 1); }
  size_t offset(const toml::source_position& p) const {
    size_t at = lineStart(int(p.line));
    for (uint32_t column = 1; column < p.column && at < text_.size() && text_[at] != '\n';) {
      ++at;
      if ((static_cast<unsigned char>(text_[at]) & 0xC0) != 0x80) ++column;
    }
    return at;
  }
  std::string_view line(int line) const {
    const size_t start = lineStart(line);
    return std::string_view(text_).substr(start, lineEnd(line) - start);
  }

 private:
  const std::string& text_;
  std::vector<size_t> starts_;
};

bool blankLine(std::string_view line) {
  return line.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

bool commentLine(std::string_view line) {
  const size_t first = line.find_first_not_of(" \t");
  return first != std::string_view::npos && line[first] == '#';
}

Result<toml::table> parseText(const std::string& text) {
  try {
    return toml::parse(std::string_view(text), std::string_view("edited scenario"));
  } catch (const toml::parse_error& e) {
    return Error{"", int(e.source().begin.line), int(e.source().begin.column), "",
                 std::string(e.description())};
  }
}

std::string bareOrQuoted(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return bare ? key : tomlString(key);
}

// the node a step names in `table`, or null
const toml::node* stepInto(const toml::table& table, const PathStep& step) {
  const toml::node* node = table.get(step.key);
  if (!node || !step.index) return node;
  const toml::array* array = node->as_array();
  return array && *step.index < array->size() ? array->get(*step.index) : nullptr;
}

// a text edit: replace [begin, end) with `with`
std::string spliced(const std::string& text, size_t begin, size_t end, std::string_view with) {
  std::string out = text.substr(0, begin);
  out += with;
  out += text.substr(end);
  return out;
}

std::string valueSpan(const std::string& text, const LineIndex& lines, const toml::node& node) {
  const size_t begin = lines.offset(node.source().begin);
  return text.substr(begin, lines.offset(node.source().end) - begin);
}

// an inline table written again: its keys as they were, with `key` set to `literal` (or left
// out when `literal` is none)
std::string rewrittenInline(const std::string& text, const LineIndex& lines,
                            const toml::table& table, const std::string& key,
                            const std::optional<std::string_view>& literal) {
  // toml++ keeps a table's keys sorted; the text keeps them in the order they were written
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [k, node] : table) entries.push_back({std::string(k.str()), &node});
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const toml::source_position pa = a.second->source().begin, pb = b.second->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  std::vector<std::string> parts;
  bool written = false;
  for (const auto& [name, node] : entries) {
    if (name == key) {
      if (literal) parts.push_back(bareOrQuoted(name) + " = " + std::string(*literal));
      written = true;
    } else {
      parts.push_back(bareOrQuoted(name) + " = " + valueSpan(text, lines, *node));
    }
  }
  if (!written && literal) parts.push_back(bareOrQuoted(key) + " = " + std::string(*literal));
  if (parts.empty()) return "{}";
  std::string out = "{ ";
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out + " }";
}

bool headerTable(const toml::node& node) {
  const toml::table* table = node.as_table();
  return table && !table->is_inline();
}

bool headerArray(const toml::node& node) {
  const toml::array* array = node.as_array();
  return array && !array->empty() && headerTable(*array->get(0));
}

// the last line of a table's own keys (those written under its header); 0 when it has none
int lastKeyLine(const toml::table& table) {
  int last = 0;
  for (const auto& [k, node] : table)
    if (!headerTable(node) && !headerArray(node))
      last = std::max(last, int(node.source().end.line));
  return last;
}

// the first [header] line among the root's tables and arrays of tables; 0 when none
int firstHeaderLine(const toml::table& root) {
  int first = std::numeric_limits<int>::max();
  for (const auto& [k, node] : root) {
    if (headerTable(node)) first = std::min(first, int(node.source().begin.line));
    if (headerArray(node))
      for (const toml::node& entry : *node.as_array())
        first = std::min(first, int(entry.source().begin.line));
  }
  return first == std::numeric_limits<int>::max() ? 0 : first;
}

std::string insertedLine(const std::string& text, const LineIndex& lines, int after_line,
                         const std::string& line) {
  const size_t at = lines.lineEnd(after_line);
  const bool needs_newline = at > 0 && text[at - 1] != '\n';
  return spliced(text, at, at, (needs_newline ? "\n" : "") + line + "\n");
}

// `block` at the end of the text, a blank line before it
std::string withBlockAtEnd(const std::string& text, const std::string& block) {
  const bool needs_newline = !text.empty() && text.back() != '\n';
  return text + (needs_newline ? "\n\n" : "\n") + block;
}

// a key added to a table that has none of that name
std::string withKey(const std::string& text, const LineIndex& lines, const toml::table& table,
                    bool root, const std::string& key, std::string_view literal) {
  if (table.is_inline()) {
    const size_t begin = lines.offset(table.source().begin);
    const size_t end = lines.offset(table.source().end);
    return spliced(text, begin, end, rewrittenInline(text, lines, table, key, literal));
  }
  const std::string line = bareOrQuoted(key) + " = " + std::string(literal);
  if (const int last = lastKeyLine(table); last > 0) return insertedLine(text, lines, last, line);
  if (!root) return insertedLine(text, lines, int(table.source().begin.line), line);
  // a root key goes before the first header, after the comments that open the file
  const int header = firstHeaderLine(table);
  if (header == 0) return insertedLine(text, lines, lines.lines(), line);
  const size_t at = lines.lineStart(header);
  return spliced(text, at, at, line + "\n\n");
}

void collectBeginLines(const toml::node& node, bool inside, std::vector<std::pair<int, bool>>& out,
                       const toml::node* subtree) {
  const bool in = inside || &node == subtree;
  if (node.source().begin.line > 0) out.push_back({int(node.source().begin.line), in});
  if (const toml::table* table = node.as_table())
    for (const auto& [k, child] : *table) collectBeginLines(child, in, out, subtree);
  if (const toml::array* array = node.as_array())
    for (const toml::node& child : *array) collectBeginLines(child, in, out, subtree);
}

// the lines [first, last] a header table's section takes: its header (with the comment lines
// right above it) to before the next thing outside it (leaving the comments right above that)
std::pair<int, int> sectionLines(const toml::table& root, const toml::node& section,
                                 const LineIndex& lines) {
  const int header = int(section.source().begin.line);
  std::vector<std::pair<int, bool>> begins;
  collectBeginLines(root, false, begins, &section);
  int next = lines.lines() + 1;
  for (const auto& [line, inside] : begins)
    if (!inside && line > header) next = std::min(next, line);
  int last = next - 1;
  while (last > header && commentLine(lines.line(last)) && next <= lines.lines()) --last;
  int first = header;
  while (first > 1 && commentLine(lines.line(first - 1))) --first;
  return {first, last};
}

// the section's lines without the blank lines it ends with
int lastContentLine(const LineIndex& lines, std::pair<int, int> section) {
  int last = section.second;
  while (last > section.first && blankLine(lines.line(last))) --last;
  return last;
}

Result<std::string> removedSection(const std::string& text, const toml::table& root,
                                   const toml::node& section) {
  const LineIndex lines(text);
  const auto [first, last] = sectionLines(root, section, lines);
  return spliced(text, lines.lineStart(first), lines.lineEnd(last), "");
}

struct Located {
  const toml::table* parent = nullptr;  // the table holding the last existing step
  size_t depth = 0;                     // steps that exist
  const toml::node* node = nullptr;     // the node of the whole path, when it exists
};

Result<Located> locate(const toml::table& root, const std::vector<PathStep>& steps,
                       std::string_view path) {
  Located at;
  at.parent = &root;
  for (size_t i = 0; i < steps.size(); ++i) {
    const toml::node* node = stepInto(*at.parent, steps[i]);
    if (!node) {
      if (steps[i].index && at.parent->get(steps[i].key))
        return Error{"", 0, 0, std::string(path), "no entry " + std::to_string(*steps[i].index)};
      return at;
    }
    at.depth = i + 1;
    if (i + 1 == steps.size()) {
      at.node = node;
      return at;
    }
    if (!node->is_table())
      return Error{"", 0, 0, std::string(path), steps[i].key + " is not a table"};
    at.parent = node->as_table();
  }
  return at;
}

}  // namespace

std::optional<std::string> tomlValueText(const std::string& text, std::string_view path) {
  Result<toml::table> root = parseText(text);
  Result<std::vector<PathStep>> steps = parsePath(path);
  if (!root || !steps) return std::nullopt;
  Result<Located> at = locate(root.value(), steps.value(), path);
  if (!at || !at->node) return std::nullopt;
  return valueSpan(text, LineIndex(text), *at->node);
}

size_t tomlEntryCount(const std::string& text, std::string_view array) {
  Result<toml::table> root = parseText(text);
  if (!root) return 0;
  const toml::array* entries = root->get_as<toml::array>(array);
  return entries ? entries->size() : 0;
}

Result<std::string> setTomlValue(const std::string& text, std::string_view path,
                                 std::string_view literal) {
  Result<toml::table> parsed = parseText(text);
  if (!parsed) return parsed.errors();
  Result<std::vector<PathStep>> made = parsePath(path);
  if (!made) return made.errors();
  const std::vector<PathStep>& steps = made.value();
  Result<Located> found = locate(parsed.value(), steps, path);
  if (!found) return found.errors();
  const LineIndex lines(text);
  if (found->node) {
    if (headerTable(*found->node) || headerArray(*found->node))
      return Error{"", 0, 0, std::string(path), "is a table: set its keys"};
    const size_t begin = lines.offset(found->node->source().begin);
    return spliced(text, begin, lines.offset(found->node->source().end), literal);
  }
  // the missing steps after the first become inline tables around the value
  const size_t first_missing = found->depth;
  for (size_t i = first_missing; i < steps.size(); ++i)
    if (steps[i].index)
      return Error{"", 0, 0, std::string(path), "no entry " + std::to_string(*steps[i].index)};
  // the value under steps[from], with the steps after it as inline tables around it
  auto wrapped = [&](size_t from) {
    std::string value(literal);
    for (size_t i = steps.size() - 1; i > from; --i)
      value = "{ " + bareOrQuoted(steps[i].key) + " = " + value + " }";
    return value;
  };
  const bool root = found->parent == &parsed.value();
  if (root && first_missing + 1 < steps.size()) {
    // a new top-level table: a [header] at the end, as a person would write it
    return withBlockAtEnd(text, "[" + bareOrQuoted(steps[first_missing].key) + "]\n" +
                                    bareOrQuoted(steps[first_missing + 1].key) + " = " +
                                    wrapped(first_missing + 1) + "\n");
  }
  return withKey(text, lines, *found->parent, root, steps[first_missing].key,
                 wrapped(first_missing));
}

Result<std::string> removeTomlKey(const std::string& text, std::string_view path) {
  Result<toml::table> parsed = parseText(text);
  if (!parsed) return parsed.errors();
  Result<std::vector<PathStep>> steps = parsePath(path);
  if (!steps) return steps.errors();
  Result<Located> found = locate(parsed.value(), steps.value(), path);
  if (!found) return found.errors();
  if (!found->node) return text;
  if (headerTable(*found->node)) return removedSection(text, parsed.value(), *found->node);
  if (headerArray(*found->node))
    return Error{"", 0, 0, std::string(path), "is an array of tables: remove its entries"};
  const LineIndex lines(text);
  const toml::table& parent = *found->parent;
  if (parent.is_inline()) {
    const size_t begin = lines.offset(parent.source().begin);
    return spliced(text, begin, lines.offset(parent.source().end),
                   rewrittenInline(text, lines, parent, steps->back().key, std::nullopt));
  }
  return spliced(text, lines.lineStart(int(found->node->source().begin.line)),
                 lines.lineEnd(int(found->node->source().end.line)), "");
}

Result<std::string> appendTomlEntry(const std::string& text, std::string_view array,
                                    const std::vector<TomlKeyValue>& keys) {
  Result<toml::table> parsed = parseText(text);
  if (!parsed) return parsed.errors();
  std::string block = "[[" + std::string(array) + "]]\n";
  for (const auto& [key, value] : keys) block += bareOrQuoted(key) + " = " + value + "\n";
  const toml::node* existing = parsed->get(array);
  if (!existing) return withBlockAtEnd(text, block);
  if (!headerArray(*existing))
    return Error{"", int(existing->source().begin.line), int(existing->source().begin.column),
                 std::string(array),
                 "is not written as [[" + std::string(array) +
                     "]] tables; the editor adds entries only to those"};
  const toml::array& entries = *existing->as_array();
  const LineIndex lines(text);
  const int last =
      lastContentLine(lines, sectionLines(parsed.value(), *entries.get(entries.size() - 1), lines));
  return insertedLine(text, lines, last, "\n" + block.substr(0, block.size() - 1));
}

Result<std::string> removeTomlEntry(const std::string& text, std::string_view array, size_t index) {
  Result<toml::table> parsed = parseText(text);
  if (!parsed) return parsed.errors();
  const toml::array* entries = parsed->get_as<toml::array>(array);
  if (!entries || index >= entries->size())
    return Error{"", 0, 0, std::string(array), "no entry " + std::to_string(index)};
  if (!headerTable(*entries->get(index)))
    return Error{"", 0, 0, std::string(array),
                 "is not written as [[" + std::string(array) +
                     "]] tables; the editor removes entries only from those"};
  return removedSection(text, parsed.value(), *entries->get(index));
}

std::string tomlNumber(double value) {
  if (!std::isfinite(value)) return "0.0";
  char text[48];
  std::snprintf(text, sizeof text, "%.3f", std::abs(value) < 5e-4 ? 0.0 : value);
  std::string s = text;
  while (s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}

std::string tomlString(std::string_view value) {
  std::string out = "\"";
  for (const char c : value) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string tomlLiteral(std::string_view typed) {
  const std::string document = "v = " + std::string(typed) + "\n";
  try {
    const toml::table table = toml::parse(std::string_view(document));
    if (table.size() == 1) return std::string(typed);
  } catch (const toml::parse_error&) {
  }
  return tomlString(typed);
}

std::string tomlNumbers(const std::vector<double>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + tomlNumber(values[i]);
  return out + "]";
}

}  // namespace rcvsim
