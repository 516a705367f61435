// Running a campaign where the program was started: in this process, or across the ranks of
// the MPI job that started it (mpirun, srun), so that a program need not know which.
//
// Contract:
// - Job() starts MPI (mpi_runner.hpp's Session) when an MPI launcher started this process and
//   gfobench was built with MPI. A gfobench without MPI started as one of several ranks throws
//   LaunchError on rank 0 (saying so) and FailedElsewhere on the others, which cannot share one
//   campaign; as the only rank, it runs locally.
// - Job::read runs `read_spec` on every rank; when it throws on some rank, the error of the lowest
//   such rank is thrown on rank 0 as LaunchError and as FailedElsewhere on the others, so that
//   every rank fails and one reports why. Outside MPI, read_spec's exception passes unchanged.
// - launch runs the campaign with run_campaign (runner.hpp), or under MPI with run_campaign_mpi,
//   whose errors on ranks other than 0 are FailedElsewhere. Only the reporting process (rank 0,
//   or the only one) uses options.progress and options.warning.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>

#include <gfo/campaign/runner.hpp>

namespace gfo::campaign {

namespace mpi {
class Session;
}

// A problem with the campaign or the launch, for the reporting process to report.
struct LaunchError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Thrown on ranks other than 0 when the campaign failed; rank 0 reports why.
struct FailedElsewhere : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The processes that run a campaign: this one, or every rank of the MPI job that started it.
class Job {
 public:
  Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  bool under_mpi() const { return session_ != nullptr; }
  int ranks() const;
  // Rank 0, or the only process: it owns the output folder and reports.
  bool reporting() const;

  CampaignSpec read(const std::function<CampaignSpec()>& read_spec) const;

 private:
  friend CampaignRun launch(const Job& job, CampaignSpec spec, const RunnerOptions& options);
  // Shared rather than unique: its deleter is bound where it is made, so a build without MPI,
  // which never makes one, needs no definition of Session.
  std::shared_ptr<mpi::Session> session_;
};

CampaignRun launch(const Job& job, CampaignSpec spec, const RunnerOptions& options);

}  // namespace gfo::campaign
