// The paper's claims (docs/model.md §7) set against a results folder (docs/report.md, "The paper's
// claims"): for each, the paper's number, evovox's mean and 95 % interval, the runs, the generation
// reached, the test where one applies and a verdict by the rule the row states.
#pragma once
#include <string>
#include <vector>

#include "report/results_reader.h"
#include "report/settings.h"

namespace evovox::report {

struct ClaimRow {
  std::string claim;              // what the paper says, and which conditions are compared
  std::string paper;              // the paper's number or direction
  std::string measured;           // evovox: mean [95 % interval] (per condition where two are compared)
  std::string runs;               // runs with a value (per condition where two)
  int generation = -1;            // the generation reached (the last one every run has); -1: no run
  std::string test;               // the Mann–Whitney U and p where the rule uses it, else ""
  std::string rule;               // when the row is "consistent"
  std::string verdict;            // consistent, differs, unresolved, too early, no data, or not compared
  std::vector<std::string> envs;  // the environments the claim is about
};

// The generation reached of `condition` in `env`: the last generation every run of the condition
// with that environment and a completed generation has; -1 if no such run.
int generation_reached(const Results& results, const std::string& condition, const std::string& env);

// The rows in the order of docs/report.md's table.
std::vector<ClaimRow> check_claims(const Results& results);

// Each row whose environments have a setting other than the paper's (blocking_settings) becomes
// "not compared", its rule naming those settings.
void compare_where_in_force(std::vector<ClaimRow>& rows, const Settings& settings);

// The table of claims as HTML (id "claims"), with the rule for "too early" above it.
std::string claims_html(const std::vector<ClaimRow>& rows);
// The same table as Markdown (report/claims.md), for a page such as docs/reproduction.md.
std::string claims_markdown(const std::vector<ClaimRow>& rows);

}  // namespace evovox::report
