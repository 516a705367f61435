// Result sets: saved and loaded back unchanged; a bad file is refused naming the file and the
// fault.
#include <gfo/campaign/results.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>

#include "tests/temporary_directory.hpp"

namespace gfo::campaign {
namespace {

ResultSet example() {
  ResultSet results;
  results.machine = {{"cores", 2}};
  results.campaign.name = "example";
  results.campaign.budget = 100;
  results.campaign.repetitions = {1, 2};
  results.campaign.problems = {"robot-apr20-case1"};
  results.campaign.solvers = {{"mc-b8", "mc", {{"batch_size", "8"}}}};
  results.campaign.targets = {{"robot-apr20-case1", {10.0, 3.15}}};
  Trial trial;
  trial.run.problem = "robot-apr20-case1";
  trial.run.solver_id = "mc";
  trial.run.seed = 12345678901234ULL;
  trial.run.budget = 100;
  trial.run.evaluations = 100;
  trial.run.best_f = 5.5;
  trial.run.best_x = {1.0, 2.0};
  trial.run.termination = Termination::budget_exhausted;
  trial.run.message = "budget_exhausted";
  trial.run.trace = {{1, 50.0}, {40, 5.5}};
  trial.label = "mc-b8";
  trial.solver_id = "mc";
  trial.repetition = 1;
  trial.evaluations_to_target = {{10.0, 40}, {3.15, std::nullopt}};
  results.trials.push_back(trial);
  Trial failed = trial;
  failed.run.seed = 98765;
  failed.repetition = 2;
  failed.run.termination = Termination::failed;
  failed.run.message = "objective threw";
  failed.run.best_f = std::numeric_limits<double>::infinity();
  failed.run.best_x.clear();
  failed.run.trace.clear();
  failed.evaluations_to_target = {{10.0, std::nullopt}, {3.15, std::nullopt}};
  results.trials.push_back(failed);
  return results;
}

std::string load_error(const std::filesystem::path& path) {
  try {
    load_results(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(Results, SaveAndLoadGiveTheSameResultSet) {
  testing::TemporaryDirectory dir{"results"};
  const ResultSet saved = example();
  save_results_atomically(saved, dir.path / "results.json");
  const ResultSet loaded = load_results(dir.path);  // a folder means FOLDER/results.json
  EXPECT_EQ(to_json(loaded), to_json(saved));
  ASSERT_EQ(loaded.trials.size(), 2u);
  EXPECT_EQ(loaded.trials[0].label, "mc-b8");
  EXPECT_EQ(loaded.trials[0].run.solver_id, "mc");
  EXPECT_EQ(loaded.trials[0].evaluations_to_target[0].evaluations, 40u);
  EXPECT_FALSE(loaded.trials[0].evaluations_to_target[1].evaluations.has_value());
  EXPECT_EQ(loaded.trials[1].run.termination, Termination::failed);
  EXPECT_EQ(loaded.trials[1].run.message, "objective threw");
  EXPECT_TRUE(std::isinf(loaded.trials[1].run.best_f));
  // In the file, the solver is the label, best_f of a failed trial is null.
  const nlohmann::json json = nlohmann::json::parse(std::ifstream(dir.path / "results.json"));
  EXPECT_EQ(json.at("format"), "gfobench-results/1");
  EXPECT_EQ(json.at("trials")[0].at("solver"), "mc-b8");
  EXPECT_EQ(json.at("trials")[0].at("solver_id"), "mc");
  EXPECT_TRUE(json.at("trials")[1].at("best_f").is_null());
  // No temporary file is left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(Results, BadFilesAreNamedWithTheFault) {
  testing::TemporaryDirectory dir{"results"};
  const auto missing = dir.path / "nothing";
  EXPECT_NE(load_error(missing).find(missing.string() + ": cannot be read"), std::string::npos);
  EXPECT_NE(load_error(dir.path).find("results.json: cannot be read"), std::string::npos);

  // /dev/zero never ends: refused before reading, as every file that is not a regular one.
  EXPECT_NE(load_error("/dev/zero").find("/dev/zero: cannot be read: it is a device or socket"),
            std::string::npos)
      << load_error("/dev/zero");

  const auto file = dir.path / "bad.json";
  std::ofstream(file) << "{ not json";
  EXPECT_NE(load_error(file).find(file.string() + ": not valid JSON"), std::string::npos);

  std::ofstream(file) << R"({"format": "gfobench-results/9", "trials": []})";
  EXPECT_NE(load_error(file).find("format is \"gfobench-results/9\""), std::string::npos);

  nlohmann::json json = to_json(example());
  json["trials"][1].erase("evaluations");
  std::ofstream(file) << json.dump();
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ": trial 1: "), std::string::npos) << message;
  EXPECT_NE(message.find("evaluations"), std::string::npos) << message;

  // A machine description nested 100000 deep (200 KB) used to overflow the stack when copied.
  std::ofstream(file) << R"({"format": "gfobench-results/1", "machine": )"
                      << std::string(100000, '[') << std::string(100000, ']') << "}";
  EXPECT_NE(load_error(file).find(file.string() + ": not valid JSON: nested deeper than 64"),
            std::string::npos)
      << load_error(file);

  json = to_json(example());
  json["campaign"]["budget"] = "lots";
  std::ofstream(file) << json.dump();
  EXPECT_NE(load_error(file).find("'budget'"), std::string::npos) << load_error(file);
}

// The consistency checks of the reader, each on the valid example with one field mutated; the
// message must name the file, the trial and what was expected.
class ResultsChecks : public ::testing::Test {
 protected:
  nlohmann::json valid = to_json(example());
  testing::TemporaryDirectory dir{"results"};
  std::filesystem::path file = dir.path / "results.json";

  // The load error of `json` written as text, with `replace` (from, to) applied to the text.
  std::string error_of(const nlohmann::json& json, const std::string& from = "",
                       const std::string& to = "") {
    std::string text = json.dump();
    if (!from.empty()) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    std::ofstream(file) << text;
    return load_error(file);
  }
};

const std::string kTrial0 =
    "trial 0 (problem robot-apr20-case1, solver mc-b8, seed 12345678901234, repetition 1): ";
const std::string kTrial1 =
    "trial 1 (problem robot-apr20-case1, solver mc-b8, seed 98765, repetition 2): ";

::testing::AssertionResult Holds(const std::string& message, const std::string& part,
                                 const std::string& other_part = "") {
  if (message.find(part) != std::string::npos && message.find(other_part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "'" << message << "' lacks '" << part << "' or '" << other_part << "'";
}

TEST_F(ResultsChecks, TheValidExampleLoads) {
  EXPECT_EQ(error_of(valid), "");
}

TEST_F(ResultsChecks, EvaluationsAboveTheBudget) {
  nlohmann::json json = valid;
  json["trials"][1]["evaluations"] = 101;  // budget 100
  const std::string message = error_of(json);
  EXPECT_NE(message.find(file.string() + ": " + kTrial1), std::string::npos) << message;
  EXPECT_NE(message.find("evaluations is 101, above the trial's budget 100; expected evaluations "
                         "<= budget"),
            std::string::npos)
      << message;
  json = valid;
  json["trials"][0]["budget"] = 200;  // the campaign's is 100
  EXPECT_TRUE(Holds(error_of(json), kTrial0, "above the campaign's budget 100"));
}

TEST_F(ResultsChecks, NegativeOrInfiniteTimes) {
  for (const char* name : {"wall_seconds", "cpu_seconds", "objective_seconds"}) {
    nlohmann::json json = valid;
    json["trials"][0][name] = -0.5;
    EXPECT_TRUE(Holds(error_of(json), kTrial0,
                      std::string(name) + " is -0.5; expected a "
                                          "finite time >= 0"));
    // In memory (a set built by a program, not read from text) a time can be infinite.
    json["trials"][0][name] = std::numeric_limits<double>::infinity();
    try {
      result_set_from_json(json, "in memory");
      ADD_FAILURE() << name << " = +infinity accepted";
    } catch (const std::runtime_error& error) {
      EXPECT_TRUE(Holds(error.what(), "in memory: " + kTrial0,
                        std::string(name) + " is +infinity; expected a finite time >= 0"));
    }
  }
  // In a file, 1e999 is beyond any double: refused as a number, naming the file.
  nlohmann::json json = valid;
  json["trials"][0]["wall_seconds"] = 123.25;
  EXPECT_TRUE(Holds(error_of(json, "123.25", "1e999"),
                    file.string() + ": not valid JSON: ", "number overflow parsing '1e999'"));
}

TEST_F(ResultsChecks, DuplicateTrials) {
  nlohmann::json json = valid;
  json["trials"].push_back(json["trials"][0]);
  const std::string message = error_of(json);
  EXPECT_NE(message.find("trial 2 (problem robot-apr20-case1, solver mc-b8, seed 12345678901234, "
                         "repetition 1): a duplicate of trial 0"),
            std::string::npos)
      << message;
  // Another repetition with the same seed is another trial...
  json["trials"][2]["repetition"] = 3;
  json["campaign"]["repetitions"].push_back(3);
  EXPECT_EQ(error_of(json), "");
  // ...but one repetition with another seed is a second run of the same trial.
  json = valid;
  json["trials"].push_back(json["trials"][0]);
  json["trials"][2]["seed"] = 7;
  EXPECT_NE(error_of(json).find("a duplicate of trial 0 (the same problem, solver and "
                                "repetition)"),
            std::string::npos)
      << error_of(json);
}

// Trials outside their campaign (merge would drop them silently) and a negative time limit.
TEST_F(ResultsChecks, TrialsOfTheCampaignOnly) {
  nlohmann::json json = valid;
  json["trials"][0]["problem"] = "sphere-2";
  EXPECT_TRUE(Holds(error_of(json), "problem sphere-2 is not one of the campaign's problems"));
  json = valid;
  json["trials"][0]["solver"] = "ga";
  EXPECT_TRUE(Holds(error_of(json), "solver 'ga' is not a label of the campaign's solvers"));
  json = valid;
  json["trials"][1]["repetition"] = 9;
  EXPECT_TRUE(Holds(error_of(json), "repetition 9 is not one of the campaign's repetitions"));
  json = valid;
  json["campaign"]["max_wall_seconds"] = -1;
  EXPECT_TRUE(Holds(error_of(json), "max_wall_seconds is -1.0; expected a positive number"));
}

TEST_F(ResultsChecks, TracesOutOfOrder) {
  nlohmann::json json = valid;
  json["trials"][0]["trace"] = {{40, 50.0}, {1, 5.5}};
  EXPECT_TRUE(Holds(error_of(json), kTrial0,
                    "trace point 1 ([1, 5.5]): evaluation 1 does not "
                    "follow 40; expected evaluations increasing"));
  json["trials"][0]["trace"] = {{1, 50.0}, {1, 40.0}};  // the same evaluation twice
  EXPECT_TRUE(Holds(error_of(json), kTrial0, "expected evaluations increasing"));
  json["trials"][0]["trace"] = {{1, 5.5}, {40, 50.0}};  // best so far went up
  EXPECT_TRUE(Holds(error_of(json), kTrial0,
                    "best_f 50.0 is above the previous 5.5; expected "
                    "best-so-far values non-increasing"));
  json["trials"][0]["trace"] = {{1, 50.0}, {140, 5.5}};  // after the trial's 100 evaluations
  EXPECT_TRUE(Holds(error_of(json), kTrial0, "outside 1..100"));
  json["trials"][0]["trace"] = {{1, 50.0}, {40, 50.0}};  // equal best so far is fine
  EXPECT_EQ(error_of(json), "");
}

// Whole-number fields holding a float, a negative or a value beyond 64 bits are refused with the
// field's name (converting them is undefined behaviour; a fuzzed input found 2.66669e+24).
TEST_F(ResultsChecks, WholeNumbersThatAreNot) {
  for (const char* name : {"repetition", "evaluations", "seed", "budget"}) {
    for (const nlohmann::json& bad :
         {nlohmann::json(2.66669e+24), nlohmann::json(-3), nlohmann::json(1.5)}) {
      nlohmann::json json = valid;
      json["trials"][1][name] = bad;
      EXPECT_TRUE(Holds(error_of(json), std::string(name) + " is " + bad.dump(),
                        "expected a whole number in [0, 18446744073709551615]"));
    }
  }
  nlohmann::json json = valid;
  json["trials"][0]["trace"] = {{1e30, 50.0}};
  EXPECT_TRUE(Holds(error_of(json), "a trace point's evaluations is 1e+30"));
  json = valid;
  json["trials"][0]["rank"] = 1e10;  // beyond int
  EXPECT_TRUE(Holds(error_of(json), "rank is 10000000000.0", "expected a whole number"));
}

TEST_F(ResultsChecks, TargetHitsWithinTheTrial) {
  nlohmann::json json = valid;
  json["trials"][0]["evaluations_to_target"][0]["evaluations"] = 500;
  EXPECT_TRUE(Holds(error_of(json), kTrial0, "reached at evaluation 500"));
}

TEST_F(ResultsChecks, TheCampaignsNameAndTargets) {
  nlohmann::json json = valid;
  json["campaign"].erase("name");
  EXPECT_TRUE(Holds(error_of(json), "'name'"));
  json["campaign"]["name"] = "";
  EXPECT_TRUE(Holds(error_of(json), "field 'name' is empty"));
  json["campaign"]["name"] = 7;
  EXPECT_TRUE(Holds(error_of(json), "'name'"));
  json = valid;
  json["campaign"].erase("targets");
  EXPECT_TRUE(Holds(error_of(json), "'targets'"));
  json["campaign"]["targets"] = {{"robot-apr20-case1", {10.0, "low"}}};
  EXPECT_TRUE(Holds(error_of(json), "'targets'"));
  json["campaign"]["targets"] = {
      {"robot-apr20-case1", {10.0, -std::numeric_limits<double>::infinity()}}};
  try {
    result_set_from_json(json, "in memory");
    ADD_FAILURE() << "a target of -infinity accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_TRUE(Holds(error.what(),
                      "in memory: campaign: a target of robot-apr20-case1 is -infinity; "
                      "expected finite numbers"));
  }
}

#ifdef GFO_BASELINE_RESULTS
// The committed baseline passes every check.
TEST(Results, TheCommittedBaselineLoads) {
  const ResultSet baseline = load_results(GFO_BASELINE_RESULTS);
  EXPECT_EQ(baseline.campaign.name, "default");
  EXPECT_GT(baseline.trials.size(), 0u);
}
#endif

}  // namespace
}  // namespace gfo::campaign
