// What a campaign is: problems x solvers x repetitions at one budget, with targets per problem.
// The in-memory form of a campaign file (campaign_file.hpp reads TOML into it) and of the
// "campaign" object of results.json (see results/README.md for the format).
//
// Contract:
// - Trials are enumerated in a fixed order: problem, then solver, then repetition, each as
//   listed. That order is the order of results.json whatever the number of jobs.
// - Each trial's seed is derive_seed over (campaign seed, problem id, solver label,
//   repetition); it depends on nothing else, so adding a solver changes no other trial.
// - Two campaigns are the same experiment (resume is allowed) when identity_json() is equal:
//   everything except where the campaign came from and how many jobs ran it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/common/parameters.hpp>

namespace gfo::campaign {

struct SolverEntry {
  std::string label;     // unique within the campaign; names the solver in results
  std::string id;        // registry id (gfo::make_solver)
  ParameterMap options;  // as given; results.json records the resolved options
};

// A benchmark suite named by a campaign file instead of a list of problem ids (campaign_file.hpp):
// the problems are every (function, dimension, instance) of it, dimension-major, then
// function, then instance, as COCO orders its suites. Only COCO's "bbob" is known.
struct SuiteSpec {
  std::string name;                      // "bbob"
  std::vector<int> functions;            // 1..24, ascending
  std::vector<std::size_t> dimensions;   // ascending
  std::vector<std::uint64_t> instances;  // ascending

  // The problem ids: "bbob-fF-D:instance=K".
  std::vector<std::string> problem_ids() const;
};

// COCO's 51 target precisions: 10^k for k = 2, 1.8, ..., -8 (descending), each the double
// nearest to the decimal value.
const std::vector<double>& coco_target_precisions();

struct CampaignSpec {
  std::string name;
  std::string file = "built-in default";  // where it was read from
  std::uint64_t seed = 1;                 // campaign seed
  std::uint64_t budget = 10000;           // evaluations per trial (with budget_per_dimension:
                                          // the largest trial's)
  // When set, a trial's budget is this times its problem's dimension (COCO's protocol).
  std::optional<std::uint64_t> budget_per_dimension;
  // A merge of parts run under COCO's protocol with budgets per dimension of their own (20-D at
  // 2e4 * D beside 1e5 * D below): each dimension's trial budget; empty otherwise.
  std::map<std::size_t, std::uint64_t> budget_by_dimension;
  std::optional<SuiteSpec> suite;          // where the problems came from, when a suite
  std::vector<std::uint64_t> repetitions;  // the `seeds` list, or 1..repetitions
  std::vector<std::string> problems;
  std::vector<SolverEntry> solvers;
  std::map<std::string, std::vector<double>> targets;  // per problem, descending
  // Relative targets: when not empty, every problem's targets are f_opt + each of these
  // (descending, > 0), f_opt being its best known value; `targets` holds the sums.
  std::vector<double> target_precisions;
  // When set, a trial ends once its best value reaches its problem's smallest target, as in
  // COCO's experiments: what comes after is not measured by any target.
  bool stop_at_final_target = false;
  std::optional<double> max_wall_seconds;  // per trial
  std::size_t record_points = 0;           // sampled points kept per trial
  unsigned jobs = 0;                       // threads used (recorded only)

  std::size_t trial_count() const { return problems.size() * solvers.size() * repetitions.size(); }
};

// One trial's coordinates, in the fixed order of the contract.
struct TrialKey {
  std::size_t problem_index = 0;
  std::size_t solver_index = 0;
  std::size_t repetition_index = 0;
};
TrialKey trial_key(const CampaignSpec& spec, std::size_t trial_index);

// The budget of a trial on a problem of `dimension` variables: its budget_by_dimension when
// listed there, else budget_per_dimension * dimension when set, else budget.
std::uint64_t trial_budget(const CampaignSpec& spec, std::size_t dimension);

// The budget in words, for reports: "10000 evaluations per trial", "1000 x D evaluations per
// trial (the largest 5000)", or per dimension for a merged split ("2-D 200000, 20-D 400000
// evaluations per trial").
std::string budget_description(const CampaignSpec& spec);

std::uint64_t trial_seed(std::uint64_t campaign_seed, const std::string& problem,
                         const std::string& solver_label, std::uint64_t repetition);

// The "campaign" object of results.json, and back; budget_per_dimension, budget_by_dimension,
// suite, target_precisions and stop_at_final_target are written only when set (a campaign without
// them reads and writes as before they existed). from_json throws std::invalid_argument naming the
// field that is missing or of the wrong type.
nlohmann::json to_json(const CampaignSpec& spec);
CampaignSpec campaign_from_json(const nlohmann::json& json);

// to_json without `file` and `jobs`: equal for the same experiment (see the contract).
nlohmann::json identity_json(const CampaignSpec& spec);

}  // namespace gfo::campaign
