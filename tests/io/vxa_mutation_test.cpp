// A small deterministic fuzz: mutated VXA text either reads (and then round-trips through
// write_vxa_string) or fails with InputError; nothing else may happen. Run it under ASan/UBSan.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "io/vxa_read.h"
#include "io/vxa_write.h"
#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Flips, deletes, inserts or duplicates a few bytes, preferring the characters VXA is made of.
std::string mutate(std::string text, std::mt19937& rng) {
  constexpr std::string_view kAlphabet = "<>/=\"' 0123456789.,-+eE:;ABCxyz\n[]!";
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    std::size_t at = rng() % text.size();
    // Half of the edits go just inside an element, where values are, so that XML stays valid.
    if (rng() % 2 == 0) {
      const std::size_t tag_end = text.find('>', at);
      if (tag_end != std::string::npos && tag_end + 1 < text.size()) at = tag_end + 1;
    }
    const char c = rng() % 4 == 0 ? static_cast<char>(rng() % 256) : kAlphabet[rng() % kAlphabet.size()];
    switch (rng() % 4) {
      case 0: text[at] = c; break;
      case 1: text.erase(at, 1 + rng() % 8); break;
      case 2: text.insert(at, 1, c); break;
      default: text.insert(at, text.substr(at, rng() % 64)); break;
    }
  }
  return text;
}

void expect_reads_or_fails_cleanly(const std::string& text, const std::string& seed_name) {
  physics::SceneDef scene;
  try {
    scene = read_vxa_string(text, seed_name);
  } catch (const InputError&) {
    return;
  }
  // What reads also writes, and reads back the same.
  physics::SceneDef back;
  ASSERT_NO_THROW(back = read_vxa_string(write_vxa_string(scene), "rewritten.vxa")) << text;
  testing::expect_same_scene(back, scene);
}

TEST(VxaMutation, MutatedScenesReadOrFailWithInputError) {
  std::mt19937 rng(20240611);
  for (const char* name : {"ascii.vxa", "base64.vxa", "zlib.vxa", "legacy.vxa", "fluid.vxa"}) {
    const std::string seed = file_text(testing::vxa_data(name));
    ASSERT_FALSE(seed.empty()) << name;
    for (int i = 0; i < 1500; ++i) {
      const std::string text = mutate(seed, rng);
      SCOPED_TRACE(std::string(name) + " mutation " + std::to_string(i));
      expect_reads_or_fails_cleanly(text, name);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(VxaMutation, MutatedOverlaysReadOrFailWithInputError) {
  std::mt19937 rng(7);
  const std::string vxa = file_text(testing::vxa_data("ascii.vxa"));
  for (const char* name : {"overlay_settings.vxd", "overlay_structure.vxd"}) {
    const std::string seed = file_text(testing::vxa_data(name));
    for (int i = 0; i < 1000; ++i) {
      const std::string vxd = mutate(seed, rng);
      try {
        read_vxa_string(vxa, "ascii.vxa", {{name, vxd}});
      } catch (const InputError&) {
      }
    }
  }
}

}  // namespace
}  // namespace evovox::io
