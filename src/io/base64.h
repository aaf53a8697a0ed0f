// Base64 (RFC 4648, standard alphabet, '=' padding), as VoxCAD uses for compressed VXA layers.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace evovox::io {

std::string base64_encode(std::span<const unsigned char> bytes);

// Whitespace anywhere is skipped; padding may be omitted. Returns nullopt on any other
// character outside the alphabet, on data after padding, or on an impossible length.
std::optional<std::vector<unsigned char>> base64_decode(std::string_view text);

}  // namespace evovox::io
