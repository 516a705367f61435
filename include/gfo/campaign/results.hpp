// The in-memory form of a result set (DIR/results.json, format "gfobench-results/1", described
// in results/README.md), with loading and atomic saving. compare, report and history read
// result sets through load_results.
//
// Contract:
// - A Trial is a gfo::RunResult plus its place in the campaign. In JSON, "solver" is the
//   label (unique in the campaign) and "solver_id" the registry id; in memory run.solver_id is the
//   registry id, as gfo::solve sets it.
// - evaluations_to_target has one entry per target of the trial's problem, in the campaign's
//   order: the first evaluation at which best_f <= target, or nullopt (null) if never.
// - "host", "rank", "block" (per trial), "machines" and "conditions" (per result set) are
//   optional on read. A trial's block is the index of the conditions block (conditions.hpp)
//   open when it started; like its times it differs between two runs of one campaign.
// - save_results_atomically writes a temporary file beside the destination and renames it,
//   so a reader never sees half a file and a crash leaves the previous file intact.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/campaign/campaign_spec.hpp>
#include <gfo/campaign/conditions.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo::campaign {

inline constexpr std::string_view kResultsFormat = "gfobench-results/1";

struct TargetHit {
  double target = 0.0;
  std::optional<std::uint64_t> evaluations;  // nullopt: never reached
};

struct Trial {
  RunResult run;  // run.solver_id is the registry id
  std::string label;
  std::string solver_id;
  std::uint64_t repetition = 0;
  std::vector<TargetHit> evaluations_to_target;
  // Where it ran (optional in JSON: result sets written before these fields lack them): the
  // host's name, and the MPI rank when the campaign ran under mpirun or srun.
  std::optional<std::string> host;
  std::optional<int> rank;
  std::optional<std::size_t> block;  // the conditions block open when the trial started

  const std::string& problem() const { return run.problem; }
};

struct ResultSet {
  nlohmann::json machine = nlohmann::json::object();
  // One description per host that ran trials (machine.hpp's host_description), since timings
  // from different machines are not comparable; empty for result sets written without it.
  std::vector<nlohmann::json> machines;
  CampaignSpec campaign;
  std::vector<Trial> trials;
  // What the machine was doing while the trials ran; empty for result sets written without it.
  Conditions conditions;
};

// One trial object of results.json / journal.jsonl, and back. trial_from_json throws
// std::invalid_argument naming the missing or malformed field.
nlohmann::json to_json(const Trial& trial);
Trial trial_from_json(const nlohmann::json& json);

// Throws std::invalid_argument saying what in `trial` breaks the rules load_results checks of a
// trial (below), against `campaign`: a journal's lines are read by them too.
void check_trial_consistency(const Trial& trial, const CampaignSpec& campaign);

nlohmann::json to_json(const ResultSet& results);
// `source` names the input in error messages.
ResultSet result_set_from_json(const nlohmann::json& json, const std::string& source);

// Reads a result set: a file, or a folder meaning FOLDER/results.json. Throws
// std::runtime_error naming the file and what is wrong with it (missing, not JSON, wrong
// format tag, a malformed field with the trial's index).
//
// result_set_from_json (and so load_results) also checks that the set is consistent, and
// names the trial (index, problem, solver, seed, repetition) and what was expected otherwise:
// - the campaign's name is not empty; its targets are finite, under non-empty problem ids;
// - per trial: evaluations <= budget <= the campaign's budget (without budget_per_dimension);
// wall_seconds, cpu_seconds and
//   objective_seconds finite and >= 0; best_f not NaN; trace evaluations increasing within
//   1..evaluations and its best_f non-increasing (best so far); evaluations_to_target finite
//   targets, each hit within 1..evaluations or null;
// - no two trials with the same (problem, solver label, seed, repetition).
ResultSet load_results(const std::filesystem::path& file_or_dir);

// Writes `results` as JSON to `file` atomically (see the contract). Throws std::runtime_error
// naming the file when it cannot be written.
void save_results_atomically(const ResultSet& results, const std::filesystem::path& file);

}  // namespace gfo::campaign
