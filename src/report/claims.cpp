#include "report/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>

#include "experiment/condition.h"
#include "physics/environment.h"
#include "report/figures.h"
#include "report/html.h"
#include "report/run_scale.h"
#include "report/statistics.h"

namespace evovox::report {

namespace {

constexpr double kAlpha = 0.05;  // the tests' level

std::string decimals(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const std::string& ground_name() {
  static const std::string name = "ground";
  return name;
}
const std::string& water_name() {
  static const std::string name = "water";
  return name;
}
const std::string& both_name() {
  static const std::string name = experiment::kBothCondition;
  return name;
}

// A condition's runs in one environment.
struct Side {
  std::string condition, env;
};

double best_of(const EnvGeneration& g) { return g.best; }
double voxels_of(const EnvGeneration& g) { return g.counts[0]; }
double muscle_of(const EnvGeneration& g) { return muscle(g.counts); }
double passive_of(const EnvGeneration& g) { return passive(g.counts); }

// The row of `generation` of a run, or null.
const GenerationRow* row_at(const RunData& run, int generation) {
  for (const GenerationRow& row : run.rows)
    if (row.generation == generation) return &row;
  return nullptr;
}

// The runs of a side that have a completed generation.
std::vector<const RunData*> runs_of(const Results& results, const Side& side) {
  std::vector<const RunData*> out;
  for (const RunData& run : results.runs)
    if (run.condition == side.condition && run.env_index(side.env) >= 0 && !run.rows.empty()) out.push_back(&run);
  return out;
}

// Each run's finite value(row) at `generation`.
std::vector<double> values_at(const Results& results, const Side& side, int generation, const Value& value) {
  std::vector<double> out;
  for (const RunData* run : runs_of(results, side)) {
    const GenerationRow* row = row_at(*run, generation);
    if (!row) continue;
    const double v = value(row->env[run->env_index(side.env)]);
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

// Per run, the first generation at which its best fitness reaches 95 % of its best at `generation`.
std::vector<double> convergence_at(const Results& results, const Side& side, int generation) {
  std::vector<double> out;
  for (const RunData* run : runs_of(results, side)) {
    const int e = run->env_index(side.env);
    const GenerationRow* end = row_at(*run, generation);
    if (!end || !std::isfinite(end->env[e].best)) continue;
    const double reach = end->env[e].best - 0.05 * std::abs(end->env[e].best);
    for (const GenerationRow& row : run->rows)
      if (row.generation <= generation && std::isfinite(row.env[e].best) && row.env[e].best >= reach) {
        out.push_back(row.generation);
        break;
      }
  }
  return out;
}

int common_generation(const Results& results, const Side& a, const Side& b) {
  const int ga = generation_reached(results, a.condition, a.env), gb = generation_reached(results, b.condition, b.env);
  return ga < 0 || gb < 0 ? -1 : std::min(ga, gb);
}

std::string interval_text(const std::vector<double>& values, int digits) {
  if (values.empty()) return "no data";
  const MeanInterval ci = mean_interval(values);
  if (!ci.defined) return decimals(ci.mean, digits) + " (1 run: no interval)";
  return decimals(ci.mean, digits) + " [" + decimals(ci.lo, digits) + ", " + decimals(ci.hi, digits) + "]";
}

// "no data" when a sample is empty, "too early" when one has fewer than kMinRunsForInterval runs
// or the generation is below half the paper's; "" when the row's own rule decides.
std::string precondition(std::initializer_list<const std::vector<double>*> samples, int generation) {
  for (const std::vector<double>* s : samples)
    if (s->empty()) return "no data";
  for (const std::vector<double>* s : samples)
    if (static_cast<int>(s->size()) < kMinRunsForInterval) return "too early";
  return generation < paper_scale().generations / 2 ? "too early" : "";
}

std::string test_text(const MannWhitney& mw) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "Mann\u2013Whitney U = %g, p = %.3g (%s)", mw.u, mw.p,
                mw.exact ? "exact" : "normal approximation");
  return buf;
}

std::string side_label(const Side& s, const Side& other) {
  return s.env == other.env ? s.condition : s.condition + " in " + s.env;
}

std::string range_text(double lo, double hi, int digits) {
  return "[" + decimals(lo, digits) + ", " + decimals(hi, digits) + "]";
}

// A number the paper states: consistent when the 95 % interval overlaps [lo, hi], else differs.
ClaimRow overlap_row(const Results& results, const std::string& claim, const std::string& paper, const Side& side,
                     const Value& value, double lo, double hi, int digits) {
  ClaimRow row{claim, paper, "", "", generation_reached(results, side.condition, side.env), "", "", "", {side.env}};
  const std::vector<double> v = values_at(results, side, row.generation, value);
  row.measured = interval_text(v, digits);
  row.runs = std::to_string(v.size());
  row.rule =
      "consistent when the 95 % interval overlaps " + range_text(lo, hi, digits == 0 ? 1 : digits) + ", else differs";
  row.verdict = precondition({&v}, row.generation);
  if (!row.verdict.empty()) return row;
  const MeanInterval ci = mean_interval(v);
  row.verdict = ci.hi >= lo && ci.lo <= hi ? "consistent" : "differs";
  return row;
}

// "≈ X" of a count: the interval against [0.75 X, 1.25 X].
ClaimRow approx_row(const Results& results, const std::string& claim, double x, const Side& side, const Value& value) {
  return overlap_row(results, claim, "\u2248 " + decimals(x, 0), side, value, 0.75 * x, 1.25 * x, 1);
}

// "fitness > 1": consistent when the interval lies above 1, differs when below, else unresolved.
ClaimRow above_one_row(const Results& results, const Side& side) {
  ClaimRow row{"the best " + side.env + " robot touches the box (condition " + side.condition + ", Fig. 4)",
               "fitness > 1",
               "",
               "",
               generation_reached(results, side.condition, side.env),
               "",
               "consistent when the 95 % interval's lower end is above 1, differs when its upper end is below 1, "
               "else unresolved",
               "",
               {side.env}};
  const std::vector<double> v = values_at(results, side, row.generation, best_of);
  row.measured = interval_text(v, 3);
  row.runs = std::to_string(v.size());
  row.verdict = precondition({&v}, row.generation);
  if (!row.verdict.empty()) return row;
  const MeanInterval ci = mean_interval(v);
  row.verdict = ci.lo > 1 ? "consistent" : ci.hi < 1 ? "differs" : "unresolved";
  return row;
}

// Two sides' samples at their last common generation, with their test.
struct Pair {
  Side a, b;
  int generation = -1;
  std::vector<double> va, vb;
  MannWhitney mw;
};

Pair pair_of(const Results& results, const Side& a, const Side& b, const Value& value) {
  Pair p{a, b, common_generation(results, a, b), {}, {}, {}};
  p.va = values_at(results, a, p.generation, value);
  p.vb = values_at(results, b, p.generation, value);
  p.mw = mann_whitney(p.va, p.vb);
  return p;
}

std::vector<std::string> envs_of(const Pair& p) {
  return p.a.env == p.b.env ? std::vector<std::string>{p.a.env} : std::vector<std::string>{p.a.env, p.b.env};
}

ClaimRow pair_row(const std::string& claim, const std::string& paper, const Pair& p, int digits,
                  const std::string& rule) {
  ClaimRow row{claim,
               paper,
               side_label(p.a, p.b) + ": " + interval_text(p.va, digits) + "; " + side_label(p.b, p.a) + ": " +
                   interval_text(p.vb, digits),
               std::to_string(p.va.size()) + ", " + std::to_string(p.vb.size()),
               p.generation,
               p.va.empty() || p.vb.empty() ? "" : test_text(p.mw),
               rule,
               precondition({&p.va, &p.vb}, p.generation),
               envs_of(p)};
  return row;
}

// "a higher than b" (sign +1) or "a lower than b" (−1): the Mann–Whitney rule.
ClaimRow direction_row(const std::string& claim, const std::string& paper, const Pair& p, int sign, int digits) {
  const std::string way = sign > 0 ? "higher" : "lower";
  ClaimRow row = pair_row(claim, paper, p, digits,
                          "two-sided Mann\u2013Whitney U at the last common generation: consistent when p < 0.05 and " +
                              side_label(p.a, p.b) + " is " + way +
                              ", differs when p < 0.05 the other way, "
                              "else unresolved");
  if (!row.verdict.empty()) return row;
  row.verdict = p.mw.p >= kAlpha ? "unresolved" : p.mw.sign == sign ? "consistent" : "differs";
  return row;
}

// "similar": the ratio of the means within [2/3, 3/2] and no significant difference.
ClaimRow similar_row(const std::string& claim, const Pair& p, int digits) {
  ClaimRow row = pair_row(claim, "similar", p, digits,
                          "consistent when the ratio of the means is within [2/3, 3/2] and the Mann\u2013Whitney p "
                          "\u2265 0.05, differs when p < 0.05, else unresolved");
  if (row.verdict.empty()) {
    const double ratio = mean_interval(p.va).mean / mean_interval(p.vb).mean;
    row.verdict = p.mw.p < kAlpha ? "differs" : ratio >= 2.0 / 3 && ratio <= 1.5 ? "consistent" : "unresolved";
  }
  return row;
}

// "a about half of b": the ratio of the means' interval against [0.35, 0.65].
ClaimRow half_row(const std::string& claim, const Pair& p) {
  ClaimRow row{claim,
               "\u2248 0.5 (ratio)",
               "no data",
               std::to_string(p.va.size()) + ", " + std::to_string(p.vb.size()),
               p.generation,
               "",
               "consistent when the 95 % interval of the ratio of the means (delta method) overlaps [0.35, 0.65], "
               "else differs",
               precondition({&p.va, &p.vb}, p.generation),
               envs_of(p)};
  const RatioInterval r = ratio_interval(p.va, p.vb);
  if (r.defined) row.measured = decimals(r.ratio, 2) + " " + range_text(r.lo, r.hi, 2);
  if (!row.verdict.empty()) return row;
  row.verdict = !r.defined ? "unresolved" : r.hi >= 0.35 && r.lo <= 0.65 ? "consistent" : "differs";
  return row;
}

ClaimRow convergence_row(const Results& results) {
  const Side w{water_name(), water_name()}, g{ground_name(), ground_name()};
  Pair p{w, g, common_generation(results, w, g), {}, {}, {}};
  p.va = convergence_at(results, w, p.generation);
  p.vb = convergence_at(results, g, p.generation);
  p.mw = mann_whitney(p.va, p.vb);
  return direction_row(
      "the search in water converges earlier than on the ground (generation at which a run's best "
      "fitness first reaches 95 % of its value at the generation reached; Fig. 4, \u00a74.1)",
      "water earlier", p, -1, 1);
}

}  // namespace

int generation_reached(const Results& results, const std::string& condition, const std::string& env) {
  int reached = -1;
  for (const RunData* run : runs_of(results, {condition, env}))
    reached = reached < 0 ? run->rows.back().generation : std::min(reached, run->rows.back().generation);
  return reached;
}

std::vector<ClaimRow> check_claims(const Results& results) {
  const Side g{ground_name(), ground_name()}, w{water_name(), water_name()};
  const Side bg{both_name(), ground_name()}, bw{both_name(), water_name()};
  const auto share = [](const EnvGeneration& e) { return muscle_share(e); };
  std::vector<ClaimRow> rows;
  rows.push_back(above_one_row(results, g));
  rows.push_back(above_one_row(results, w));
  rows.push_back(
      direction_row("the multi-objective best is higher than the single-objective best on the ground "
                    "(final best fitness in ground, Fig. 4)",
                    "both > ground", pair_of(results, bg, g, best_of), +1, 3));
  rows.push_back(
      direction_row("the multi-objective best is higher than the single-objective best in water "
                    "(final best fitness in water, Fig. 4)",
                    "both > water", pair_of(results, bw, w, best_of), +1, 3));
  rows.push_back(convergence_row(results));
  rows.push_back(approx_row(results, "voxels of the best ground robot (condition ground, Fig. 5)", 110, g, voxels_of));
  rows.push_back(approx_row(results, "its dynamic (muscle) voxels", 75, g, muscle_of));
  rows.push_back(approx_row(results, "its static (bone + fat) voxels", 35, g, passive_of));
  rows.push_back(approx_row(results, "voxels of the best water robot (condition water, Fig. 6)", 60, w, voxels_of));
  rows.push_back(half_row("the best water robot is about half the best ground robot (voxels, water / ground, Fig. 6)",
                          pair_of(results, w, g, voxels_of)));
  rows.push_back(overlap_row(results, "share of dynamic voxels of the best ground robot (%, Fig. 7)", "\u2248 70 %", g,
                             share, 60, 80, 1));
  rows.push_back(overlap_row(results,
                             "in water the dynamic and static shares are similar (muscle share of the best water "
                             "robot, %, Fig. 7)",
                             "similar (\u2248 50 %)", w, share, 40, 60, 1));
  rows.push_back(
      similar_row("static-voxel counts are similar in both environments (bone + fat of the best robots "
                  "of conditions ground and water, \u00a74.1)",
                  pair_of(results, g, w, passive_of), 1));
  return rows;
}

void compare_where_in_force(std::vector<ClaimRow>& rows, const Settings& settings) {
  for (ClaimRow& row : rows) {
    const std::vector<SettingDiff> blocking = blocking_settings(settings, row.envs);
    if (blocking.empty()) continue;
    row.verdict = "not compared";
    row.rule = "the paper's setting is not in force:";
    for (std::size_t i = 0; i < blocking.size(); ++i)
      row.rule +=
          (i ? ", " : " ") + blocking[i].key + " = " + blocking[i].value + " (the paper: " + blocking[i].paper + ")";
  }
}

std::string claims_html(const std::vector<ClaimRow>& rows) {
  const RunScale paper = paper_scale();
  std::ostringstream h;
  h << "<p>Each value is taken at the generation reached: the last generation that every run of the condition has "
       "(for two conditions, the last one both have). A verdict is <b>too early</b> when a condition has fewer than "
    << kMinRunsForInterval << " runs with a value or the generation reached is below " << paper.generations / 2
    << " (half the paper's " << paper.generations
    << "); otherwise each row's rule decides. Intervals: the mean \u00b1 t(0.975, n\u22121)\u00b7sd/\u221an.</p>\n"
       "<table id=\"claims\">\n<tr><th>claim (paper)</th><th>paper</th><th>evovox: mean [95 % interval]</th>"
       "<th>runs</th><th>generation reached</th><th>test</th><th>verdict</th><th>rule</th></tr>\n";
  for (const ClaimRow& r : rows)
    h << "<tr><td class=\"l\">" << html_escape(r.claim) << "</td><td class=\"l\">" << html_escape(r.paper)
      << "</td><td class=\"l\">" << html_escape(r.measured) << "</td><td>" << html_escape(r.runs) << "</td><td>"
      << (r.generation < 0 ? std::string("") : std::to_string(r.generation)) << "</td><td class=\"l\">"
      << html_escape(r.test) << "</td><td class=\"l\">" << html_escape(r.verdict) << "</td><td class=\"l\">"
      << html_escape(r.rule) << "</td></tr>\n";
  h << "</table>\n";
  return h.str();
}

namespace {

// A table cell: a '|' would end it early, a line break the row.
std::string markdown_cell(std::string text) {
  for (std::size_t at = 0; (at = text.find_first_of("|\n", at)) != std::string::npos; at += 2) {
    text.replace(at, 1, text[at] == '|' ? "\\|" : " ");
  }
  return text;
}

}  // namespace

std::string claims_markdown(const std::vector<ClaimRow>& rows) {
  std::ostringstream m;
  m << "| claim (paper) | paper | evovox: mean [95 % interval] | runs | generation reached | test | verdict |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const ClaimRow& r : rows) {
    m << "| " << markdown_cell(r.claim) << " | " << markdown_cell(r.paper) << " | " << markdown_cell(r.measured)
      << " | " << markdown_cell(r.runs) << " | " << (r.generation < 0 ? std::string() : std::to_string(r.generation))
      << " | " << markdown_cell(r.test) << " | " << markdown_cell(r.verdict) << " |\n";
  }
  return m.str();
}

}  // namespace evovox::report
