// Reading scenes from VXA files (the VoxCAD / voxcraft format) with optional VXD overlays.
// What each element means is documented in docs/vxa.md.
#pragma once
#include <numbers>
#include <string>
#include <vector>

#include "base/error.h"
#include "physics/scene.h"

namespace evovox::io {

// VXA conventions the reader and the writer share: phases are in cycles (the engine's in radians),
// and temperatures are relative to VoxCAD's default base temperature (the legacy TempAmp element).
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kVoxcadTempBase = 25.0;

// Larger VXA lattices (X_Voxels*Y_Voxels*Z_Voxels) are refused, by reading and by writing:
// a few bytes of ZLIB data could otherwise ask for gigabytes.
inline constexpr long long kMaxLatticeCells = 1LL << 24;

// An XML document held in memory, with the name that messages use for it.
struct XmlText {
  std::string name;
  std::string text;
};

// Reads the VXA file at `path`, applies the VXD files in `vxd_paths` in order, and interprets
// the result. Throws InputError naming the file and element on bad input. Non-fatal findings
// (unknown elements, features that are not modelled) are appended to *warnings when given.
physics::SceneDef read_vxa(const std::string& path, const std::vector<std::string>& vxd_paths = {},
                           std::vector<std::string>* warnings = nullptr);

// The same from memory (tests, fuzzing): `xml` is the VXA text, `name_for_messages` its name.
physics::SceneDef read_vxa_string(const std::string& xml, const std::string& name_for_messages,
                                  const std::vector<XmlText>& vxds = {}, std::vector<std::string>* warnings = nullptr);

}  // namespace evovox::io
