#include "report/results_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "base/error.h"
#include "develop/materials.h"
#include "experiment/condition.h"
#include "io/text_file.h"

namespace evovox::report {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double number(const std::string& text, const std::string& file, int line, const std::string& column) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  // from_chars reads "nan" and "inf", which evovox never writes: an empty cell is a missing value.
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw InputError(file + ":" + std::to_string(line) + ": column '" + column +
                     "': expected a finite number or nothing, got '" + text + "'");
  return value;
}

// The paper's conditions in their order (experiment/condition.h), then any other name.
int condition_rank(const std::string& c) {
  const std::vector<experiment::Condition> paper = experiment::paper_conditions();
  return static_cast<int>(
      std::find_if(paper.begin(), paper.end(), [&c](const experiment::Condition& p) { return p.name == c; }) -
      paper.begin());
}

}  // namespace

int RunData::env_index(const std::string& env) const {
  const auto it = std::find(envs.begin(), envs.end(), env);
  return it == envs.end() ? -1 : static_cast<int>(it - envs.begin());
}

std::vector<std::string> Results::environments() const {
  std::vector<std::string> out;
  for (const RunData& r : runs)
    for (const std::string& e : r.envs)
      if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  std::stable_sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return std::min(condition_rank(a), 2) < std::min(condition_rank(b), 2);
  });
  return out;
}

RunData read_run(const std::string& run_dir, const std::string& condition, int index) {
  RunData run;
  run.condition = condition;
  run.index = index;
  run.path = run_dir;
  const std::string file = (fs::path(run_dir) / "generations.csv").string();
  const std::string text = io::read_text_file(file, "the results file");

  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));  // a last line without '\n' is incomplete
  if (lines.empty()) throw InputError(file + ": empty (expected a header line)");
  for (std::string& l : lines)
    if (!l.empty() && l.back() == '\r') l.pop_back();

  const std::vector<std::string> header = split(lines[0]);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = static_cast<int>(i);
  const auto need = [&](const std::string& name) {
    const auto it = col.find(name);
    if (it == col.end()) throw InputError(file + ": missing column '" + name + "'");
    return it->second;
  };
  const int gen_col = need("generation");
  const int population_col = col.count("population") ? col["population"] : -1;
  for (const std::string& h : header)
    if (h.rfind("mean_", 0) == 0) run.envs.push_back(h.substr(5));
  if (run.envs.empty()) throw InputError(file + ": no 'mean_<environment>' column");

  struct EnvCols {
    int best, mean;
    std::array<int, std::tuple_size_v<Counts>> counts;
  };
  static const std::vector<std::string> kTraits = develop::body_traits();
  std::vector<EnvCols> env_cols;
  for (const std::string& e : run.envs) {
    EnvCols c{};
    c.best = need("best_" + e);
    c.mean = need("mean_" + e);
    for (std::size_t t = 0; t < c.counts.size(); ++t) c.counts[t] = need("best_" + e + "_" + kTraits[t]);
    env_cols.push_back(c);
  }

  for (std::size_t li = 1; li < lines.size(); ++li) {
    if (lines[li].empty()) continue;
    const int line_no = static_cast<int>(li) + 1;
    const std::vector<std::string> cells = split(lines[li]);
    if (cells.size() != header.size())
      throw InputError(file + ":" + std::to_string(line_no) + ": expected " + std::to_string(header.size()) +
                       " fields, got " + std::to_string(cells.size()));
    GenerationRow row;
    const double g = number(cells[gen_col], file, line_no, "generation");
    if (!std::isfinite(g) || g < 0 || g != std::floor(g))
      throw InputError(file + ":" + std::to_string(line_no) + ": column 'generation': expected a whole number >= 0");
    row.generation = static_cast<int>(g);
    row.population = population_col < 0 ? std::nan("") : number(cells[population_col], file, line_no, "population");
    if (!run.rows.empty() && row.generation <= run.rows.back().generation)
      throw InputError(file + ":" + std::to_string(line_no) + ": generation " + std::to_string(row.generation) +
                       " after generation " + std::to_string(run.rows.back().generation) +
                       " (expected one row per generation, in order)");
    for (std::size_t e = 0; e < run.envs.size(); ++e) {
      EnvGeneration eg;
      eg.best = number(cells[env_cols[e].best], file, line_no, header[env_cols[e].best]);
      eg.mean = number(cells[env_cols[e].mean], file, line_no, header[env_cols[e].mean]);
      for (std::size_t t = 0; t < eg.counts.size(); ++t)
        eg.counts[t] = number(cells[env_cols[e].counts[t]], file, line_no, header[env_cols[e].counts[t]]);
      row.env.push_back(eg);
    }
    run.rows.push_back(std::move(row));
  }
  return run;
}

Results read_results(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such results folder");
  Results results;
  results.dir = dir;
  std::vector<std::string> conditions;
  for (const fs::directory_entry& c : fs::directory_iterator(dir)) {
    if (!c.is_directory() || c.path().filename() == "report") continue;
    std::vector<std::pair<int, std::string>> runs;
    for (const fs::directory_entry& r : fs::directory_iterator(c.path())) {
      const std::string name = r.path().filename().string();
      if (!r.is_directory() || name.rfind("run-", 0) != 0 || name.size() <= 4) continue;
      if (!std::all_of(name.begin() + 4, name.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) continue;
      if (!fs::exists(r.path() / "generations.csv")) continue;
      runs.emplace_back(std::stoi(name.substr(4)), r.path().string());
    }
    if (runs.empty()) continue;
    std::sort(runs.begin(), runs.end());
    const std::string condition = c.path().filename().string();
    conditions.push_back(condition);
    for (const auto& [index, path] : runs) results.runs.push_back(read_run(path, condition, index));
  }
  if (results.runs.empty())
    throw InputError(dir + ": no runs found (expected " + dir + "/<condition>/run-NNN/generations.csv)");
  std::sort(conditions.begin(), conditions.end(), [](const std::string& a, const std::string& b) {
    return condition_rank(a) != condition_rank(b) ? condition_rank(a) < condition_rank(b) : a < b;
  });
  results.conditions = conditions;
  std::stable_sort(results.runs.begin(), results.runs.end(), [&](const RunData& a, const RunData& b) {
    const auto ia = std::find(conditions.begin(), conditions.end(), a.condition) - conditions.begin();
    const auto ib = std::find(conditions.begin(), conditions.end(), b.condition) - conditions.begin();
    return ia != ib ? ia < ib : a.index < b.index;
  });
  return results;
}

bool keep_up_to(Results& results, int last) {
  bool cut = false;
  for (RunData& run : results.runs) {
    const auto later = std::find_if(run.rows.begin(), run.rows.end(),
                                    [last](const GenerationRow& row) { return row.generation > last; });
    cut = cut || later != run.rows.end();
    run.rows.erase(later, run.rows.end());
  }
  return cut;
}

std::string best_robot_path(const RunData& run, const std::string& env, int generation) {
  for (int g = generation; g >= 0; --g) {
    char name[32];
    std::snprintf(name, sizeof name, "gen-%04d.json", g);
    const fs::path p = fs::path(run.path) / "best" / env / name;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

}  // namespace evovox::report
