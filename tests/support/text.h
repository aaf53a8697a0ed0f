// Text helpers the tests share.
#pragma once
#include <fstream>
#include <string>

namespace evovox::test {

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace evovox::test
