#include "io/base64.h"

#include <array>
#include <cstdint>

namespace evovox::io {
namespace {

constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr int kInvalid = -1;
constexpr int kPadding = -2;
constexpr int kSpace = -3;

constexpr std::array<int, 256> make_decode_table() {
  std::array<int, 256> table{};
  for (int& entry : table) entry = kInvalid;
  for (int i = 0; i < static_cast<int>(kAlphabet.size()); ++i) table[static_cast<unsigned char>(kAlphabet[i])] = i;
  table['='] = kPadding;
  for (unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[c] = kSpace;
  return table;
}

constexpr std::array<int, 256> kDecode = make_decode_table();

}  // namespace

std::string base64_encode(std::span<const unsigned char> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t group = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(group >> shift) & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t group = bytes[i] << 16;
    if (rest == 2) group |= bytes[i + 1] << 8;
    out += kAlphabet[(group >> 18) & 63];
    out += kAlphabet[(group >> 12) & 63];
    out += rest == 2 ? kAlphabet[(group >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::optional<std::vector<unsigned char>> base64_decode(std::string_view text) {
  std::vector<unsigned char> out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t group = 0;
  int sextets = 0;  // sextets collected in the current group of 4
  int padding = 0;  // '=' seen; only whitespace and more '=' may follow
  for (unsigned char c : text) {
    const int value = kDecode[c];
    if (value == kSpace) continue;
    if (value == kInvalid) return std::nullopt;
    if (value == kPadding) {
      ++padding;
      continue;
    }
    if (padding > 0) return std::nullopt;
    group = (group << 6) | static_cast<std::uint32_t>(value);
    if (++sextets == 4) {
      out.push_back(static_cast<unsigned char>(group >> 16));
      out.push_back(static_cast<unsigned char>(group >> 8));
      out.push_back(static_cast<unsigned char>(group));
      group = 0;
      sextets = 0;
    }
  }
  // A trailing partial group of 2 or 3 sextets carries 1 or 2 bytes; 1 sextet is impossible.
  if (sextets == 1) return std::nullopt;
  if (padding > 0 && (sextets == 0 || sextets + padding != 4)) return std::nullopt;
  if (sextets == 2) {
    out.push_back(static_cast<unsigned char>(group >> 4));
  } else if (sextets == 3) {
    out.push_back(static_cast<unsigned char>(group >> 10));
    out.push_back(static_cast<unsigned char>(group >> 2));
  }
  return out;
}

}  // namespace evovox::io
