// COCO's protocol in campaign files: a [suite] of BBOB problems, a budget per dimension and
// targets relative to f_opt, checked against COCO's definitions (the suite's order, 10^k for
// k = 2 ... -8, f_opt of each instance), and each kind of mistake refused with the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/results.hpp>
#include <gfo/problems/registry.hpp>

#include "tests/campaign/campaign_file_errors.hpp"

namespace gfo::campaign {
namespace {

using testing::error_of;

TEST(CocoProtocol, SuiteDefaultsAreCocosFunctionsDimensionsAndInstances) {
  const CampaignSpec spec = parse_campaign(R"(budget_per_dimension = 10
repetitions = 1
solvers = ["mc"]
[suite]
name = "bbob"
)",
                                           "suite.toml");
  ASSERT_TRUE(spec.suite);
  EXPECT_EQ(spec.suite->functions.size(), 24u);
  EXPECT_EQ(spec.suite->dimensions, (std::vector<std::size_t>{2, 3, 5, 10, 20, 40}));
  EXPECT_EQ(spec.suite->instances.size(), 15u);
  EXPECT_EQ(spec.suite->instances.front(), 1u);
  EXPECT_EQ(spec.suite->instances.back(), 15u);
  ASSERT_EQ(spec.problems.size(), 24u * 6u * 15u);
  // COCO's order: dimension, then function, then instance.
  EXPECT_EQ(spec.problems[0], "bbob-f1-2:instance=1");
  EXPECT_EQ(spec.problems[1], "bbob-f1-2:instance=2");
  EXPECT_EQ(spec.problems[15], "bbob-f2-2:instance=1");
  EXPECT_EQ(spec.problems[24 * 15], "bbob-f1-3:instance=1");
  EXPECT_EQ(spec.problems.back(), "bbob-f24-40:instance=15");
  // The largest trial's budget: 10 * 40.
  EXPECT_EQ(spec.budget, 400u);
  EXPECT_EQ(trial_budget(spec, 2), 20u);
  EXPECT_EQ(trial_budget(spec, 40), 400u);
}

// The report's words for a budget say what a trial got: the budget key's value only when every
// trial got it.
TEST(CocoProtocol, TheBudgetIsDescribedPerDimensionWhereItIsOne) {
  CampaignSpec spec;
  spec.budget = 20000;
  EXPECT_EQ(budget_description(spec), "20000 evaluations per trial");
  spec.budget_per_dimension = 1000;
  spec.budget = 5000;
  EXPECT_EQ(budget_description(spec), "1000 x D evaluations per trial (the largest 5000)");
  spec.budget_by_dimension = {{20, 400000}, {2, 200000}};
  EXPECT_EQ(budget_description(spec), "2-D 200000, 20-D 400000 evaluations per trial");
}

TEST(CocoProtocol, BbobTargetsAreFoptPlusTenToTheK) {
  const CampaignSpec spec = parse_campaign(R"(budget = 100
repetitions = 1
solvers = ["mc"]
targets = "bbob"
[suite]
name = "bbob"
functions = [15, 1]
dimensions = [5]
instances = [3]
)",
                                           "targets.toml");
  EXPECT_EQ(spec.problems,
            (std::vector<std::string>{"bbob-f1-5:instance=3", "bbob-f15-5:instance=3"}));
  ASSERT_EQ(spec.target_precisions.size(), 51u);
  for (std::size_t i = 0; i < 51; ++i) {
    // 10^(2 - 0.2 i): pow's exponent is itself rounded, hence the tolerance; the whole powers
    // of ten are exact.
    const double expected = std::pow(10.0, 2.0 - 0.2 * static_cast<double>(i));
    EXPECT_NEAR(spec.target_precisions[i], expected, 1e-14 * expected) << i;
    if (i % 5 == 0) {
      EXPECT_EQ(spec.target_precisions[i],
                std::stod("1e" + std::to_string(2 - static_cast<int>(i) / 5)))
          << i;
    }
  }
  EXPECT_EQ(spec.target_precisions.front(), 100.0);
  EXPECT_EQ(spec.target_precisions[10], 1.0);
  EXPECT_EQ(spec.target_precisions.back(), 1e-8);
  for (const auto& problem : spec.problems) {
    const double f_opt = make_problem(problem).best_known->value;
    const auto& targets = spec.targets.at(problem);
    ASSERT_EQ(targets.size(), 51u);
    EXPECT_EQ(targets.front(), f_opt + 100.0);
    EXPECT_EQ(targets.back(), f_opt + 1e-8);
  }
}

TEST(CocoProtocol, RelativeTargetsOnListedProblems) {
  const CampaignSpec spec = parse_campaign(R"(budget_per_dimension = 50
repetitions = 2
problems = ["bbob-f8-3", "rastrigin-4"]
solvers = ["mc"]
relative_targets = [1e-3, 10, 1e-3]
)",
                                           "relative.toml");
  EXPECT_EQ(spec.target_precisions, (std::vector<double>{10, 1e-3}));
  const double f_opt = make_problem("bbob-f8-3").best_known->value;
  EXPECT_EQ(spec.targets.at("bbob-f8-3"), (std::vector<double>{f_opt + 10, f_opt + 1e-3}));
  EXPECT_EQ(spec.targets.at("rastrigin-4"), (std::vector<double>{10, 1e-3}));  // f_opt 0
  EXPECT_EQ(spec.budget, 200u);
  EXPECT_EQ(trial_budget(spec, 3), 150u);
}

TEST(CocoProtocol, TomlAndJsonRoundTrips) {
  const CampaignSpec spec = parse_campaign(R"(name = "b"
budget_per_dimension = 7
repetitions = 2
solvers = ["mc"]
targets = "bbob"
[suite]
name = "bbob"
functions = [2, 21]
dimensions = [3, 2]
instances = [4, 5]
)",
                                           "b.toml");
  const CampaignSpec again = parse_campaign(to_toml(spec), "again.toml");
  EXPECT_EQ(identity_json(again), identity_json(spec));
  const CampaignSpec from_json = campaign_from_json(to_json(spec));
  EXPECT_EQ(identity_json(from_json), identity_json(spec));
  EXPECT_EQ(from_json.suite->dimensions, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(*from_json.budget_per_dimension, 7u);

  const CampaignSpec relative = parse_campaign(R"(budget = 9
repetitions = 1
problems = ["bbob-f1-2"]
solvers = ["mc"]
relative_targets = [1, 0.5]
)",
                                               "r.toml");
  EXPECT_EQ(identity_json(parse_campaign(to_toml(relative), "r2.toml")), identity_json(relative));
}

// A merge of COCO's splits at budgets per dimension of their own, written as a campaign file.
TEST(CocoProtocol, BudgetsByDimensionGiveEachDimensionItsBudget) {
  const std::string head = "repetitions = 1\nsolvers = [\"mc\"]\n";
  const CampaignSpec spec = parse_campaign(head + R"(budget_by_dimension = { 2 = 200, 5 = 150 }
targets = "bbob"
[suite]
name = "bbob"
functions = [1]
dimensions = [2, 5]
instances = [1]
)",
                                           "by.toml");
  EXPECT_EQ(spec.budget_by_dimension, (std::map<std::size_t, std::uint64_t>{{2, 200}, {5, 150}}));
  EXPECT_FALSE(spec.budget_per_dimension);
  EXPECT_EQ(spec.budget, 200u);  // the largest trial's
  EXPECT_EQ(trial_budget(spec, 5), 150u);
  const std::string written = to_toml(spec);
  EXPECT_NE(written.find("budget_by_dimension = { 2 = 200, 5 = 150 }"), std::string::npos)
      << written;
  EXPECT_EQ(identity_json(parse_campaign(written, "again.toml")), identity_json(spec)) << written;
  EXPECT_EQ(to_toml(parse_campaign(written, "by.toml")), written);

  const std::string problems = "problems = [\"bbob-f1-2\", \"bbob-f1-3\"]\n";
  EXPECT_REFUSED(head + problems + "budget = 1\nbudget_by_dimension = { 2 = 1 }\n", 5,
                 "both 'budget' and 'budget_by_dimension' are given; expected one of them");
  EXPECT_REFUSED(head + problems + "budget_per_dimension = 1\nbudget_by_dimension = { 2 = 1 }\n", 5,
                 "both 'budget_per_dimension' and 'budget_by_dimension' are given");
  EXPECT_REFUSED(head + problems + "budget_by_dimension = { 2 = 10 }\n", 4,
                 "'budget_by_dimension' has no budget for 3-D problems such as 'bbob-f1-3'");
  EXPECT_REFUSED(head + problems + "budget_by_dimension = { 2 = 10, 03 = 10 }\n", 4,
                 "'budget_by_dimension' has the key '03'; expected dimensions");
  EXPECT_REFUSED(head + problems + "budget_by_dimension = { 2 = 10, 3 = 0 }\n", 4,
                 "'budget_by_dimension.3' is 0; expected a whole number of evaluations > 0");
  EXPECT_REFUSED(head + problems + "budget_by_dimension = 10\n", 4,
                 "'budget_by_dimension' is an integer (10); expected a table of trial budgets");
  EXPECT_REFUSED(head + problems + "budget_by_dimension = {}\n", 4,
                 "'budget_by_dimension' is an empty table");
}

TEST(CocoProtocol, CampaignsWithoutItKeepTheirIdentity) {
  // A campaign that uses none of the new keys writes none of them: old journals still resume.
  const nlohmann::json json = identity_json(default_campaign());
  EXPECT_FALSE(json.contains("suite"));
  EXPECT_FALSE(json.contains("budget_per_dimension"));
  EXPECT_FALSE(json.contains("target_precisions"));
}

TEST(CocoProtocol, RefusesBadSuitesBudgetsAndTargets) {
  const std::string head = "repetitions = 1\nsolvers = [\"mc\"]\n";
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob-noisy\"\n", 5,
                 "'suite.name' is \"bbob-noisy\"; expected \"bbob\"");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\nfunctions = [1, 25]\n", 6,
                 "'functions' lists 25; expected a BBOB function number from 1 to 24");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\ndimensions = [2, 1]\n", 6,
                 "'dimensions' lists 1; expected a dimension from 2 to 1000");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\ndimensions = [10, 1001]\n", 6,
                 "'dimensions' lists 1001; expected a dimension from 2 to 1000");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\ninstances = [2, 2]\n", 6,
                 "'instances' lists 2 twice; expected distinct values");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\ninstances = []\n", 6,
                 "'instances' is an empty list");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nname = \"bbob\"\nfunction = [1]\n", 6,
                 "unknown key 'suite.function'; closest keys: functions");
  EXPECT_REFUSED(head + "budget = 1\n[suite]\nfunctions = [1]\n", 4,
                 "the [suite] table has no 'name'");
  EXPECT_REFUSED(head + "budget = 1\nsuite = \"bbob\"\n", 4, "'suite' is a string");
  EXPECT_REFUSED(head + "budget = 1\nproblems = [\"branin\"]\n[suite]\nname = \"bbob\"\n", 4,
                 "both 'problems' and a [suite] are given");
  EXPECT_REFUSED(head + "budget = 1\nbudget_per_dimension = 2\nproblems = [\"branin\"]\n", 4,
                 "both 'budget' and 'budget_per_dimension' are given");
  EXPECT_REFUSED(head + "budget_per_dimension = 0\nproblems = [\"branin\"]\n", 3,
                 "'budget_per_dimension' is 0; expected a whole number of evaluations per "
                 "variable > 0");
  EXPECT_REFUSED(head + "budget_per_dimension = 9223372036854775807\nproblems = [\"bbob-f1-3\"]\n",
                 3, "times the largest dimension, 3, that is above");
  EXPECT_REFUSED(head + "budget = 1\nproblems = [\"branin\"]\ntargets = \"coco\"\n", 5,
                 "'targets' is \"coco\"; expected \"bbob\"");
  EXPECT_REFUSED(head + "budget = 1\nproblems = [\"branin\"]\nrelative_targets = [1, 0]\n", 5,
                 "'relative_targets' lists 0; expected a number > 0");
  EXPECT_REFUSED(
      head + "budget = 1\nproblems = [\"branin\"]\ntargets = [1]\nrelative_targets = [1]\n", 6,
      "both 'targets' and 'relative_targets' are given");
}

TEST(CocoProtocol, BbobTargetsStopATrialAtTheLastOneUnlessToldOtherwise) {
  const std::string head =
      "budget = 10\nrepetitions = 1\nsolvers = [\"mc\"]\nproblems = [\"bbob-f1-2\"]\n";
  const CampaignSpec coco = parse_campaign(head + "targets = \"bbob\"\n", "coco.toml");
  EXPECT_TRUE(coco.stop_at_final_target);
  const CampaignSpec own = parse_campaign(head + "targets = [1, 0.5]\n", "own.toml");
  EXPECT_FALSE(own.stop_at_final_target);
  const CampaignSpec off =
      parse_campaign(head + "targets = \"bbob\"\nstop_at_final_target = false\n", "off.toml");
  EXPECT_FALSE(off.stop_at_final_target);
  const CampaignSpec on =
      parse_campaign(head + "targets = [1]\nstop_at_final_target = true\n", "on.toml");
  EXPECT_TRUE(on.stop_at_final_target);
  for (const CampaignSpec* spec : {&coco, &own, &off, &on}) {
    EXPECT_EQ(parse_campaign(to_toml(*spec), "again.toml").stop_at_final_target,
              spec->stop_at_final_target)
        << to_toml(*spec);
    EXPECT_EQ(campaign_from_json(to_json(*spec)).stop_at_final_target, spec->stop_at_final_target);
  }
  // Written only when set, so that the campaigns before it keep their identity.
  EXPECT_FALSE(identity_json(own).contains("stop_at_final_target"));
  EXPECT_EQ(identity_json(on).at("stop_at_final_target"), true);
  EXPECT_REFUSED(head + "stop_at_final_target = true\n", 5,
                 "'stop_at_final_target' is true, but the campaign has no targets");
  EXPECT_REFUSED(head + "targets = [1]\nstop_at_final_target = 1\n", 6,
                 "'stop_at_final_target' is 1; expected true or false");
}

TEST(CocoProtocol, RelativeTargetsNeedABestKnownValue) {
  // Every registered problem has one; a program's own problem may not.
  register_problem({"coco-protocol-no-best", false, {}, 1, [](std::size_t, ParameterReader&) {
                      Problem problem;
                      problem.id = "coco-protocol-no-best";
                      problem.lower = {0.0};
                      problem.upper = {1.0};
                      problem.variables = plain_variables(1);
                      problem.objective = [](std::span<const double> x) { return x[0]; };
                      return problem;
                    }});
  EXPECT_REFUSED(
      "repetitions = 1\nsolvers = [\"mc\"]\nbudget = 1\nproblems = [\"coco-protocol-no-best\"]\n"
      "targets = \"bbob\"\n",
      5, "'coco-protocol-no-best' has no best known value; expected absolute targets for it");
}

}  // namespace
}  // namespace gfo::campaign
