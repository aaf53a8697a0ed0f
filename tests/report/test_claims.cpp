// The claims table (report/claims.h) on synthetic results: each verdict branch (consistent,
// differs, unresolved, too early, no data), the generation reached, and the table on the page.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "report/claims.h"
#include "report/report.h"
#include "report_test_util.h"
#include "support/temp_dir.h"
#include "synthetic_results.h"

namespace evovox::report {
namespace {

using test::SyntheticBest;

// The rows' claims start with these, in the table's order.
const char* const kClaims[] = {
    "the best ground robot touches the box",
    "the best water robot touches the box",
    "the multi-objective best is higher than the single-objective best on the ground",
    "the multi-objective best is higher than the single-objective best in water",
    "the search in water converges earlier",
    "voxels of the best ground robot",
    "its dynamic (muscle) voxels",
    "its static (bone + fat) voxels",
    "voxels of the best water robot",
    "the best water robot is about half",
    "share of dynamic voxels of the best ground robot",
    "in water the dynamic and static shares are similar",
    "static-voxel counts are similar",
};

// A copy of the row: callers pass check_claims' rows as a temporary (a reference into them dangled).
ClaimRow row(const std::vector<ClaimRow>& rows, const std::string& start) {
  const auto it =
      std::find_if(rows.begin(), rows.end(), [&](const ClaimRow& r) { return r.claim.rfind(start, 0) == 0; });
  if (it == rows.end()) throw std::runtime_error("no claim " + start);
  return *it;
}

// Fitness rising to `best` at `at`, flat after it.
double rising(int g, int at, double best) { return std::min(g, at) / double(at) * best; }

// Five runs per condition to generation 150 that bear out every claim: ground robots of 110–118
// voxels (75–79 muscle), water robots of 58–66 (25 muscle), water converging by generation 10–14,
// ground by 80–88, condition both higher in each environment.
Results paper_like(int runs = 5, int last = 150) {
  Results r;
  for (int i = 0; i < runs; ++i) {
    test::add_run(r, "ground", {"ground"}, last, [i](int g, const std::string&) {
      return SyntheticBest{rising(g, 80 + 2 * i, 2 + 0.1 * i), 40.0 + i, 35, 20, 15.0 + i};
    });
    test::add_run(r, "water", {"water"}, last, [i](int g, const std::string&) {
      return SyntheticBest{rising(g, 10 + i, 1.5 + 0.1 * i), 15, 10, 15, 18.0 + 2 * i};
    });
    test::add_run(r, "both", {"ground", "water"}, last, [i](int g, const std::string& env) {
      return SyntheticBest{rising(g, 50, (env == "ground" ? 3 : 2.5) + 0.1 * i), 10, 10, 10, 10};
    });
  }
  return r;
}

TEST(Claims, ResultsThatBearOutThePaperAreConsistentWithEveryClaim) {
  const std::vector<ClaimRow> rows = check_claims(paper_like());
  ASSERT_EQ(rows.size(), std::size(kClaims));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].claim.rfind(kClaims[i], 0), 0u) << rows[i].claim;
    EXPECT_EQ(rows[i].verdict, "consistent") << rows[i].claim << ": " << rows[i].measured << " " << rows[i].test;
    EXPECT_EQ(rows[i].generation, 150) << rows[i].claim;
    EXPECT_FALSE(rows[i].rule.empty()) << rows[i].claim;
  }
  // Ground voxels 110, 112, .., 118: mean 114 ± 2.7764451·√10/√5.
  EXPECT_EQ(row(rows, "voxels of the best ground robot").measured, "114.0 [110.1, 117.9]");
  EXPECT_EQ(row(rows, "voxels of the best ground robot").runs, "5");
  const ClaimRow& multi = row(rows, "the multi-objective best is higher than the single-objective best on the ground");
  EXPECT_EQ(multi.runs, "5, 5");
  EXPECT_EQ(multi.test, "Mann\u2013Whitney U = 25, p = 0.00794 (exact)");  // fully separated: 2/252
  EXPECT_EQ(multi.measured, "both: 3.200 [3.004, 3.396]; ground: 2.200 [2.004, 2.396]");
  // 95 % of a linear rise to generation 10 + i (water) or 80 + 2i (ground): water at 10, 11, .., 14,
  // ground at 76, 78, .., 84 (80 ± 2.7764451·√10/√5).
  const ClaimRow& converge = row(rows, "the search in water converges earlier");
  EXPECT_EQ(converge.measured, "water in water: 12.0 [10.0, 14.0]; ground in ground: 80.0 [76.1, 83.9]");
  EXPECT_EQ(row(rows, "the best water robot is about half").measured.substr(0, 4), "0.54");  // 62 / 114
}

// The opposite of each claim: fitness below 1, condition both lower, water converging later,
// small ground robots, large water robots, static counts far apart.
Results contrary() {
  Results r;
  for (int i = 0; i < 5; ++i) {
    test::add_run(r, "ground", {"ground"}, 120, [i](int g, const std::string&) {
      return SyntheticBest{rising(g, 10 + i, 0.5 + 0.01 * i), 5, 5.0 + i, 5, 5};
    });
    test::add_run(r, "water", {"water"}, 120, [i](int g, const std::string&) {
      return SyntheticBest{rising(g, 100 + i, 0.6 + 0.01 * i), 100, 80.0 + i, 10, 10.0 + i};
    });
    test::add_run(r, "both", {"ground", "water"}, 120, [i](int g, const std::string& env) {
      return SyntheticBest{rising(g, 50, (env == "ground" ? 0.3 : 0.4) + 0.01 * i), 10, 10, 10, 10};
    });
  }
  return r;
}

TEST(Claims, ResultsAgainstThePaperDifferFromEveryClaim) {
  for (const ClaimRow& r : check_claims(contrary()))
    EXPECT_EQ(r.verdict, "differs") << r.claim << ": " << r.measured << " " << r.test;
}

// Three runs, spread so that no test decides: fitness 0.6, 1.0, 1.4; both 0.1 above ground's,
// interleaved; static counts twice as large in water, separated, but 3 vs 3 gives p = 0.1 at best.
TEST(Claims, OverlappingSamplesLeaveDirectionsAndSimilarityUnresolved) {
  Results r;
  for (int i = 0; i < 3; ++i) {
    test::add_run(r, "ground", {"ground"}, 100, [i](int, const std::string&) {
      return SyntheticBest{0.6 + 0.4 * i, 10, 10, 5, 5.0 + i};
    });
    test::add_run(r, "water", {"water"}, 100, [i](int, const std::string&) {
      return SyntheticBest{0.6 + 0.4 * i, 10, 10, 10, 10.0 + 2 * i};
    });
    test::add_run(r, "both", {"ground", "water"}, 100, [i](int, const std::string&) {
      return SyntheticBest{0.7 + 0.4 * i, 10, 10, 10, 10};
    });
  }
  const std::vector<ClaimRow> rows = check_claims(r);
  EXPECT_EQ(row(rows, "the best ground robot touches the box").verdict, "unresolved");
  EXPECT_EQ(row(rows, "the best water robot touches the box").verdict, "unresolved");
  const ClaimRow& multi = row(rows, "the multi-objective best is higher than the single-objective best on the ground");
  EXPECT_EQ(multi.verdict, "unresolved");
  EXPECT_EQ(multi.test, "Mann\u2013Whitney U = 6, p = 0.7 (exact)");  // P(U >= 6) = 7/20
  const ClaimRow& statics = row(rows, "static-voxel counts are similar");
  EXPECT_EQ(statics.verdict, "unresolved");  // ratio 11 / 22, p = 0.1
  EXPECT_EQ(statics.test, "Mann\u2013Whitney U = 0, p = 0.1 (exact)");
  EXPECT_EQ(row(rows, "the search in water converges earlier").verdict, "unresolved");  // all at generation 0
}

TEST(Claims, FewRunsOrEarlyGenerationsAreTooEarly) {
  for (const ClaimRow& r : check_claims(paper_like(2, 150))) EXPECT_EQ(r.verdict, "too early") << r.claim;
  for (const ClaimRow& r : check_claims(paper_like(5, 99))) EXPECT_EQ(r.verdict, "too early") << r.claim;
  for (const ClaimRow& r : check_claims(paper_like(5, 100)))
    EXPECT_EQ(r.verdict, "consistent") << r.claim;  // half the paper's 200 is enough
  // Too early still shows the numbers.
  EXPECT_EQ(row(check_claims(paper_like(2, 150)), "voxels of the best ground robot").measured, "111.0 [98.3, 123.7]");
  EXPECT_EQ(row(check_claims(paper_like(1, 150)), "voxels of the best ground robot").measured,
            "110.0 (1 run: no interval)");
}

TEST(Claims, ConditionsWithoutRunsHaveNoData) {
  Results r = paper_like();
  std::erase_if(r.runs, [](const RunData& run) { return run.condition == "water"; });
  const std::vector<ClaimRow> rows = check_claims(r);
  EXPECT_EQ(row(rows, "the best water robot touches the box").verdict, "no data");
  EXPECT_EQ(row(rows, "the best water robot touches the box").measured, "no data");
  EXPECT_EQ(row(rows, "the best water robot touches the box").generation, -1);
  EXPECT_EQ(row(rows, "the search in water converges earlier").verdict, "no data");
  EXPECT_EQ(row(rows, "static-voxel counts are similar").verdict, "no data");
  EXPECT_EQ(row(rows, "voxels of the best ground robot").verdict, "consistent");
}

TEST(Claims, ValuesAreTakenAtTheLastGenerationEveryRunHas) {
  Results r = paper_like();
  // One more ground run that goes on to generation 160 and grows to 300 voxels after 150.
  test::add_run(r, "ground", {"ground"}, 160, [](int g, const std::string&) {
    return SyntheticBest{2.0, 40, 35, 20, g > 150 ? 205.0 : 15.0};
  });
  EXPECT_EQ(generation_reached(r, "ground", "ground"), 150);
  EXPECT_EQ(generation_reached(r, "ground", "water"), -1);
  const ClaimRow voxels = row(check_claims(r), "voxels of the best ground robot");
  EXPECT_EQ(voxels.generation, 150);
  EXPECT_EQ(voxels.runs, "6");
  EXPECT_EQ(voxels.verdict, "consistent");  // the 300 voxels of generation 160 are not used
  // A run that stopped earlier lowers the generation reached of its condition.
  test::add_run(r, "ground", {"ground"}, 90, [](int, const std::string&) {
    return SyntheticBest{2.0, 40, 35, 20, 15};
  });
  EXPECT_EQ(row(check_claims(r), "voxels of the best ground robot").generation, 90);
  EXPECT_EQ(row(check_claims(r), "voxels of the best ground robot").verdict, "too early");
}

TEST(Claims, ThePageShowsTheTableWithItsRules) {
  test::TempDir tmp;
  const std::filesystem::path dir = tmp.file("results");
  test::write_results(paper_like(), dir);
  ReportOptions options;
  options.record = false;
  make_report(dir.string(), options);
  const std::string html = test::read_file(dir / "report" / "report.html");
  EXPECT_NE(html.find("<table id=\"claims\">"), std::string::npos);
  EXPECT_NE(html.find("A verdict is <b>too early</b> when a condition has fewer than 3 runs with a value or the "
                      "generation reached is below 100 (half the paper's 200)"),
            std::string::npos);
  EXPECT_NE(html.find("<td class=\"l\">114.0 [110.1, 117.9]</td><td>5</td><td>150</td><td class=\"l\"></td>"
                      "<td class=\"l\">consistent</td><td class=\"l\">consistent when the 95 % interval overlaps "
                      "[82.5, 137.5], else differs</td>"),
            std::string::npos);
  EXPECT_NE(html.find("Mann\u2013Whitney U = 25, p = 0.00794 (exact)"), std::string::npos);
  // The same rows as Markdown, for docs/reproduction.md: one line a claim under the header.
  const std::string md = test::read_file(dir / "report" / "claims.md");
  EXPECT_EQ(md.rfind("| claim (paper) | paper | evovox: mean [95 % interval] | runs | generation reached | test | "
                     "verdict |\n|---|---|---|---|---|---|---|\n",
                     0),
            0u)
      << md;
  EXPECT_NE(md.find(" | \u2248 110 | 114.0 [110.1, 117.9] | 5 | 150 |  | consistent |\n"), std::string::npos) << md;
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 2 + static_cast<long>(check_claims(paper_like()).size()));
}

TEST(Claims, AMarkdownCellKeepsItsPipesAndLineBreaksInside) {
  ClaimRow row;
  row.claim = "a | b\nc";
  const std::string md = claims_markdown({row});
  EXPECT_NE(md.find("| a \\| b c |"), std::string::npos) << md;
}

TEST(Claims, OnlyClaimsWhoseEnvironmentsHaveThePapersSettingsAreCompared) {
  Settings settings;
  settings.known = true;
  settings.differ = {{"experiment.runs", "5", "30"},
                     {"evolution.generations", "150", "200"},
                     {"environment.water.gravity", "false", "true"}};
  std::vector<ClaimRow> rows = check_claims(paper_like());
  compare_where_in_force(rows, settings);
  EXPECT_EQ(row(rows, "the best ground robot touches the box").verdict, "consistent");  // the scale does not block
  EXPECT_EQ(row(rows, "voxels of the best ground robot").verdict, "consistent");
  for (const char* water : {"the best water robot touches the box", "the search in water converges earlier",
                            "voxels of the best water robot", "static-voxel counts are similar",
                            "the multi-objective best is higher than the single-objective best in water"}) {
    EXPECT_EQ(row(rows, water).verdict, "not compared") << water;
    EXPECT_EQ(row(rows, water).rule,
              "the paper's setting is not in force: environment.water.gravity = false (the paper: true)");
  }
  settings.differ.push_back({"task.duration", "2.0", "10.0"});
  rows = check_claims(paper_like());
  compare_where_in_force(rows, settings);
  for (const ClaimRow& r : rows) EXPECT_EQ(r.verdict, "not compared") << r.claim;
}

TEST(Settings, ListsEveryKeyOfTheConfigThatIsNotThePapers) {
  test::TempDir tmp;
  const std::filesystem::path dir = tmp.file("results");
  test::write_results(paper_like(1, 2), dir);
  std::ofstream(dir / "config.toml") << "[experiment]\nruns = 1\n[environment.water]\ngravity = false\n"
                                        "[task]\nduration = 10\n";  // 10 s is the paper's
  const Settings s = read_settings(read_results(dir.string()));
  EXPECT_TRUE(s.known);
  EXPECT_EQ(s.conditions, "ground, water, both");
  ASSERT_EQ(s.differ.size(), 2u);
  EXPECT_EQ(s.differ[0].key, "experiment.runs");
  EXPECT_EQ(s.differ[1].key, "environment.water.gravity");
  EXPECT_EQ(s.differ[1].value, "false");
  EXPECT_EQ(s.differ[1].paper, "true");
  EXPECT_TRUE(scale_key("experiment.runs"));
  EXPECT_FALSE(scale_key("environment.water.gravity"));
  EXPECT_FALSE(read_settings(read_results((dir / "ground" / "..").string())).differ.empty());
  std::filesystem::remove(dir / "config.toml");
  EXPECT_FALSE(read_settings(read_results(dir.string())).known);
}

// A preset beyond ground and water is compared with the preset, key by key; an environment the
// config defines is one row, not one per key.
TEST(Settings, ListPresetEditsAndNewEnvironmentsBeyondGroundAndWater) {
  test::TempDir tmp;
  const std::filesystem::path dir = tmp.file("results");
  test::write_results(paper_like(1, 2), dir);
  std::ofstream(dir / "config.toml") << "[experiment]\nconditions = [\"ground\", \"ice\", \"river\", \"murky\"]\n"
                                        "[environment.ice]\nfriction_scale = 0.2\n"
                                        "[environment.murky]\nextends = \"water\"\nfluid_density = 1100.0\n";
  const Settings s = read_settings(read_results(dir.string()));
  ASSERT_TRUE(s.known);
  std::map<std::string, SettingDiff> by_key;
  for (const SettingDiff& d : s.differ) by_key[d.key] = d;
  ASSERT_TRUE(by_key.count("experiment.conditions"));
  ASSERT_TRUE(by_key.count("environment.ice.friction_scale"));
  EXPECT_EQ(by_key["environment.ice.friction_scale"].value, "0.2");
  EXPECT_NE(by_key["environment.ice.friction_scale"].paper, "0.2");
  ASSERT_TRUE(by_key.count("environment.murky"));
  EXPECT_EQ(by_key["environment.murky"].value, "defined by this config");
  for (const SettingDiff& d : s.differ) {
    EXPECT_NE(d.key.rfind("environment.river.", 0), 0u) << d.key << ": the river preset is unedited";
    EXPECT_NE(d.key.rfind("environment.murky.", 0), 0u) << d.key << ": a new environment is one row";
  }
  EXPECT_EQ(s.differ.size(), 3u);
}

}  // namespace
}  // namespace evovox::report
