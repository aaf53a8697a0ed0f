// One bound on how deeply any input may nest (docs/reliability.md, "Input"), for every reader:
// JSON (io/json_text.h), TOML (base/toml_read.h), XML scenes and overlays (io/vxa_read.cpp) and
// Python's settings (python/settings.cpp). The parsers, destructors and walks of these trees
// recurse once per level, so a file of 100,000 levels would overflow the stack; the project's own
// files nest at most 5 levels.
#pragma once
#include <string>

namespace evovox {

inline constexpr int kMaxNesting = 64;

// Throws InputError "SOURCE: nested deeper than 64 levels (at WHERE)".
[[noreturn]] void fail_nesting(const std::string& source, const std::string& where);

}  // namespace evovox
