// Every "docs/NAME.md §N" that the tree cites resolves: the file exists and has a heading numbered
// N ("## 2. ...", "### 2.1 ..."); every "docs/NAME.md" cited exists; and nothing cites the
// specifications the repository does not hold (the project's own spec is docs/model.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include "support/results_files.h"

namespace evovox::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = EVOVOX_SOURCE_DIR;

// The project's text files: sources, scripts and documents, outside build trees and node_modules.
std::vector<fs::path> text_files() {
  static const std::set<std::string> kExtensions = {".h", ".cpp", ".in", ".md", ".sh", ".py", ".mjs", ".toml", ".txt"};
  std::vector<fs::path> out;
  for (const char* top :
       {"src", "apps", "python", "examples", "tests", "bench", "scripts", "docs", "viewer", "configs"}) {
    for (auto it = fs::recursive_directory_iterator(kRoot / top); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && it->path().filename() == "node_modules") it.disable_recursion_pending();
      if (it->is_regular_file() && kExtensions.count(it->path().extension().string())) out.push_back(it->path());
    }
  }
  out.push_back(kRoot / "README.md");
  out.push_back(kRoot / "CMakeLists.txt");
  return out;
}

// Whether the document has a heading numbered `section` ("2" matches "## 2. Title", "2.1" "### 2.1 Title").
bool has_section(const std::string& doc, const std::string& section) {
  std::stringstream in(doc);
  for (std::string line; std::getline(in, line);) {
    const size_t hashes = line.find_first_not_of('#');
    if (hashes == 0 || hashes == std::string::npos || line[hashes] != ' ') continue;
    const std::string rest = line.substr(hashes + 1);
    if (rest.rfind(section, 0) == 0 && rest.size() > section.size() &&
        (rest[section.size()] == '.' || rest[section.size()] == ' '))
      return true;
  }
  return false;
}

// One citation: "docs/NAME.md", and the section after " §" if there is one. (A hand scanner:
// GCC 12's std::regex trips -Wmaybe-uninitialized in the sanitizer build.)
struct Citation {
  std::string text, doc, section;
};

std::vector<Citation> citations(const std::string& text) {
  std::vector<Citation> out;
  const std::string section_mark = " §";
  auto is_name = [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; };
  auto is_number = [](char c) { return (c >= '0' && c <= '9') || c == '.'; };
  for (size_t at = text.find("docs/"); at != std::string::npos; at = text.find("docs/", at + 1)) {
    size_t end = at + 5;
    while (end < text.size() && is_name(text[end])) ++end;
    if (end == at + 5 || text.compare(end, 3, ".md") != 0) continue;
    Citation c{"", text.substr(at + 5, end - at - 5), ""};
    end += 3;
    if (text.compare(end, section_mark.size(), section_mark) == 0) {
      size_t n = end + section_mark.size();
      while (n < text.size() && is_number(text[n])) ++n;
      while (n > end + section_mark.size() && text[n - 1] == '.') --n;  // a sentence's full stop
      c.section = text.substr(end + section_mark.size(), n - end - section_mark.size());
      end = n;
    }
    c.text = text.substr(at, end - at);
    out.push_back(c);
  }
  return out;
}

TEST(DocReferences, EverySectionCitedExists) {
  int checked = 0;
  for (const fs::path& file : text_files()) {
    for (const Citation& c : citations(read_file(file))) {
      const fs::path doc = kRoot / "docs" / (c.doc + ".md");
      ASSERT_TRUE(fs::exists(doc)) << file << " cites " << c.text << ", which does not exist";
      if (!c.section.empty()) {
        EXPECT_TRUE(has_section(read_file(doc), c.section)) << file << " cites " << c.text << ": no such section";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);  // the sources cite docs/model.md throughout
}

TEST(DocReferences, NothingCitesSpecificationsOutsideTheRepository) {
  const std::string model = std::string("MODEL") + ".md", design = std::string("DESIGN") + ".md";
  for (const fs::path& file : text_files()) {
    const std::string text = read_file(file);
    EXPECT_EQ(text.find(model), std::string::npos) << file << " cites " << model << " (use docs/model.md)";
    EXPECT_EQ(text.find(design), std::string::npos) << file << " cites " << design;
  }
}

}  // namespace
}  // namespace evovox::test
