#include <gfo/campaign/launch.hpp>

#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <utility>

#if GFO_HAVE_MPI
#include <gfo/campaign/mpi_runner.hpp>
#endif

namespace gfo::campaign {

#if GFO_HAVE_MPI

// Under mpirun or srun: rank 0 owns the output folder, the others run trials it hands out.
Job::Job() {
  if (mpi::launched_by_mpi()) session_ = std::make_shared<mpi::Session>();
}

int Job::ranks() const {
  return session_ ? session_->size() : 1;
}

bool Job::reporting() const {
  return !session_ || session_->rank() == 0;
}

CampaignSpec Job::read(const std::function<CampaignSpec()>& read_spec) const {
  if (!session_) return read_spec();
  CampaignSpec spec;
  std::optional<std::string> error;
  try {
    spec = read_spec();
  } catch (const std::exception& failure) {
    error = failure.what();
  }
  if (const auto first = mpi::first_error(*session_, error)) {
    if (reporting()) throw LaunchError(*first);
    throw FailedElsewhere(*first);
  }
  return spec;
}

CampaignRun launch(const Job& job, CampaignSpec spec, const RunnerOptions& options) {
  if (!job.under_mpi()) return run_campaign(std::move(spec), options);
  RunnerOptions reported = options;
  if (!job.reporting()) {
    reported.progress = nullptr;
    reported.warning = nullptr;
  }
  return mpi::run_campaign_mpi(*job.session_, std::move(spec), reported);
}

#else

namespace {

struct LauncherRank {
  long rank;
  long size;
};

// The rank and size an MPI launcher gave this process, from its environment (for a gfobench
// built without MPI, which cannot ask MPI); nullopt when no launcher started it.
std::optional<LauncherRank> launcher_rank() {
  for (const auto& [rank, size] :
       {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
        std::pair{"PMI_RANK", "PMI_SIZE"}, std::pair{"SLURM_PROCID", "SLURM_STEP_NUM_TASKS"}})
    if (std::getenv(rank) != nullptr && std::getenv(size) != nullptr)
      return LauncherRank{std::atol(std::getenv(rank)), std::atol(std::getenv(size))};
  return std::nullopt;
}

}  // namespace

Job::Job() {
  if (const auto launcher = launcher_rank(); launcher && launcher->size > 1) {
    if (launcher->rank != 0) throw FailedElsewhere("not rank 0 of a gfobench without MPI");
    throw LaunchError(
        "this gfobench was built without MPI, so its " + std::to_string(launcher->size) +
        " ranks cannot share one campaign; run it without mpirun/srun, or build it where "
        "MPI is found (libopenmpi-dev; CMake option GFO_WITH_MPI)");
  }
}

int Job::ranks() const {
  return 1;
}

bool Job::reporting() const {
  return true;
}

CampaignSpec Job::read(const std::function<CampaignSpec()>& read_spec) const {
  return read_spec();
}

CampaignRun launch(const Job&, CampaignSpec spec, const RunnerOptions& options) {
  return run_campaign(std::move(spec), options);
}

#endif

}  // namespace gfo::campaign
