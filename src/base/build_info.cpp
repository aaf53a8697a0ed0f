#include "base/build_info.h"

#include <fstream>

namespace evovox {

std::string version_text() { return EVOVOX_VERSION; }

std::string build_text() {
  std::string text = "evovox " + version_text() + ", commit " + kBuildCommit;
#if defined(__clang__)
  text += ", clang " __clang_version__;
#elif defined(__GNUC__)
  text += ", GCC " __VERSION__;
#endif
  text += ", " EVOVOX_BUILD_TYPE;
#if defined(EVOVOX_PRECISION_FLOAT)
  text += ", link stage float";
#else
  text += ", link stage double";
#endif
  text += ", fp-contract " EVOVOX_FP_CONTRACT;
  return text;
}

std::string isa_text() {
  std::string text;
#if defined(__x86_64__)
  text = "x86-64";
#elif defined(__aarch64__)
  text = "aarch64";
#else
  text = "other";
#endif
  // The extensions that change which instructions the engine's loops compile to.
  const char* const present[] = {
#if defined(__SSE4_2__)
    " sse4.2",
#endif
#if defined(__AVX2__)
    " avx2",
#endif
#if defined(__FMA__)
    " fma",
#endif
#if defined(__AVX512F__)
    " avx512f",
#endif
#if defined(__ARM_NEON)
    " neon",
#endif
    ""
  };
  for (const char* p : present) text += p;
  return text;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const std::size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

}  // namespace evovox
