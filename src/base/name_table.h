// An enum's names, spelled once in enum order: to text, back from text (with an InputError that
// names the source, the name and the known names), and the list for option checks and docs.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "base/text.h"

namespace evovox {

template <typename Enum, std::size_t N>
struct NameTable {
  const char* what;  // "environment", "condition": the word in messages
  std::array<const char*, N> names;

  const char* name(Enum e) const { return names.at(static_cast<std::size_t>(e)); }
  std::vector<std::string> list() const { return {names.begin(), names.end()}; }
  Enum parse(std::string_view text, const std::string& source) const {
    for (std::size_t i = 0; i < N; ++i)
      if (text == names[i]) return static_cast<Enum>(i);
    throw InputError(source + ": unknown " + what + " '" + std::string(text) + "' (expected " + join_or(list()) + ")");
  }
};

}  // namespace evovox
