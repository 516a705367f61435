// The conditions of a campaign (conditions.hpp): summaries worked by hand on made-up blocks, the
// JSON form read back, and a run that records its blocks, resumed into the same folder.
#include <gfo/campaign/conditions.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/campaign/results.hpp>
#include <gfo/campaign/runner.hpp>
#include <gfo/common/files.hpp>

namespace gfo::campaign {
namespace {

ConditionsBlock block(std::size_t index, double start, double end, double load, double other,
                      double steal, double calibration) {
  ConditionsBlock b;
  b.index = index;
  b.start_seconds = start;
  b.end_seconds = end;
  b.load_average = load;
  b.other_cpu = other;
  b.steal = steal;
  b.calibration_start = {0.010, 0.5 * calibration};  // idle: not the block's speed
  b.calibration_end = {0.012, 2.0 * calibration};
  b.calibration = {0.011, calibration};
  return b;
}

// Three blocks of 1, 2 and 5 seconds. Calibrations 0.021, 0.022, 0.030: median 0.022, spread
// 0.030 / 0.021. Loads weighted by duration:
// (1 * 1 + 2 * 2 + 5 * 4) / 8 = 25 / 8; other CPU (1 * 0 + 2 * 0.5 + 5 * 1) / 8 = 0.75.
TEST(Conditions, SummaryWeightsByDuration) {
  Conditions c{{block(0, 0, 1, 1.0, 0.0, 0.0, 0.021), block(1, 1, 3, 2.0, 0.5, 0.1, 0.022),
                block(2, 3, 8, 4.0, 1.0, 0.0, 0.030)}};
  const ConditionsSummary s = summarize(c);
  EXPECT_EQ(s.blocks, 3u);
  EXPECT_DOUBLE_EQ(s.duration_seconds, 8.0);
  EXPECT_DOUBLE_EQ(s.calibration_seconds, 0.022);
  EXPECT_DOUBLE_EQ(s.arithmetic_seconds, 0.011);
  EXPECT_DOUBLE_EQ(s.calibration_spread, 0.030 / 0.021);
  EXPECT_DOUBLE_EQ(s.load_average, 25.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.other_cpu, 0.75);
  EXPECT_DOUBLE_EQ(s.steal, 0.2 / 8.0);
  // Blocks 0 and 1 only: 3 seconds, median of 0.021 and 0.022.
  const ConditionsSummary first = summarize(c, {0, 1});
  EXPECT_EQ(first.blocks, 2u);
  EXPECT_DOUBLE_EQ(first.calibration_seconds, 0.0215);
  EXPECT_DOUBLE_EQ(first.other_cpu, 1.0 / 3.0);
  EXPECT_EQ(summarize(c, {7}).blocks, 0u);
  EXPECT_TRUE(std::isnan(summarize(c, {7}).calibration_seconds));
}

TEST(Conditions, JsonRoundTripAndRefusals) {
  Conditions c{{block(0, 0, 1, 1.0, 0.0, 0.0, 0.021), block(3, 1, 3, NAN, NAN, NAN, 0.022)}};
  const nlohmann::json json = to_json(c);
  EXPECT_TRUE(json.at("blocks").at(1).at("other_cpu").is_null());
  const Conditions back = conditions_from_json(json);
  ASSERT_EQ(back.blocks.size(), 2u);
  EXPECT_EQ(back.blocks[1].index, 3u);
  EXPECT_TRUE(std::isnan(back.blocks[1].load_average));
  EXPECT_EQ(back.blocks[0], c.blocks[0]);
  nlohmann::json bad = json;
  bad["blocks"][1]["index"] = 0;  // not after block 0
  EXPECT_THROW(conditions_from_json(bad), std::invalid_argument);
  bad = json;
  bad["blocks"][0]["calibration"]["objective_seconds"] = -1;
  EXPECT_THROW(conditions_from_json(bad), std::invalid_argument);
  bad = json;
  bad["blocks"][0]["end_seconds"] = -5;
  EXPECT_THROW(conditions_from_json(bad), std::invalid_argument);
}

TEST(Conditions, ACalibrationTimesBothWorkloads) {
  const Calibration c = calibrate();
  EXPECT_GT(c.arithmetic_seconds, 0.0);
  EXPECT_GT(c.objective_seconds, 0.0);
  EXPECT_LT(c.arithmetic_seconds, 10.0);
  EXPECT_LT(c.objective_seconds, 10.0);
}

// A run records at least one block, every trial names one of them, results.json keeps them;
// a second call into the folder (more repetitions of the same trials are not asked: a rerun of
// a complete campaign runs nothing) appends its blocks as run 1.
TEST(Conditions, ARunRecordsBlocksAndAResumedRunAppendsItsOwn) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gfo-conditions-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  const CampaignSpec spec = parse_campaign(R"(name = "c"
budget = 2000
repetitions = 4
problems = ["sphere-2", "branin"]
solvers = ["mc", "ga"]
)",
                                           "c.toml");
  RunnerOptions options;
  options.out_dir = dir;
  options.stop_after_trials = 5;
  const CampaignRun first = run_campaign(spec, options);
  ASSERT_FALSE(first.complete);
  options.stop_after_trials = 0;
  const CampaignRun second = run_campaign(spec, options);
  ASSERT_TRUE(second.complete);
  const Conditions& c = second.results.conditions;
  ASSERT_GE(c.blocks.size(), 2u);
  EXPECT_EQ(c.blocks.front().run, 0u);
  EXPECT_EQ(c.blocks.back().run, 1u);
  for (std::size_t i = 1; i < c.blocks.size(); ++i)
    EXPECT_EQ(c.blocks[i].index, c.blocks[i - 1].index + 1);
  for (const auto& trial : second.results.trials) {
    ASSERT_TRUE(trial.block.has_value());
    EXPECT_LE(*trial.block, c.blocks.back().index);
  }
  const ResultSet loaded = load_results(dir);
  EXPECT_EQ(loaded.conditions, c);
  // conditions.jsonl holds the same blocks, one a line.
  std::size_t lines = 0;
  std::ifstream in(dir / "conditions.jsonl");
  for (std::string line; std::getline(in, line);)
    ++lines;
  EXPECT_EQ(lines, c.blocks.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gfo::campaign
