// A number in a message: the shortest text that reads back as the same double (1.0000001, not
// the "1" of iostream's six digits or the "1.000000" of std::to_string; 1.8e308, not 309 digits).
#pragma once
#include <charconv>
#include <string>

namespace evovox::io {

inline std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace evovox::io
