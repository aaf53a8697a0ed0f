#include "base/toml_read.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "base/nesting.h"

namespace evovox {
namespace {

bool bare_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

// The index of the last quote of the string that starts at `i` (a line's end for an unclosed
// single-line one); counts the lines it spans.
std::size_t string_end(std::string_view t, std::size_t i, int& line) {
  const char q = t[i];
  const bool multi = t.compare(i, 3, std::string(3, q)) == 0;
  for (std::size_t j = i + (multi ? 3 : 1); j < t.size(); ++j) {
    if (t[j] == '\n' && !multi) return j - 1;
    if (t[j] == '\n') ++line;
    if (q == '"' && t[j] == '\\') ++j;
    else if (!multi && t[j] == q) return j;
    else if (multi && t.compare(j, 3, std::string(3, q)) == 0) {
      while (j + 3 < t.size() && t[j + 3] == q) ++j;  // """"" ends with quotes inside the string
      return j + 2;
    }
  }
  return t.size();
}

// Before parsing: brackets open plus the parts of the dotted key being read, outside strings and
// comments, never past kMaxNesting. This bounds the parser's recursion (a header, then a key in
// each of at most 64 inline tables: under 64 x 64 levels); the exact depth is checked after.
void scan_nesting(std::string_view t, const std::string& source) {
  int open = 0, parts = 0, line = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '#') {
      i = std::min(t.find('\n', i), t.size()) - 1;
    } else if (c == '"' || c == '\'') {
      i = string_end(t, i, line);  // a quoted key part, or a value
    } else if (c == '.') {
      ++parts;
    } else if (c == '[' || c == '{' || c == ']' || c == '}') {
      open = std::max(0, open + (c == '[' || c == '{' ? 1 : -1));
      parts = 0;
    } else if (!bare_key_char(c) && c != ' ' && c != '\t') {
      parts = 0;
    }
    if (c == '\n') ++line;
    if (open + parts > kMaxNesting) fail_nesting(source, "line " + std::to_string(line));
  }
}

// After parsing: the depth of every table and array, the root's 1, without recursion.
void check_depth(const toml::table& root, const std::string& source) {
  std::vector<std::pair<const toml::node*, int>> todo{{&root, 1}};
  while (!todo.empty()) {
    const auto [node, depth] = todo.back();
    todo.pop_back();
    if (depth > kMaxNesting) fail_nesting(source, "line " + std::to_string(node->source().begin.line));
    const auto add = [&todo, depth](const toml::node& n) {
      if (n.is_table() || n.is_array()) todo.emplace_back(&n, depth + 1);
    };
    if (const toml::table* t = node->as_table())
      for (const auto& [key, value] : *t) add(value);
    if (const toml::array* a = node->as_array())
      for (const toml::node& value : *a) add(value);
  }
}

}  // namespace

toml::table parse_toml(std::string_view text, const std::string& source) {
  scan_nesting(text, source);
  toml::table table = toml::parse(text, std::string_view(source));
  check_depth(table, source);
  return table;
}

}  // namespace evovox
