// What built this program and what it runs on, for the records a results folder keeps of each
// segment of a run (docs/evolve.md, "Segments"): results are identical per build and CPU, not
// across them, so a run continued elsewhere says where each part was computed.
#pragma once
#include <string>

namespace evovox {

// The source tree's git commit ("abc123def456", "-dirty" with uncommitted changes, "unknown"),
// written at build time (cmake/build_commit.cmake).
extern const char* const kBuildCommit;

// "0.1.0": the project's version (CMakeLists.txt).
std::string version_text();
// The build that decides the results' bits: "evovox 0.1.0, commit abc123def456, GCC 12.2.0,
// Release, link stage float, fp-contract fast".
std::string build_text();
// The instruction set the code was compiled for (with -march=native, the building machine's):
// "x86-64 sse4.2 avx2 fma avx512f".
std::string isa_text();
// This machine's processor: /proc/cpuinfo's first "model name" ("AMD EPYC 7763 64-Core Processor"),
// or "unknown".
std::string cpu_model();

}  // namespace evovox
