// Launching a campaign outside any MPI job: one process, which reports, reads the campaign as
// given (its errors unchanged) and runs it as run_campaign does.
#include <gfo/campaign/launch.hpp>

#include <gtest/gtest.h>

#include <cstdlib>

#include <gfo/campaign/campaign_file.hpp>
#include "tests/campaign/untimed_trials.hpp"
#include "tests/temporary_directory.hpp"

namespace gfo::campaign {
namespace {

using gfo::campaign::testing::untimed;
using TempDir = gfo::testing::TemporaryDirectory;

const char* kCampaign = R"(name = "launched"
budget = 800
repetitions = 2
problems = ["robot-apr20-case1", "branin"]
solvers = ["mc", "ga"]
targets = [500, 100]
)";

// What an MPI launcher sets; a test run under mpirun would not be outside a job.
bool started_by_a_launcher() {
  for (const char* variable :
       {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK", "SLURM_STEP_NUM_TASKS"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

TEST(Launch, WithoutALauncherTheJobIsThisProcessAlone) {
  if (started_by_a_launcher()) GTEST_SKIP() << "run by an MPI launcher";
  const Job job;
  EXPECT_FALSE(job.under_mpi());
  EXPECT_TRUE(job.reporting());
  EXPECT_EQ(job.ranks(), 1);
}

TEST(Launch, ReadingOutsideMpiPassesTheCampaignAndItsErrorsThrough) {
  if (started_by_a_launcher()) GTEST_SKIP() << "run by an MPI launcher";
  const Job job;
  const CampaignSpec spec = job.read([] { return parse_campaign(kCampaign, "launched.toml"); });
  EXPECT_EQ(spec.name, "launched");
  EXPECT_THROW(job.read([] { return parse_campaign("budget = 0", "bad.toml"); }),
               CampaignFileError);
}

TEST(Launch, RunsLocallyAsRunCampaignDoes) {
  if (started_by_a_launcher()) GTEST_SKIP() << "run by an MPI launcher";
  TempDir launched("launched"), direct("direct");
  const CampaignSpec spec = parse_campaign(kCampaign, "launched.toml");
  RunnerOptions options;
  options.jobs = 2;
  std::size_t updates = 0;
  options.progress = [&updates](const ProgressUpdate&) { ++updates; };
  options.out_dir = launched.path;
  const Job job;
  const CampaignRun run = launch(job, spec, options);
  options.out_dir = direct.path;
  const CampaignRun reference = run_campaign(spec, options);
  ASSERT_TRUE(run.complete);
  EXPECT_EQ(run.results.trials.size(), 8u);
  EXPECT_EQ(untimed(run.results.trials), untimed(reference.results.trials));
  // One update before the first trial and one per trial, in each of the two runs.
  EXPECT_EQ(updates, 2 * (1 + 8u));
  EXPECT_FALSE(run.results.trials.front().rank.has_value());
  EXPECT_TRUE(std::filesystem::exists(launched.path / "results.json"));
}

}  // namespace
}  // namespace gfo::campaign
