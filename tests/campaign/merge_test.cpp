// gfobench merge: a campaign run in parts and merged is the campaign run whole (compared with
// an actual whole run, timings aside); sets that are not one experiment are refused, naming
// what differs. Also the host and rank of trials, and the warning for mixed machines.
#include <gfo/campaign/merge.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/machine.hpp>
#include <gfo/campaign/runner.hpp>
#include "tests/campaign/untimed_trials.hpp"
#include "tests/temporary_directory.hpp"

namespace gfo::campaign {
namespace {

using gfo::campaign::testing::untimed;

using TempDir = gfo::testing::TemporaryDirectory;

std::string campaign_text(const std::string& problems, const std::string& solvers,
                          const std::string& extra = "") {
  return "name = \"parts\"\nbudget = 800\nrepetitions = 2\nproblems = [" + problems +
         "]\nsolvers = [" + solvers + "]\ntargets = [10, 1]\n" + extra;
}

ResultSet run_text(const std::string& text) {
  TempDir out("merge");
  RunnerOptions options;
  options.out_dir = out.path;
  options.jobs = 2;
  CampaignRun run = run_campaign(parse_campaign(text, "merge_test.toml"), options);
  if (!run.complete) throw std::runtime_error("campaign did not complete");
  run.results.machine = machine_info();
  return run.results;
}

const std::string kProblems = R"("branin", "rastrigin-2")";
const std::string kSolvers = R"("mc", { id = "mc-reduce", label = "mcr" })";

TEST(Merge, PartsByProblemGiveTheWholeCampaign) {
  const ResultSet whole = run_text(campaign_text(kProblems, kSolvers));
  const ResultSet first = run_text(campaign_text(R"("branin")", kSolvers));
  const ResultSet second = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  const ResultSet merged = merge_results({{"first", first}, {"second", second}});
  EXPECT_EQ(merged.campaign.problems, whole.campaign.problems);
  EXPECT_EQ(identity_json(merged.campaign), identity_json(whole.campaign));
  EXPECT_EQ(untimed(merged.trials), untimed(whole.trials));
  EXPECT_EQ(merged.campaign.file, "merged: first second");
  EXPECT_FALSE(merged.machines.empty());
}

std::string suite_text(const std::string& dimensions) {
  return "name = \"suite\"\nbudget_per_dimension = 100\nrepetitions = 2\nsolvers = [\"mc\"]\n"
         "targets = \"bbob\"\n[suite]\nname = \"bbob\"\nfunctions = [1, 15]\ndimensions = [" +
         dimensions + "]\ninstances = [1, 2]\n";
}

TEST(Merge, PartsOfASuiteByDimensionGiveTheWholeSuite) {
  const ResultSet whole = run_text(suite_text("2, 3"));
  const ResultSet low = run_text(suite_text("2"));
  const ResultSet high = run_text(suite_text("3"));
  // Given high dimension first: the merged campaign still takes the suite's order.
  const ResultSet merged = merge_results({{"high", high}, {"low", low}});
  EXPECT_EQ(identity_json(merged.campaign), identity_json(whole.campaign));
  EXPECT_EQ(untimed(merged.trials), untimed(whole.trials));
}

std::string message_of(const std::vector<NamedResults>& sets) {
  try {
    merge_results(sets);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

// COCO's protocol split as it is run: the lower dimensions at one budget per variable, 3-D
// at another. The merged set gives each dimension its parts' budget; one dimension at two
// budgets is two experiments.
TEST(Merge, PartsWithBudgetsPerDimensionOfTheirOwnKeepEachDimensionsBudget) {
  const auto with_budget = [](const std::string& dimensions, int per_dimension) {
    std::string text = suite_text(dimensions);
    return text.replace(text.find("budget_per_dimension = 100"), 26,
                        "budget_per_dimension = " + std::to_string(per_dimension));
  };
  const ResultSet low = run_text(with_budget("2", 100));
  const ResultSet high = run_text(with_budget("3", 40));
  const ResultSet merged = merge_results({{"low", low}, {"high", high}});
  EXPECT_FALSE(merged.campaign.budget_per_dimension);
  EXPECT_EQ(merged.campaign.budget_by_dimension,
            (std::map<std::size_t, std::uint64_t>{{2, 200}, {3, 120}}));
  EXPECT_EQ(trial_budget(merged.campaign, 2), 200u);
  EXPECT_EQ(trial_budget(merged.campaign, 3), 120u);
  EXPECT_EQ(merged.campaign.budget, 200u);  // the largest trial's
  ASSERT_EQ(merged.trials.size(), low.trials.size() + high.trials.size());
  for (const Trial& trial : merged.trials)
    EXPECT_EQ(trial.run.budget, trial.problem().find("-2:") != std::string::npos ? 200u : 120u)
        << trial.problem();
  // Through results.json and back, and merged again with a part: the same campaign.
  EXPECT_EQ(identity_json(campaign_from_json(to_json(merged.campaign))),
            identity_json(merged.campaign));
  EXPECT_EQ(identity_json(merge_results({{"merged", merged}, {"high", high}}).campaign),
            identity_json(merged.campaign));
  // As a campaign file and back: the same campaign, each dimension at its budget.
  const std::string file = to_toml(merged.campaign);
  EXPECT_NE(file.find("budget_by_dimension = { 2 = 200, 3 = 120 }"), std::string::npos) << file;
  EXPECT_EQ(identity_json(parse_campaign(file, "merged.toml")), identity_json(merged.campaign))
      << file;

  const ResultSet other = run_text(with_budget("3", 50));
  const std::string message = message_of({{"high", high}, {"other", other}});
  EXPECT_NE(message.find("the budget of 3-D trials differs (150 against 120)"), std::string::npos)
      << message;
}

TEST(Merge, OverlappingIdenticalTrialsAreKeptOnce) {
  const ResultSet whole = run_text(campaign_text(kProblems, kSolvers));
  const ResultSet part = run_text(campaign_text(R"("rastrigin-2")", R"("mc")"));
  const ResultSet merged = merge_results({{"part", part}, {"whole", whole}});
  EXPECT_EQ(merged.trials.size(), whole.trials.size());
  // The order is that of first appearance: rastrigin-2 first, as the first set lists it.
  EXPECT_EQ(merged.campaign.problems, (std::vector<std::string>{"rastrigin-2", "branin"}));
  EXPECT_EQ(merged.trials.front().problem(), "rastrigin-2");
}

TEST(Merge, AnotherBudgetIsAnotherExperiment) {
  const ResultSet a = run_text(campaign_text(R"("branin")", kSolvers));
  ResultSet b = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  b.campaign.budget = 900;
  const std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("'budget' differs (900 against 800)"), std::string::npos) << message;
}

TEST(Merge, ATrialThatDiffersIsRefusedWithItsField) {
  const ResultSet a = run_text(campaign_text(kProblems, kSolvers));
  ResultSet b = a;
  b.trials[3].run.best_f += 1.0;
  b.trials[3].run.wall_seconds += 1.0;
  ResultSet c = a;
  c.trials[3].run.wall_seconds += 1.0;  // timings and where it ran may differ
  c.trials[3].host = "elsewhere";
  c.trials[3].rank = 7;
  EXPECT_EQ(merge_results({{"a", a}, {"c", c}}).trials.size(), a.trials.size());
  const std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("cannot merge b with a: trial mcr on branin, repetition 2 differs in "
                         "'best_f'"),
            std::string::npos)
      << message;
}

TEST(Merge, SetsThatLeaveTrialsOutAreRefused) {
  const ResultSet a = run_text(campaign_text(R"("branin")", R"("mc")"));
  const ResultSet b =
      run_text(campaign_text(R"("rastrigin-2")", R"({ id = "mc-reduce", label = "mcr" })"));
  const std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("would lack 4 trials, such as mcr on branin, repetition 1"),
            std::string::npos)
      << message;
}

TEST(Merge, OneLabelForTwoSolversIsRefused) {
  const ResultSet a = run_text(campaign_text(R"("branin")", R"({ id = "mc", label = "x" })"));
  const ResultSet b =
      run_text(campaign_text(R"("rastrigin-2")", R"({ id = "mc-reduce", label = "x" })"));
  const std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("solver 'x' differs"), std::string::npos) << message;
}

TEST(Merge, AnotherBuildIsRefused) {
  const ResultSet a = run_text(campaign_text(R"("branin")", kSolvers));
  ResultSet b = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  b.machine["executable_fingerprint"] = "0123456789abcdef";
  const std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("the build (machine.executable_fingerprint) differs"), std::string::npos)
      << message;
}

// The order of the arguments does not change the merge: parts are taken by campaign name,
// then source, in natural order, so that part2 comes before part10 as in the whole run.
TEST(Merge, TheOrderOfTheSetsGivenDoesNotMatter) {
  const ResultSet whole = run_text(campaign_text(kProblems, kSolvers));
  const ResultSet first = run_text(campaign_text(R"("branin")", kSolvers));
  const ResultSet second = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  const ResultSet forward = merge_results({{"out/part2", first}, {"out/part10", second}});
  const ResultSet backward = merge_results({{"out/part10", second}, {"out/part2", first}});
  EXPECT_EQ(backward.campaign.problems, whole.campaign.problems);
  EXPECT_EQ(untimed(backward.trials), untimed(whole.trials));
  EXPECT_EQ(untimed(backward.trials), untimed(forward.trials));
  EXPECT_EQ(backward.campaign.file, "merged: out/part2 out/part10");
  // By campaign name first: the part named "parts-2" goes first, whatever its path.
  ResultSet renamed_first = first, renamed_second = second;
  renamed_first.campaign.name = "parts-2";
  renamed_second.campaign.name = "parts-10";
  const ResultSet by_name = merge_results({{"z", renamed_second}, {"a", renamed_first}});
  EXPECT_EQ(by_name.campaign.problems, whole.campaign.problems);
  EXPECT_EQ(by_name.campaign.name, "parts-2");
}

// Without executable_fingerprint (a set written by hand or by an older gfobench), the
// compiler, its flags, the build type and the commit tell the builds apart.
TEST(Merge, AnotherBuildWithoutAFingerprintIsRefused) {
  const ResultSet a = run_text(campaign_text(R"("branin")", kSolvers));
  ResultSet b = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  b.machine.erase("executable_fingerprint");
  EXPECT_NO_THROW(merge_results({{"a", a}, {"b", b}}));
  b.machine["compiler"] = "clang 99.0.0";
  std::string message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("the build (machine.compiler) differs"), std::string::npos) << message;
  b.machine["compiler"] = a.machine.at("compiler");
  b.machine["compiler_flags"] = "-O0";
  message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("the build (machine.compiler_flags) differs"), std::string::npos)
      << message;
  b.machine.erase("compiler_flags");
  message = message_of({{"a", a}, {"b", b}});
  EXPECT_NE(message.find("the build (machine.compiler_flags) differs"), std::string::npos)
      << message;
}

// A set without "machines" still tells where it ran: the host of its "machine" block.
TEST(Merge, KeepsTheHostOfEverySet) {
  const ResultSet a = run_text(campaign_text(R"("branin")", kSolvers));
  ResultSet b = run_text(campaign_text(R"("rastrigin-2")", kSolvers));
  b.machines.clear();
  b.machine["host"] = "other";
  b.machine["cpu_model"] = "Another CPU";
  const ResultSet merged = merge_results({{"a", a}, {"b", b}});
  ASSERT_EQ(merged.machines.size(), 2u);
  EXPECT_EQ(merged.machines[1].at("host"), "other");
  EXPECT_EQ(merged.machines[1].at("cpu_model"), "Another CPU");
}

TEST(Trials, HostAndRankAreOptionalAndKept) {
  ResultSet set = run_text(campaign_text(R"("branin")", R"("mc")"));
  ASSERT_TRUE(set.trials.front().host.has_value());
  EXPECT_EQ(*set.trials.front().host, host_name());
  EXPECT_FALSE(set.trials.front().rank.has_value());  // not under MPI
  Trial trial = set.trials.front();
  trial.rank = 3;
  const Trial back = trial_from_json(to_json(trial));
  EXPECT_EQ(back.host, trial.host);
  EXPECT_EQ(back.rank, std::optional<int>(3));
  nlohmann::json old = to_json(trial);
  old.erase("host");
  old.erase("rank");
  const Trial without = trial_from_json(old);
  EXPECT_FALSE(without.host.has_value());
  EXPECT_FALSE(without.rank.has_value());
}

TEST(Machines, MixedMachinesAreWarnedAbout) {
  ResultSet set = run_text(campaign_text(kProblems, R"("mc")"));
  ASSERT_EQ(set.machines.size(), 1u);
  EXPECT_EQ(set.machines[0].at("host"), host_name());
  EXPECT_FALSE(mixed_machines_warning(set).has_value());
  // A second host with the same CPU and cores is the same machine.
  nlohmann::json twin = set.machines[0];
  twin["host"] = "twin";
  set.machines.push_back(twin);
  set.trials[0].host = "twin";
  EXPECT_FALSE(mixed_machines_warning(set).has_value());
  nlohmann::json other = twin;
  other["host"] = "other";
  other["cpu_model"] = "Another CPU";
  other["cores"] = 64;
  set.machines.push_back(other);
  set.trials[1].host = "other";
  const auto warning = mixed_machines_warning(set);
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("2 different machines"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("Another CPU, 64 cores (other)"), std::string::npos) << *warning;
  // Trials that do not say where they ran (older result sets) give no warning.
  for (auto& trial : set.trials)
    trial.host.reset();
  EXPECT_FALSE(mixed_machines_warning(set).has_value());
}

}  // namespace
}  // namespace gfo::campaign
