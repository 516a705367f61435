// Campaign files (TOML) and the built-in default campaign.
//
// A campaign file:
//   name = "robot-apr20"              # optional, defaults to the file's stem; names out/<name>
//   budget = 20000                    # evaluations per trial, > 0
//   repetitions = 11                  # trials 1..11 per (problem, solver) ...
//   # seeds = [1, 2, 5]               # ... or an explicit list of repetition numbers (not both)
//   seed = 1                          # campaign seed, default 1
//   problems = ["robot-apr20-case1", "robot-apr20-case4"]
//   solvers = ["mc", { id = "ga", label = "ga-pop20", population = 20 }]
//   targets = [10, 3.15]              # for every problem, or per problem:
//   # [targets]
//   # "robot-apr20-case1" = [10, 3.15]
//   max_wall_seconds = 60             # optional, per trial
//   record_points = 0                 # optional, sampled points kept per trial
// A solver is an id, or a table with `id`, an optional `label` (default: the id) and the
// solver's options; option values may be strings, numbers or booleans and are handed to
// gfo::make_solver as text. The same id may appear under several labels; labels are unique.
// Targets are sorted in descending order (easiest first).
//
// COCO's protocol (see the README's BBOB section):
//   budget_per_dimension = 1000       # instead of budget: 1000 * D evaluations per trial
//   # budget_by_dimension = { 2 = 2000, 20 = 400000 }  # or each dimension's trial budget (as a
//                                     # merge of parts at budgets per dimension of their own
//                                     # has them); one for every dimension of the problems
//   [suite]                           # instead of problems: every (function, D, instance)
//   name = "bbob"                     # the one suite known: COCO's 24 noiseless functions
//   functions = [1, 2, 15]            # default 1..24
//   dimensions = [2, 5]               # default COCO's 2, 3, 5, 10, 20, 40
//   instances = [1, 2, 3]             # default 1..15
//   targets = "bbob"                  # COCO's 51 targets f_opt + 10^k, k = 2, 1.8, ..., -8
//   # relative_targets = [1e2, 1e-8]  # or distances above f_opt of one's own (not both)
//   stop_at_final_target = true       # end a trial at its smallest target: the default with
//                                     # targets = "bbob" (COCO's way), false otherwise
// Relative targets need every problem's best known value (f_opt); the campaign records the
// distances (target_precisions) and, per problem, the absolute targets f_opt + distance, which
// are what a trial's best value is compared with. A suite's problems are ordered by dimension,
// then function, then instance, and named "bbob-fF-D:instance=K". With budget_per_dimension or
// budget_by_dimension, `budget` in results.json is the largest trial's budget.
//
// Contract: read_campaign_file and parse_campaign check everything a trial would need (each
// problem and solver is built once) and throw CampaignFileError, whose message is
// "FILE:LINE: what is wrong; what was expected", before any trial starts. Names, solver labels
// and problem ids with a control character are refused (the message names the field), as are
// campaigns above the caps below.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <gfo/campaign/campaign_spec.hpp>
#include <gfo/common/settings.hpp>

namespace gfo::campaign {

struct CampaignFileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The first control character (bytes 0x00-0x1f and 0x7f) of `text`, as "U+000A at position 3"
// (positions from 1); nullopt when there is none. Names, labels and ids must have none: they
// end up in file names, tables, plots and scripts.
std::optional<std::string> control_character(std::string_view text);

CampaignSpec read_campaign_file(const std::filesystem::path& file);
// `source` names the text in messages (a path); `default_name` is used when `name` is absent.
CampaignSpec parse_campaign(std::string_view toml_text, const std::string& source,
                            const std::string& default_name = "campaign");

// The campaign `gfobench run` runs without a file: campaigns/default.toml, compiled in (the
// four APR 20 robot cases, the solvers it lists), with file "built-in default".
CampaignSpec default_campaign();

// The campaign as a TOML campaign file that parse_campaign reads back to the same campaign.
std::string to_toml(const CampaignSpec& spec);

}  // namespace gfo::campaign
