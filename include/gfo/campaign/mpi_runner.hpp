// Running a campaign across the ranks of an MPI job (mpirun -np N, srun), with dynamic
// scheduling. Built only when MPI is found (GFO_HAVE_MPI; CMake option GFO_WITH_MPI).
//
// Contract:
// - Rank 0 alone owns OUT: it runs run_campaign (runner.hpp), so the output-folder lock, the
//   journal, resume and the result files are exactly those of a run in one process. Besides its
//   own `jobs` threads, run_campaign gets one remote slot per thread of every other rank; a
//   slot takes the next trial from the shared counter when it is free (dynamic scheduling),
//   sends its index to its rank and waits for the trial back, as its journal line (results.hpp's
//   to_json); rank 0 checks that the line is the trial it asked for and journals it.
// - Every other rank builds the same campaign, runs the trials it is sent on its `jobs` threads
//   and returns when rank 0 says the campaign ended. A trial's result depends on the campaign
//   alone (its seed is derived from it), so results are the same whatever N and jobs.
// - Before any trial, every rank checks the campaign (build_checked_solvers) and compares the
//   campaign's identity and the executable's fingerprint with rank 0's; the first problem, by
//   rank, is thrown on rank 0 (std::invalid_argument) and as FailedElsewhere on the others.
//   An error on rank 0 later on (OUT locked, another campaign's journal, a failed trial) is
//   thrown on rank 0 and as FailedElsewhere on the others, so that every rank exits non-zero
//   and only rank 0 reports it.
// - Each trial records the host and rank that ran it; results.json's "machines" lists every
//   rank's host_description (machine.hpp).
// - MPI is only ever called from the thread that created the Session (MPI_THREAD_FUNNELED).
//   Waiting for messages polls (MPI_Iprobe and a short sleep) rather than blocking in MPI,
//   whose blocking calls spin and would take a core from the trials.
// - A rank that dies (a crash in a trial) ends the whole job: MPI's launcher kills the other
//   ranks. Rank 0 journals every trial as it comes back, so every trial finished before that is
//   kept, and rerunning the same command (any N, or without MPI) resumes.
#pragma once

#include <optional>
#include <string>

#include <gfo/campaign/launch.hpp>
#include <gfo/campaign/runner.hpp>

namespace gfo::campaign::mpi {

// True when an MPI launcher started this process: Open MPI's mpirun (OMPI_COMM_WORLD_SIZE),
// Slurm's srun or MPICH with PMI (PMI_SIZE), or PMIx (PMIX_RANK).
bool launched_by_mpi();

// MPI_Init_thread (MPI_THREAD_FUNNELED) on construction, MPI_Finalize on destruction.
class Session {
 public:
  Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  ~Session();
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

// Thrown on ranks other than 0 when the campaign failed; rank 0 reports why.
using campaign::FailedElsewhere;

// Collective: on every rank, the error of the lowest rank whose `error` is set (prefixed with
// that rank and its host when it is not rank 0), or nullopt when no rank has one.
std::optional<std::string> first_error(const Session& session,
                                       const std::optional<std::string>& error);

// Collective: runs `spec` across every rank of `session` (see the contract). On rank 0 it
// returns what run_campaign returns; options.progress, warning and stop are used there only.
// On the others it returns a CampaignRun whose `complete` is rank 0's, with no results.
CampaignRun run_campaign_mpi(const Session& session, CampaignSpec spec,
                             const RunnerOptions& options);

}  // namespace gfo::campaign::mpi
