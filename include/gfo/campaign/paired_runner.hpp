// Two builds of gfobench on the same trials, interleaved: the runner behind
// `gfobench compare-builds`.
//
// Contract:
// - Each of `jobs` slots starts one worker process of each program (`PROGRAM trial-worker
//   [CAMPAIGN]`, run_trial_worker below), both pinned to the same core (slot k on core
//   k mod the cores this process may use). A slot takes the next trial from a shared counter and
//   has both workers run it back to back, OLD then NEW on its even turns and NEW then OLD on
//   its odd ones (ABBA), so that a change of the machine's speed or load falls on both alike.
// - Each worker checks the campaign as `gfobench run` does and answers with its machine
//   description first; the two must describe the same campaign (identity_json) or the run
//   throws std::runtime_error naming both programs. A worker that dies or answers garbage
//   throws std::runtime_error naming its program and the trial.
// - The trials are those `gfobench run` would run (run_trial: the same seeds, budgets and
//   targets), returned in the campaign's order; old_first[i] says which build ran trial i first.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <gfo/campaign/results.hpp>

namespace gfo::campaign {

struct PairedRunOptions {
  std::filesystem::path old_program, new_program;
  std::string campaign_file;  // empty: the built-in default campaign
  unsigned jobs = 0;          // slots; 0: the number of cores
  // Called (under a lock) after each trial pair, with pairs done and the total.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct PairedRun {
  ResultSet old_results, new_results;
  std::vector<bool> old_first;  // per trial, in the campaign's order
};

PairedRun run_paired(const CampaignSpec& spec, const PairedRunOptions& options);

// The worker's side: reads trial indices of `spec`, one a line, from `in`, and writes each
// trial as one JSON line (results.hpp's to_json) to `out`, flushed; the first line written is
// {"machine": machine_info(), "campaign": identity_json(spec)}. A bad index gets
// {"error": "..."}; the loop ends at the end of `in`.
void run_trial_worker(CampaignSpec spec, std::istream& in, std::ostream& out);

}  // namespace gfo::campaign
