// The figures (their numbers, .dat files and images), report.html, `evovox report` and its errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/base64.h"
#include "base/error.h"
#include "report/figures.h"
#include "report/html.h"
#include "report/report.h"
#include "report_test_util.h"
#include "synthetic_results.h"

namespace evovox::report {
namespace {

namespace fs = std::filesystem;
using test::Command;
using test::run_evovox;
using test::ScratchResults;

const std::vector<std::string> kFigures = {"fitness_ground", "fitness_water", "voxels_ground",
                                           "voxels_water",   "muscle_share",  "muscle_share_final"};

TEST(Figures, BuildsThePapersFiguresWithTheirNumbers) {
  const Results results = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  const std::vector<Figure> figures = build_figures(results);
  std::vector<std::string> names;
  for (const Figure& f : figures) names.push_back(f.name);
  EXPECT_EQ(names, kFigures);

  const Figure& fit = figures[0];
  ASSERT_EQ(fit.panels.size(), 1u);
  ASSERT_EQ(fit.panels[0].series.size(), 2u);  // conditions ground and both
  EXPECT_EQ(fit.panels[0].series[0].title, "ground");
  const Band& g1 = fit.panels[0].series[0].points[1];
  EXPECT_EQ(g1.generation, 1);
  EXPECT_DOUBLE_EQ(g1.mean, 0.15);
  EXPECT_DOUBLE_EQ(g1.min, 0.1);
  EXPECT_DOUBLE_EQ(g1.max, 0.2);
  EXPECT_NEAR(g1.sd, 0.0707106781, 1e-9);
  EXPECT_EQ(g1.runs, 2);
  EXPECT_DOUBLE_EQ(fit.panels[0].series[1].points[1].mean, 0.2);
  ASSERT_EQ(figures[1].panels[0].series.size(), 1u);  // water: only "both"
  EXPECT_DOUBLE_EQ(figures[1].panels[0].series[0].points[2].mean, 0.25);

  const Figure& vox = figures[2];
  ASSERT_EQ(vox.panels.size(), 2u);
  EXPECT_DOUBLE_EQ(vox.panels[0].series[0].points[2].mean, 6.5);   // total: (3 + 10) / 2
  EXPECT_DOUBLE_EQ(vox.panels[0].series[1].points[2].mean, 4.0);   // muscle: (2 + 6) / 2
  EXPECT_DOUBLE_EQ(vox.panels[0].series[2].points[2].mean, 2.5);   // passive: (1 + 4) / 2
  EXPECT_DOUBLE_EQ(vox.panels[1].series[0].points[0].mean, 25.0);  // both: (20 + 30) / 2

  const Figure& share = figures[4];
  ASSERT_EQ(share.panels.size(), 2u);
  EXPECT_DOUBLE_EQ(share.panels[0].series[0].points[0].mean, 55.0);  // (50 % + 60 %) / 2
  EXPECT_DOUBLE_EQ(share.panels[1].series[0].points[0].mean, 50.0);  // water, both: 4/8 and 2/4

  // Fig. 7 as the paper draws it: the final rate per condition, one bar each, per environment.
  const Figure& final_share = figures[5];
  EXPECT_TRUE(final_share.bars);
  ASSERT_EQ(final_share.panels.size(), 2u);
  ASSERT_EQ(final_share.panels[0].series.size(), 2u);
  ASSERT_EQ(final_share.panels[0].series[0].points.size(), 1u);
  const Band& g = final_share.panels[0].series[0].points[0];  // ground runs at generation 2: 2/3 and 6/10
  EXPECT_EQ(g.generation, 2);
  EXPECT_EQ(g.runs, 2);
  EXPECT_NEAR(g.mean, (200.0 / 3 + 60.0) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(g.min, 60.0);
  EXPECT_NEAR(g.max, 200.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(final_share.panels[0].series[1].points[0].mean, 57.5);  // both: 15/20 and 12/30
  EXPECT_EQ(final_share.panels[1].series[0].title, "both");
  EXPECT_DOUBLE_EQ(final_share.panels[1].series[0].points[0].mean, 50.0);
  // Bars only for the conditions with a value in a panel: water has no slot for condition ground.
  const std::string script = gnuplot_script(final_share);
  EXPECT_NE(script.find("set xtics (\"ground\" 1, \"both\" 2)\nset xrange [0.4:2.6]"), std::string::npos) << script;
  EXPECT_NE(script.find("index 1 using (2):2 with boxes"), std::string::npos) << script;
  EXPECT_NE(script.find("set xtics (\"both\" 1)\nset xrange [0.4:1.6]"), std::string::npos) << script;
  EXPECT_NE(script.find("index 2 using (1):7:(0):($8-$7) with vectors nohead"), std::string::npos) << script;
  EXPECT_NE(script.find("set yrange [0:100]"), std::string::npos) << script;
}

TEST(Figures, AFinalRateLeavesOutRunsWithoutAValue) {
  Results results = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  results.runs[0].rows.back().env[0].counts[0] = std::nan("");  // ground/run-000's last row: no count
  const Band b = final_band(results, "ground", "ground", muscle_share);
  EXPECT_EQ(b.runs, 1);
  EXPECT_DOUBLE_EQ(b.mean, 60.0);
  EXPECT_EQ(final_band(results, "water", "water", muscle_share).runs, 0);  // no such condition
}

TEST(Figures, BandsAreTheConfidenceIntervalOfTheMeanFromThreeRuns) {
  Results results;
  for (int i = 0; i < 5; ++i)  // best fitness 1, 2, .., 5 at every generation; 2 runs of water
    test::add_run(results, "ground", {"ground"}, 3, [i](int, const std::string&) {
      return test::SyntheticBest{1.0 + i, 1, 0, 0, 0};
    });
  for (int i = 0; i < 2; ++i)
    test::add_run(results, "water", {"water"}, 3, [i](int, const std::string&) {
      return test::SyntheticBest{1.0 + i, 1, 0, 0, 0};
    });
  const std::vector<Figure> figures = build_figures(results);
  const Band& b = figures[0].panels[0].series[0].points[2];
  EXPECT_TRUE(b.interval);
  EXPECT_DOUBLE_EQ(b.min, 1.0);
  EXPECT_NEAR(b.lo, 1.0367568, 1e-6);  // 3 ± 2.7764451·√2.5/√5
  EXPECT_NEAR(b.hi, 4.9632432, 1e-6);
  EXPECT_EQ(band_note(figures[0]), "Bands: the 95 % confidence interval of the mean (Student t) over the runs.");
  const Band& w = figures[1].panels[0].series[0].points[2];  // two runs: their range
  EXPECT_FALSE(w.interval);
  EXPECT_DOUBLE_EQ(w.lo, 1.0);
  EXPECT_DOUBLE_EQ(w.hi, 2.0);
  EXPECT_EQ(band_note(figures[1]),
            "Bands: the range (min–max) of the runs (fewer than 3 runs: no confidence interval).");
  // Fig. 7's panels hold both kinds.
  EXPECT_EQ(band_note(figures[4]),
            "Bands: the 95 % confidence interval of the mean (Student t) where 3 or more runs "
            "have a value, else the range (min–max) of the runs.");
  EXPECT_EQ(band_note(figures[5])
                .rfind("Bars: the mean over the runs of each condition with a value in the "
                       "environment; lines on the bars: ",
                       0),
            0u)
      << band_note(figures[5]);
  EXPECT_NE(gnuplot_script(figures[0]).find("using 1:7:8 with filledcurves"), std::string::npos);
}

TEST(Figures, CurvesEndWhereTheShortestRunOfTheirConditionEnds) {
  // Run 0 is at generation 5, run 1 at 3 with a far higher fitness: a mean past generation 3 would
  // be over run 0 alone and drop from 6 to 1 as if the robots got worse.
  Results results;
  for (const int last : {5, 3})
    test::add_run(results, "ground", {"ground"}, last, [last](int, const std::string&) {
      return test::SyntheticBest{last == 5 ? 1.0 : 11.0, 1, 0, 0, 0};
    });
  const std::vector<Figure> figures = build_figures(results);
  const Series& fitness = figures[0].panels[0].series[0];
  ASSERT_EQ(fitness.points.size(), 4u);
  EXPECT_EQ(fitness.points.back().generation, 3);
  EXPECT_EQ(fitness.points.back().runs, 2);
  EXPECT_DOUBLE_EQ(fitness.points.back().mean, 6.0);
  EXPECT_EQ(fitness.cut.at, 3);
  EXPECT_EQ(fitness.cut.longest, 5);
  EXPECT_NE(band_note(figures[0])
                .find("Curves end at generation 3, the last all of their runs reached (the longest "
                      "reached 5)."),
            std::string::npos)
      << band_note(figures[0]);
  // Runs that end together: no cut, no note.
  Results together;
  for (int i = 0; i < 2; ++i)
    test::add_run(together, "ground", {"ground"}, 4, [](int, const std::string&) { return test::SyntheticBest{1, 1}; });
  const std::vector<Figure> same = build_figures(together);
  EXPECT_EQ(same[0].panels[0].series[0].cut.at, -1);
  EXPECT_EQ(band_note(same[0]).find("Curves end"), std::string::npos);
}

// A figure of one series whose every point is `value` over generations 0..last.
Figure constant_figure(double value, int last) {
  Figure f;
  Series s{"c", "#000000", {}, {}};
  for (int g = 0; g <= last; ++g) s.points.push_back(band_of(g, {value}));
  f.panels.push_back({"", {s}});
  return f;
}

TEST(Figures, GenerationTicksAreWholeNumbers) {
  EXPECT_EQ(figure_axes(constant_figure(1, 4)).x_step, 1);
  EXPECT_EQ(figure_axes(constant_figure(1, 10)).x_step, 1);
  EXPECT_EQ(figure_axes(constant_figure(1, 11)).x_step, 2);
  EXPECT_EQ(figure_axes(constant_figure(1, 47)).x_step, 5);
  EXPECT_EQ(figure_axes(constant_figure(1, 200)).x_step, 20);
  EXPECT_EQ(figure_axes(constant_figure(1, 0)).x_step, 1);
  EXPECT_NE(gnuplot_script(constant_figure(1, 4)).find("set xtics 1\n"), std::string::npos);
}

TEST(Figures, AConstantSeriesGetsARangeFromZero) {
  // 0.0975 at every generation: 0 to 0.14625, not 0.0964-0.0986.
  Axes a = figure_axes(constant_figure(0.0975, 4));
  EXPECT_DOUBLE_EQ(a.y_lo, 0.0);
  EXPECT_DOUBLE_EQ(a.y_hi, 1.5 * 0.0975);
  a = figure_axes(constant_figure(-2, 4));
  EXPECT_DOUBLE_EQ(a.y_lo, -3.0);
  EXPECT_DOUBLE_EQ(a.y_hi, 0.0);
  a = figure_axes(constant_figure(0, 4));
  EXPECT_DOUBLE_EQ(a.y_lo, 0.0);
  EXPECT_DOUBLE_EQ(a.y_hi, 1.0);
  // A series that varies is autoscaled; counts from 0.
  Figure rising = constant_figure(1, 4);
  rising.panels[0].series[0].points[4] = band_of(4, {2});
  EXPECT_TRUE(std::isnan(figure_axes(rising).y_lo));
  rising.y_min = 0;
  EXPECT_DOUBLE_EQ(figure_axes(rising).y_lo, 0.0);
  EXPECT_TRUE(std::isnan(figure_axes(rising).y_hi));
  EXPECT_NE(gnuplot_script(rising).find("set yrange [0:*]"), std::string::npos);
}

TEST(Figures, SharesAreDrawnFrom0To100Percent) {
  const Results results = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  for (const Figure& f : build_figures(results)) {
    if (f.name.rfind("muscle_share", 0) != 0) continue;
    const Axes a = figure_axes(f);  // even for the constant shares of condition both
    EXPECT_DOUBLE_EQ(a.y_lo, 0.0) << f.name;
    EXPECT_DOUBLE_EQ(a.y_hi, 100.0) << f.name;
  }
}

TEST(Figures, SeriesWithEqualValuesStayVisible) {
  // Drawn in order, each narrower than the one before and with its own dash and point type, so a
  // line on top of an equal one leaves the wider one showing on both sides.
  for (int k = 1; k < 3; ++k) {
    EXPECT_LT(line_style(k, 3).width, line_style(k - 1, 3).width);
    EXPECT_NE(line_style(k, 3).dash, line_style(k - 1, 3).dash);
    EXPECT_NE(line_style(k, 3).point, line_style(k - 1, 3).point);
  }
  const Results results = read_results(std::string(EVOVOX_TEST_DATA) + "/report/experiment");
  const std::string script = gnuplot_script(build_figures(results)[2]);  // voxels: total, muscle, passive
  const std::size_t total = script.find("linewidth 4.5 dashtype 1"), muscle = script.find("linewidth 3 dashtype 2"),
                    passive = script.find("linewidth 1.5 dashtype 3");
  EXPECT_LT(total, muscle);
  EXPECT_LT(muscle, passive);
  EXPECT_NE(passive, std::string::npos) << script;
  // Bands under every line; legends below the panels, off the data.
  EXPECT_LT(script.rfind("filledcurves", script.find("set title \"condition: both\"")), script.find("linespoints"));
  EXPECT_NE(script.find("set key below horizontal"), std::string::npos);
}

ReportOptions no_recordings() {
  ReportOptions o;
  o.record = false;
  return o;
}

TEST(Report, WritesFiguresDataAndAPage) {
  ScratchResults dir("full");
  const ReportFiles files = make_report(dir.str(), no_recordings());
  EXPECT_EQ(files.dir, (dir.path / "report").string());
  for (const std::string& name : kFigures) {
    const test::Pixels px = test::read_png(dir.report(name + ".png"));
    const int panels = name == "fitness_ground" || name == "fitness_water" || name == "voxels_water" ? 1 : 2;
    EXPECT_EQ(px.width, panels == 1 ? 800 : 840) << name;
    EXPECT_EQ(px.height, 480) << name;
    EXPECT_GT(px.distinct(), 20u) << name;                                // lines, bands, text
    EXPECT_GT(px.not_background(), std::size_t(800 * 480 / 50)) << name;  // more than 2 %
    const std::string svg = test::read_file(dir.report(name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(dir.report(name + ".gp"))) << name;
  }
  // Kept for people to look at, next to the browser test's screenshots.
  const fs::path artifacts = fs::path(EVOVOX_BINARY).parent_path() / "test-artifacts";
  fs::create_directories(artifacts);
  fs::copy_file(dir.report("fitness_ground.png"), artifacts / "fitness_ground.png",
                fs::copy_options::overwrite_existing);
  // The data behind Fig. 4: block 0 is condition ground, block 1 both; columns gen mean sd min max
  // runs band_lo band_hi (2 runs: the band is the range).
  const auto fit = test::dat_blocks(test::read_file(dir.report("fitness_ground.dat")));
  ASSERT_EQ(fit.size(), 2u);
  ASSERT_EQ(fit[0].size(), 3u);
  EXPECT_EQ(fit[0][1], (std::vector<double>{1, 0.15, 0.07071067812, 0.1, 0.2, 2, 0.1, 0.2}));
  EXPECT_DOUBLE_EQ(fit[1][1][1], 0.2);
  const auto vox = test::dat_blocks(test::read_file(dir.report("voxels_ground.dat")));
  ASSERT_EQ(vox.size(), 6u);  // 2 conditions × total, muscle, passive
  EXPECT_DOUBLE_EQ(vox[0][2][1], 6.5);
  EXPECT_DOUBLE_EQ(vox[1][2][1], 4.0);
  EXPECT_DOUBLE_EQ(vox[3][0][1], 25.0);
  const auto share = test::dat_blocks(test::read_file(dir.report("muscle_share.dat")));
  ASSERT_EQ(share.size(), 3u);  // ground: ground, both; water: both
  EXPECT_DOUBLE_EQ(share[0][0][1], 55.0);
  const auto final_share = test::dat_blocks(test::read_file(dir.report("muscle_share_final.dat")));
  ASSERT_EQ(final_share.size(), 3u);  // one row each: generation mean sd min max runs band_lo band_hi
  ASSERT_EQ(final_share[1].size(), 1u);
  EXPECT_EQ(final_share[1][0], (std::vector<double>{2, 57.5, 24.74873734, 40, 75, 2, 40, 75}));

  const std::string html = test::read_file(dir.report("report.html"));
  std::size_t images = 0;
  for (std::size_t p = 0; (p = html.find("src=\"data:image/png;base64,", p)) != std::string::npos; ++p) ++images;
  EXPECT_EQ(images, kFigures.size() + 1);  // the figures and the one morphology panel
  for (const std::string& name : kFigures) EXPECT_NE(html.find("id=\"" + name + ".png\""), std::string::npos) << name;
  EXPECT_NE(html.find("id=\"morphology_ground_ground.png\""), std::string::npos);
  // Captions name the paper's figure and the bands, not the title drawn in the image.
  EXPECT_NE(html.find("<figcaption>Paper Fig. 4. Bands: the range (min\u2013max) of the runs"), std::string::npos);
  for (const Figure& f : build_figures(read_results(dir.str())))
    EXPECT_EQ(html.find("<figcaption>" + html_escape(f.title)), std::string::npos) << f.title;
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // self-contained
  EXPECT_NE(html.find("<table id=\"runs\">"), std::string::npos);
  // Rows: condition, run, generations, final best ground, final best water, voxels per environment.
  EXPECT_NE(html.find("<tr><td class=\"l\">ground</td><td>000</td><td>2</td><td>0.3000</td><td></td>"
                      "<td>3 (2 / 1)</td><td></td></tr>"),
            std::string::npos)
      << html.substr(0, 3000);
  EXPECT_NE(html.find("<tr><td class=\"l\">both</td><td>001</td><td>2</td><td>0.1000</td><td>0.3000</td>"
                      "<td>30 (12 / 18)</td><td>4 (2 / 2)</td></tr>"),
            std::string::npos);
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().rfind(".report", 0), std::string::npos) << e.path();
}

TEST(Report, SetsTheClaimsAgainstTheRunsAndSaysWhatTheExperimentWas) {
  ScratchResults dir("comparison");
  make_report(dir.str(), no_recordings());
  std::string html = test::read_file(dir.report("report.html"));
  EXPECT_NE(html.find("<table id=\"claims\">"), std::string::npos);
  EXPECT_NE(html.find("No readable <code>config.toml</code>: the settings of these runs are unknown, and the claims "
                      "below are compared as if they were the paper's. The paper: 30 runs per condition, population "
                      "30, 200 generations, 10 s simulated per evaluation."),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("config.toml: no such file; the comparison with the paper has no run scale"), std::string::npos);
  // Ground runs end at generation 2 with 3 and 10 voxels: 6.5, too early with 2 runs.
  EXPECT_NE(html.find("<tr><td class=\"l\">voxels of the best ground robot (condition ground, Fig. 5)</td>"
                      "<td class=\"l\">\u2248 110</td><td class=\"l\">6.5 [-38.0, 51.0]</td><td>2</td><td>2</td>"
                      "<td class=\"l\"></td><td class=\"l\">too early</td>"),
            std::string::npos);
  EXPECT_NE(
      html.find("<td class=\"l\">no data</td><td>0</td><td></td><td class=\"l\"></td><td class=\"l\">no data</td>"),
      std::string::npos);  // no condition water

  std::ofstream(dir.path / "config.toml") << "[experiment]\nconditions = [\"ground\", \"both\"]\nruns = 2\n"
                                             "[evolution]\ngenerations = 2\npopulation = 4\n[task]\nduration = 0.5\n";
  make_report(dir.str(), no_recordings());
  html = test::read_file(dir.report("report.html"));
  EXPECT_NE(html.find("<p>Conditions ground, both; 2 runs per condition, population 4, 2 generations, 0.5 s simulated "
                      "per evaluation (<code>" +
                      (dir.path / "config.toml").string() + "</code>)."),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("has no run scale"), std::string::npos);
  // Every key not the paper's, in the key tables' order, at the top of the page.
  const std::size_t settings = html.find("<table id=\"settings\">");
  ASSERT_NE(settings, std::string::npos);
  EXPECT_LT(settings, html.find("<table id=\"runs\">"));
  EXPECT_NE(html.find("<tr><td class=\"l\"><code>experiment.conditions</code></td><td class=\"l\">[&quot;ground&quot;, "
                      "&quot;both&quot;]</td><td class=\"l\">[&quot;ground&quot;, &quot;water&quot;, &quot;both&quot;]"
                      "</td></tr>\n"
                      "<tr><td class=\"l\"><code>experiment.runs</code></td><td class=\"l\">2</td>"
                      "<td class=\"l\">30</td></tr>\n"
                      "<tr><td class=\"l\"><code>evolution.population</code></td><td class=\"l\">4</td>"
                      "<td class=\"l\">30</td></tr>\n"
                      "<tr><td class=\"l\"><code>evolution.generations</code></td><td class=\"l\">2</td>"
                      "<td class=\"l\">200</td></tr>\n"
                      "<tr><td class=\"l\"><code>task.duration</code></td><td class=\"l\">0.5</td>"
                      "<td class=\"l\">10.0</td></tr>\n</table>"),
            std::string::npos)
      << html;
  // The population and the task are not the paper's: no claim is compared, each says why.
  EXPECT_NE(html.find("<td class=\"l\">not compared</td><td class=\"l\">the paper's setting is not in force: "
                      "evolution.population = 4 (the paper: 30), task.duration = 0.5 (the paper: 10.0)</td>"),
            std::string::npos)
      << html;
}

// Each generations.csv of `dir` without its rows after generation `last`: the runs as they were then.
void cut_after(const fs::path& dir, int last) {
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename() != "generations.csv") continue;
    std::istringstream in(test::read_file(e.path().string()));
    std::string kept, line;
    for (int n = 0; std::getline(in, line); ++n)
      if (n == 0 || std::stoi(line.substr(0, line.find(','))) <= last) kept += line + "\n";
    std::ofstream(e.path()) << kept;
  }
}

TEST(Report, UpToIsTheReportOfTheResultsAsTheyStoodAtThatGeneration) {
  ScratchResults whole("up-to-whole"), then("up-to-then");
  cut_after(then.path, 1);
  ReportOptions up_to = no_recordings();
  up_to.up_to = 1;
  make_report(whole.str(), up_to);
  make_report(then.str(), no_recordings());
  for (const std::string& name : kFigures)
    EXPECT_EQ(test::read_file(whole.report(name + ".dat")), test::read_file(then.report(name + ".dat"))) << name;
  EXPECT_EQ(test::read_file(whole.report("claims.md")), test::read_file(then.report("claims.md")));
  EXPECT_NE(test::read_file(whole.report("claims.md")).find("| 2 | 1 |"), std::string::npos);  // 2 runs, generation 1
  const std::string note = "As the results stood at generation 1 (<code>--up-to</code>)";
  EXPECT_NE(test::read_file(whole.report("report.html")).find(note), std::string::npos);
  EXPECT_EQ(test::read_file(then.report("report.html")).find("--up-to"), std::string::npos);
  // At or past every run's last generation nothing is left out, and the page says nothing of it.
  up_to.up_to = 2;
  make_report(whole.str(), up_to);
  make_report(then.str(), no_recordings());
  EXPECT_NE(test::read_file(whole.report("fitness_ground.dat")), test::read_file(then.report("fitness_ground.dat")));
  EXPECT_EQ(test::read_file(whole.report("report.html")).find("--up-to"), std::string::npos);
}

TEST(Report, ReplacesAnOldReportAndLeavesItAloneOnFailure) {
  ScratchResults dir("replace");
  make_report(dir.str(), no_recordings());
  std::ofstream(dir.report("stale.txt")) << "old";
  make_report(dir.str(), no_recordings());
  EXPECT_FALSE(fs::exists(dir.report("stale.txt")));  // replaced as a whole
  std::ofstream(dir.report("stale.txt")) << "old";

  // A broken robot file fails the morphology panel, after the figures were drawn.
  const std::string robot = (dir.path / "ground/run-000/best/ground/gen-0002.json").string();
  std::ofstream(robot) << "{\"format\": \"evovox-robot\"";
  try {
    make_report(dir.str(), no_recordings());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(robot), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir.report("stale.txt")));  // the old report is untouched
  for (const fs::directory_entry& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().rfind(".report", 0), std::string::npos) << e.path();
}

TEST(Report, EmbedsA3DReplayWithThreeJsInlined) {
  ScratchResults dir("replay");
  ReportOptions options = no_recordings();
  options.replays = {std::string(EVOVOX_TEST_DATA) + "/report/trajectory.json"};
  options.three = std::string(EVOVOX_TEST_DATA) + "/report/fake_three.js";
  make_report(dir.str(), options);
  const std::string html = test::read_file(dir.report("report.html"));
  EXPECT_NE(html.find("<canvas id=\"replay-canvas\""), std::string::npos);
  EXPECT_NE(html.find("trajectory.json (ground, 4 frames)"), std::string::npos);
  // The legend is the recording's palette: each material's recorded colour beside its name.
  EXPECT_NE(html.find("background:#ff0000\">&nbsp;&nbsp;&nbsp;</span> hard muscle"), std::string::npos);
  EXPECT_NE(html.find("background:#ff8000\">&nbsp;&nbsp;&nbsp;</span> soft muscle"), std::string::npos);
  EXPECT_NE(html.find("background:#ffd900\">&nbsp;&nbsp;&nbsp;</span> box"), std::string::npos);
  EXPECT_NE(html.find("<script type=\"application/json\" class=\"replay-data\" id=\"replay-data-0\">"
                      "{\"format\":\"evovox-trajectory\""),
            std::string::npos);
  const std::string three = test::read_file(options.three);
  const std::string b64 = io::base64_encode({reinterpret_cast<const unsigned char*>(three.data()), three.size()});
  EXPECT_NE(html.find("<script type=\"text/plain\" id=\"three-module\">" + b64 + "</script>"), std::string::npos);
  EXPECT_NE(html.find("<script type=\"module\">"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  // Without replays the page has no player and needs no three.js.
  make_report(dir.str(), no_recordings());
  EXPECT_EQ(test::read_file(dir.report("report.html")).find("replay-canvas"), std::string::npos);
}

TEST(Report, ReplayInputErrorsNameTheFileAndWriteNothing) {
  ScratchResults dir("replay-errors");
  const auto message = [&](const ReportOptions& o) {
    try {
      make_report(dir.str(), o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ReportOptions o = no_recordings();
  o.three = std::string(EVOVOX_TEST_DATA) + "/report/fake_three.js";
  o.replays = {"/nonexistent/traj.json"};
  EXPECT_NE(message(o).find("/nonexistent/traj.json: cannot read the trajectory file"), std::string::npos)
      << message(o);
  const std::string robot = (dir.path / "ground/run-000/best/ground/gen-0000.json").string();
  o.replays = {robot};
  EXPECT_NE(message(o).find(robot + ": not a trajectory file"), std::string::npos) << message(o);
  o.replays = {std::string(EVOVOX_TEST_DATA) + "/report/trajectory.json"};
  o.three = "/nonexistent/three.module.min.js";
  EXPECT_NE(message(o).find("/nonexistent/three.module.min.js: three.js module not found (run `npm ci` in viewer/)"),
            std::string::npos)
      << message(o);
  EXPECT_FALSE(fs::exists(dir.path / "report"));
}

TEST(ReportCommand, WritesTheReportAndSaysWhere) {
  ScratchResults dir("cli");
  const Command r = run_evovox("report " + dir.str() + " --multi-target-duration 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Only condition ground has robot files: no Fig. 10, and no robot for the test in water.
  EXPECT_NE(r.output.find("missing: Fig. 10 (one robot in every environment): no final best robot files of condition "
                          "both (or another of several environments) in two environments"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("missing: Fig. 12 (multi-target test) in water: no final best water robot file of "
                          "condition water, both or another that has water"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("Fig. 12 (multi-target test) in ground"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("open " + dir.report("report.html")), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.report("report.html")));
  EXPECT_TRUE(fs::exists(dir.report("fitness_ground.png")));
  EXPECT_NE(r.output.find("wrote " + dir.report("trajectories/ground_ground.json")), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.report("trajectories/multi_target_ground.json")));
  EXPECT_NE(test::read_file(dir.report("report.html")).find("id=\"replay-data-0\""), std::string::npos);
  const Command none = run_evovox("report " + dir.str() + " --no-replays");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_EQ(none.output.find("Fig. 1"), std::string::npos) << none.output;  // not asked for: not missing
  EXPECT_FALSE(fs::exists(dir.report("trajectories")));
  EXPECT_EQ(test::read_file(dir.report("report.html")).find("replay-canvas"), std::string::npos);
  const Command replay = run_evovox("report " + dir.str() + " --no-replays --replay " + EVOVOX_TEST_DATA +
                                    "/report/trajectory.json --three " + EVOVOX_TEST_DATA + "/report/fake_three.js");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(test::read_file(dir.report("report.html")).find("replay-canvas"), std::string::npos);
}

TEST(ReportCommand, BadInputsGiveAClearError) {
  const Command missing = run_evovox("report /nonexistent/evovox-results");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("evovox: error: /nonexistent/evovox-results: no such results folder"),
            std::string::npos)
      << missing.output;
  ScratchResults dir("cli-empty");
  fs::remove_all(dir.path / "ground");
  fs::remove_all(dir.path / "both");
  const Command empty = run_evovox("report " + dir.str());
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.output.find(dir.str() + ": no runs found"), std::string::npos) << empty.output;
  EXPECT_FALSE(fs::exists(dir.path / "report"));
  ScratchResults kept("cli-up-to");
  const Command negative = run_evovox("report " + kept.str() + " --up-to -1");
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_NE(negative.output.find("--up-to: expected a whole number >= 0, got '-1'"), std::string::npos)
      << negative.output;
  EXPECT_FALSE(fs::exists(kept.path / "report"));
  const Command none = run_evovox("report");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("DIR"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace evovox::report
