// Genome files of either encoding (docs/develop.md, "Genome files"): the encoding is recorded, a
// file without one is developmental, and the weights are checked against the encoding's count.
#include <gtest/gtest.h>

#include <fstream>

#include "base/error.h"
#include "base/rng.h"
#include "develop/encoding.h"
#include "io/genome_json.h"
#include "support/temp_dir.h"

namespace evovox::io {
namespace {

const std::string kGenomeData = std::string(EVOVOX_TEST_DATA) + "/develop/";

std::string read_error(const std::string& path) {
  try {
    read_genome_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(GenomeFileEncoding, CppnGenomeRoundTripsWithItsEncoding) {
  const test::TempDir dir;
  const std::string path = dir.file("cppn.json");
  Rng rng(5);
  const GenomeFile cppn{develop::Encoding::Cppn, develop::random_genes(rng, develop::Encoding::Cppn)};
  write_genome_file(cppn, path);
  EXPECT_EQ(read_genome_file(path), cppn);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("{\"encoding\":\"cppn\",\"weights\":[", 0), 0u) << text;
}

TEST(GenomeFileEncoding, AFileWithoutEncodingIsDevelopmental) {
  const GenomeFile old = read_genome_file(kGenomeData + "genome_plus_x.json");
  EXPECT_EQ(old.encoding, develop::Encoding::Developmental);
  EXPECT_EQ(old.genes.size(), 245u);
}

TEST(GenomeFileEncoding, WeightsAreCountedForTheFilesEncoding) {
  const test::TempDir dir;
  const std::string path = dir.file("g.json");
  write_text(path, "{\"encoding\": \"cppn\", \"weights\": [0.5, 0.25]}");
  EXPECT_EQ(read_error(path), path + ": \"weights\" has 2 values, expected 157");
  write_text(path, "{\"encoding\": \"neat\", \"weights\": []}");
  EXPECT_EQ(read_error(path), path + ": \"encoding\": unknown encoding 'neat' (expected developmental or cppn)");
  write_text(path, "{\"encoding\": 3, \"weights\": []}");
  EXPECT_NE(read_error(path).find("\"encoding\" is 3, expected"), std::string::npos) << read_error(path);
}

TEST(GenomeFileEncoding, ADevelopmentalReaderRefusesACppnGenome) {
  const test::TempDir dir;
  const std::string path = dir.file("cppn.json");
  write_genome_file({develop::Encoding::Cppn, std::vector<double>(157, 0.0)}, path);
  try {
    read_genome(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": \"encoding\" is \"cppn\", expected a \"developmental\" genome");
  }
}

}  // namespace
}  // namespace evovox::io
