// io::read_text_file, the one reader of whole input files: a directory, a missing file and a file
// beyond the bound are refused with the path and the reason; a file is read whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "io/text_file.h"
#include "vxa_test_helpers.h"

namespace evovox::io {
namespace {

using testing::input_error;

TEST(TextFile, ReadsAWholeFile) {
  const std::string path = testing::vxa_data("ascii.vxa");
  std::ifstream in(path, std::ios::binary);
  const std::string expected((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(read_text_file(path, "the scene file"), expected);
}

TEST(TextFile, ADirectoryIsRefused) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(input_error([&] { read_text_file(dir, "the config file"); }),
            dir + ": is a directory, not the config file");
}

TEST(TextFile, AMissingFileNamesTheReason) {
  EXPECT_EQ(input_error([&] { read_text_file("/nonexistent/x.json", "the robot file"); }),
            "/nonexistent/x.json: cannot read the robot file: No such file or directory");
}

TEST(TextFile, AnEndlessFileStopsAtTheBound) {
  // /dev/zero never ends: the read stops past the bound (here 1 MiB) instead of filling the memory.
  EXPECT_EQ(input_error([&] { read_text_file("/dev/zero", "the genome file", std::size_t{1} << 20); }),
            "/dev/zero: larger than the 1 MiB that the genome file may hold");
}

}  // namespace
}  // namespace evovox::io
