// Number and string formatting shared by the results files and the resolved config: shortest
// round-trip decimal for doubles (std::to_chars), so a value read back is bit-identical and the
// text does not depend on the locale or the platform's printf.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace evovox {

// Shortest text that reads back to exactly `v` ("0.5", "1e+07", "nan", "inf", "-inf").
std::string format_double(double v);
// A TOML float: format_double with ".0" added to an integral value ("10.0", "1e+07", "nan").
std::string toml_double(double v);
// A TOML basic string, quoted and escaped.
std::string toml_string(const std::string& s);
// A CSV field (RFC 4180): quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s);
// A CSV number: format_double, or "" for NaN (no value).
std::string csv_double(double v);

// One CSV line built field by field (appends only: no temporaries of "literal" + string).
class CsvRow {
 public:
  CsvRow& add(const std::string& text) {
    if (fields_++) line_ += ',';
    line_ += text;
    return *this;
  }
  CsvRow& add(const char* text) { return add(std::string(text)); }
  CsvRow& add(long long v) { return add(std::to_string(v)); }
  CsvRow& add(int v) { return add(std::to_string(v)); }
  CsvRow& add(std::uint64_t v) { return add(std::to_string(v)); }
  // Column names: prefix + name for every name.
  CsvRow& add_each(const std::string& prefix, const std::vector<std::string>& names, const std::string& suffix = "") {
    for (const std::string& n : names) {
      std::string column = prefix;
      column += n;
      column += suffix;
      add(column);
    }
    return *this;
  }
  std::string line() const { return line_ + '\n'; }

 private:
  std::string line_;
  int fields_ = 0;
};

// Names for a message: "a", "a or b", "a, b or c".
std::string join_or(const std::vector<std::string>& names);

// 16 lower-case hex digits, and back (throws std::invalid_argument).
std::string hex64(std::uint64_t v);
std::uint64_t parse_hex64(const std::string& s);

// FNV-1a 64 of bytes, continuing from `hash` (start with kFnvOffset).
inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffset);
inline std::uint64_t fnv1a(const std::string& s, std::uint64_t hash = kFnvOffset) {
  return fnv1a(s.data(), s.size(), hash);
}

}  // namespace evovox
