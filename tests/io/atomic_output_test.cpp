// io::AtomicFile (docs/reliability.md, "Outputs"): two writers of one path at once, each with a
// temporary file of its own; what is refused before writing; and io::parse_json's depth bound and
// json_excerpt's short quotes (docs/reliability.md, "Input").
#include <gtest/gtest.h>

#include <filesystem>

#include "io/atomic_file.h"
#include "base/error.h"
#include "io/json_text.h"
#include "support/results_files.h"

namespace evovox::io {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path path = fs::temp_directory_path() / ("evovox-atomic-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(path); }
  ~Scratch() { fs::remove_all(path); }
};

TEST(AtomicOutput, TwoWritersOfOnePathEachHaveTheirOwnTemporaryFile) {
  const Scratch dir;
  const std::string path = (dir.path / "x.json").string();
  AtomicFile first(path), second(path);
  first.write("first");
  second.write("second");
  first.commit();
  EXPECT_EQ(test::read_file(path), "first");
  second.commit();  // with one shared X.tmp, this rename failed: the first had taken the file
  EXPECT_EQ(test::read_file(path), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, DirectoriesAndMissingFoldersAreRefusedByName) {
  const Scratch dir;
  EXPECT_THROW(check_output_path(dir.path.string(), "-o"), OutputError);
  try {
    check_output_path((dir.path / "no/x.json").string(), "-o");
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "no/x.json").string() + ": the folder " + (dir.path / "no").string() +
                                         " does not exist");
  }
  EXPECT_NO_THROW(check_output_path("/dev/null", "-o"));  // written through, never replaced
  EXPECT_NO_THROW(check_output_path((dir.path / "new.json").string(), "-o"));
}

TEST(JsonText, NestingIsBoundedAndQuotesAreShort) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    parse_json(deep, "deep.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "deep.json: nested deeper than 64 levels (at byte 64)");
  }
  EXPECT_NO_THROW(parse_json("{\"a\": \"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"}", "s"));
  EXPECT_THROW(parse_json("[1e400]", "big.json"), InputError);
  EXPECT_EQ(json_excerpt(nlohmann::json::parse("[1, 2, 3, 4]")), "[1,2,3,4]");
  EXPECT_EQ(json_excerpt(nlohmann::json(std::vector<int>(1000, 7))), "an array of 1000 items");
  EXPECT_EQ(json_excerpt(nlohmann::json(std::string(500, 'a'))).size(), 63u);
}

}  // namespace
}  // namespace evovox::io
