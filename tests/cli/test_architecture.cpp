// docs/architecture.md's module graph is the build's: every library named there is an
// evovox_module of CMakeLists.txt with the same evovox_ libraries, and no module is missing from
// the doc. The layering itself is enforced by the build (each test program links its module only).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include "support/results_files.h"

namespace evovox::test {
namespace {

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::set<std::string>>;

std::set<std::string> words(const std::string& text, const std::string& separators) {
  std::set<std::string> out;
  std::string word;
  for (char c : text + separators[0]) {
    if (separators.find(c) != std::string::npos) {
      if (!word.empty()) out.insert(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

// The lines "name  what it is  (dep, dep)" of the doc's first code block.
Graph doc_graph() {
  std::istringstream in(read_file(fs::path(EVOVOX_SOURCE_DIR) / "docs/architecture.md"));
  Graph g;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      if (inside) break;
      inside = true;
    } else if (inside && line.size() > 2 && line.back() == ')') {
      const std::size_t open = line.rfind('(');
      g[line.substr(0, line.find(' '))] = words(line.substr(open + 1, line.size() - open - 2), ", ");
    }
  }
  return g;
}

// evovox_module(NAME DEP...) of CMakeLists.txt, with only the evovox_ dependencies, unprefixed.
Graph cmake_graph() {
  const std::string text = read_file(fs::path(EVOVOX_SOURCE_DIR) / "CMakeLists.txt");
  const std::string call = "\nevovox_module(";
  Graph g;
  for (std::size_t at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
    const std::size_t begin = at + call.size(), end = text.find(')', begin);
    const std::set<std::string> items = words(text.substr(begin, end - begin), " \n");
    std::string name = text.substr(begin, text.find_first_of(" )", begin) - begin);
    std::set<std::string> deps;
    for (const std::string& w : items) {
      if (w.rfind("evovox_", 0) == 0) deps.insert(w.substr(7));
    }
    g[name] = deps;
  }
  return g;
}

TEST(Architecture, TheDocsModuleGraphIsTheBuilds) {
  const Graph doc = doc_graph(), cmake = cmake_graph();
  ASSERT_GE(cmake.size(), 9u) << "CMakeLists.txt: evovox_module calls not found";
  for (const auto& [name, deps] : cmake) {
    ASSERT_TRUE(doc.count(name)) << "docs/architecture.md does not list the module " << name;
    EXPECT_EQ(doc.at(name), deps) << "the links of " << name << " differ";
  }
  EXPECT_EQ(doc.size(), cmake.size()) << "docs/architecture.md lists a module CMakeLists.txt does not build";
}

}  // namespace
}  // namespace evovox::test
