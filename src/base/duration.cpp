#include "base/duration.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace evovox {

namespace {

constexpr const char* kExpected = "expected a duration such as 2h30m, 90m, 600s or 45 (seconds)";

double unit_seconds(char unit) {
  switch (unit) {
    case 'h': return 3600.0;
    case 'm': return 60.0;
    case 's': return 1.0;
    default: return 0.0;
  }
}

}  // namespace

double parse_duration(const std::string& text) {
  if (text.empty()) throw std::invalid_argument(std::string(kExpected) + ", got an empty text");
  double total = 0.0;
  for (std::size_t i = 0; i < text.size();) {
    // strtod would take "inf", "nan", hex and exponents: a part is digits with at most one point.
    std::size_t end = i;
    while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
    const std::string number = text.substr(i, end - i);
    if (number.empty() || number == "." || number.find('.') != number.rfind('.')) {
      throw std::invalid_argument(std::string(kExpected) + ", got '" + text + "'");
    }
    const bool last = end == text.size();
    const double unit = last ? 1.0 : unit_seconds(text[end]);
    if (unit == 0.0) throw std::invalid_argument(std::string(kExpected) + ", got '" + text + "'");
    total += std::strtod(number.c_str(), nullptr) * unit;
    i = last ? end : end + 1;
  }
  return duration_seconds(total, text);
}

double duration_seconds(double seconds, const std::string& shown) {
  if (!std::isfinite(seconds) || seconds <= 0.0) {
    throw std::invalid_argument(std::string(kExpected) + " (more than 0 s), got '" + shown + "'");
  }
  return seconds;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[64];
  if (seconds > 0 && seconds < 0.5) {  // a limit such as 0.001s is not shown as "0s"
    std::snprintf(buf, sizeof buf, "%.2gs", seconds);
    return buf;
  }
  const long long t = std::llround(seconds);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t / 60) % 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", t);
  }
  return buf;
}

}  // namespace evovox
