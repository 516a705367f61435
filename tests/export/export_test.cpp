// The two exports of a small made-up result set, read back and compared with the files COCO's
// bbob logger and IOHexperimenter's analyzer logger would write for the same runs, worked by
// hand from their rules (export.hpp): COCO 2.8.2's .dat triggers (the first evaluation, then every
// drop of ceil(20 log10 (f - f_opt)), and the last evaluation), its .tdat triggers
// (floor(10^(i/20)) and D * {1, 2, 5} * 10^j) and line format, IOHexperimenter's lines at every
// improvement and at the last evaluation. coco_logger_test.cpp compares COCO's format with COCO's
// own files.
#include <gfo/export/export.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <gfo/common/files.hpp>

namespace gfo::data_export {
namespace {

campaign::Trial make_trial(const std::string& problem, std::vector<TracePoint> trace,
                           std::uint64_t evaluations, std::vector<double> best_x) {
  campaign::Trial trial;
  trial.run.problem = problem;
  trial.run.trace = std::move(trace);
  trial.run.best_f = trial.run.trace.empty() ? 1e300 : trial.run.trace.back().best_f;
  trial.run.best_x = std::move(best_x);
  trial.run.evaluations = evaluations;
  trial.run.budget = 25;
  trial.run.termination = Termination::budget_exhausted;
  trial.label = "cma es";
  trial.solver_id = "cmaes";
  trial.run.solver_id = "cmaes";
  return trial;
}

// f1 in 2-D: instance 1 has f_opt 79.48, instance 2 394.48 (COCO's bbob2009 instances).
//   instance 1: f - f_opt = 100 at 1, 50 at 3, 45 at 4, 0.5 at 10, 0.4 at 12; 25 evaluations;
//   instance 2: 6 at 1, 0 at 7; 24 evaluations;
//   sphere-2: 0.25 at 1, 0.0625 at 2; 2 evaluations (not BBOB);
//   an f1 trial without any finite value (no trace).
campaign::ResultSet hand_set() {
  campaign::ResultSet set;
  set.campaign.solvers = {{"cma es", "cmaes", {{"sigma0", "0.3"}}}};
  set.campaign.problems = {"bbob-f1-2:instance=1", "bbob-f1-2:instance=2", "sphere-2"};
  set.trials.push_back(make_trial("bbob-f1-2:instance=1",
                                  {{1, 179.48}, {3, 129.48}, {4, 124.48}, {10, 79.98}, {12, 79.88}},
                                  25, {0.5, -0.25}));
  set.trials.push_back(
      make_trial("bbob-f1-2:instance=2", {{1, 400.48}, {7, 394.48}}, 24, {1.0, 2.0}));
  set.trials.push_back(make_trial("sphere-2", {{1, 0.25}, {2, 0.0625}}, 2, {0.25, 0.0}));
  set.trials.push_back(make_trial("bbob-f1-2:instance=1", {}, 25, {}));
  return set;
}

std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gfo-export-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(CocoExport, InfoDatAndTdatAsCocosLoggerWritesThem) {
  const auto dir = fresh_folder("coco");
  const ExportOutput output = export_coco(hand_set(), dir);
  EXPECT_EQ(output.runs, 2u);
  ASSERT_EQ(output.notes.size(), 2u);  // sphere-2, and the trial without a trace
  EXPECT_NE(output.notes[0].find("sphere-2: not a BBOB problem"), std::string::npos);
  EXPECT_NE(output.notes[1].find("no finite value found"), std::string::npos);

  const auto folder = dir / "cma_es";
  EXPECT_EQ(read_file(folder / "bbobexp_f1.info"),
            "suite = 'bbob', funcId = 1, DIM = 2, Precision = 1.000e-08, algId = 'cma es', "
            "coco_version = '2.8.2', logger = 'bbob', data_format = 'bbob-new2', settings = ''\n"
            "% gfobench solver cmaes: sigma0=0.3\n"
            "data_f1/bbobexp_f1_DIM2.dat, 1:25|4.0e-01, 2:24|0.0e+00");
  const std::string header1 =
      "% f evaluations | g evaluations | best noise-free fitness - Fopt (7.948000000000e+01) + "
      "sum g_i+ | measured fitness | best measured fitness or single-digit g-values | x1 | "
      "x2...\n";
  const std::string header2 =
      "% f evaluations | g evaluations | best noise-free fitness - Fopt (3.944800000000e+02) + "
      "sum g_i+ | measured fitness | best measured fitness or single-digit g-values | x1 | "
      "x2...\n";
  // Instance 1: 1 (always), 3 (exponent 34), 10 (-6), 12 (-7); 4 reaches no new target (34), and
  // the last evaluation, 25, is no line yet. Instance 2: 1, then 7 (f = f_opt: the exponent of
  // 1e-9), then the last evaluation, 24.
  EXPECT_EQ(read_file(folder / "data_f1/bbobexp_f1_DIM2.dat"),
            header1 +
                "1 0 +1.000000000e+02 +1.794800000e+02 +1.794800000e+02\n"
                "3 0 +5.000000000e+01 +1.294800000e+02 +1.294800000e+02\n"
                "10 0 +5.000000000e-01 +7.998000000e+01 +7.998000000e+01\n"
                "12 0 +4.000000000e-01 +7.988000000e+01 +7.988000000e+01\n"
                "25 0 +4.000000000e-01 +7.988000000e+01 +7.988000000e+01\n" +
                header2 +
                "1 0 +6.000000000e+00 +4.004800000e+02 +4.004800000e+02\n"
                "7 0 +0.000000000e+00 +3.944800000e+02 +3.944800000e+02\n"
                "24 0 +0.000000000e+00 +3.944800000e+02 +3.944800000e+02\n");
  // Triggers up to 25 in 2-D: 1-8, 10, 11, 12, 14, 15, 17, 19, 22, 25 (floor(10^(i/20))) and 2,
  // 4, 10, 20 (2 * {1, 2, 5} * 10^j). Instance 2 ends at 24, no trigger: a last line.
  std::string tdat = header1;
  const auto tline = [](int e, const char* delta, const char* f) {
    return std::to_string(e) + " 0 " + delta + " " + f + " " + f + "\n";
  };
  for (int e : {1, 2})
    tdat += tline(e, "+1.000000000e+02", "+1.794800000e+02");
  tdat += tline(3, "+5.000000000e+01", "+1.294800000e+02");
  for (int e : {4, 5, 6, 7, 8})
    tdat += tline(e, "+4.500000000e+01", "+1.244800000e+02");
  for (int e : {10, 11})
    tdat += tline(e, "+5.000000000e-01", "+7.998000000e+01");
  for (int e : {12, 14, 15, 17, 19, 20, 22, 25})
    tdat += tline(e, "+4.000000000e-01", "+7.988000000e+01");
  tdat += header2;
  for (int e : {1, 2, 3, 4, 5, 6})
    tdat += tline(e, "+6.000000000e+00", "+4.004800000e+02");
  for (int e : {7, 8, 10, 11, 12, 14, 15, 17, 19, 20, 22, 24})
    tdat += tline(e, "+0.000000000e+00", "+3.944800000e+02");
  EXPECT_EQ(read_file(folder / "data_f1/bbobexp_f1_DIM2.tdat"), tdat);
  EXPECT_EQ(read_file(folder / "data_f1/bbobexp_f1_DIM2.rdat"), header1 + header2);
  std::filesystem::remove_all(dir);
}

TEST(IohExport, JsonAndDatAsIohexperimentersAnalyzerWritesThem) {
  const auto dir = fresh_folder("ioh");
  const ExportOutput output = export_iohprofiler(hand_set(), dir);
  EXPECT_EQ(output.runs, 3u);
  ASSERT_EQ(output.notes.size(), 1u);
  const auto folder = dir / "cma_es";
  const auto bbob = nlohmann::json::parse(read_file(folder / "IOHprofiler_f1_Sphere.json"));
  EXPECT_EQ(bbob.at("suite"), "BBOB");
  EXPECT_EQ(bbob.at("function_id"), 1);
  EXPECT_EQ(bbob.at("function_name"), "Sphere");
  EXPECT_EQ(bbob.at("maximization"), false);
  EXPECT_EQ(bbob.at("algorithm").at("name"), "cma es");
  EXPECT_EQ(bbob.at("algorithm").at("info"), "gfobench solver cmaes: sigma0=0.3");
  EXPECT_EQ(bbob.at("attributes"), nlohmann::json({"evaluations", "raw_y"}));
  ASSERT_EQ(bbob.at("scenarios").size(), 1u);
  const auto& scenario = bbob.at("scenarios")[0];
  EXPECT_EQ(scenario.at("dimension"), 2);
  EXPECT_EQ(scenario.at("path"), "data_f1_Sphere/IOHprofiler_f1_DIM2.dat");
  ASSERT_EQ(scenario.at("runs").size(), 2u);
  const auto& run = scenario.at("runs")[0];
  EXPECT_EQ(run.at("instance"), 1);
  EXPECT_EQ(run.at("evals"), 25);
  EXPECT_EQ(run.at("best").at("evals"), 12);
  EXPECT_NEAR(run.at("best").at("y").get<double>(), 0.4, 1e-12);  // f - f_opt
  EXPECT_EQ(run.at("best").at("x"), nlohmann::json({0.5, -0.25}));
  EXPECT_EQ(scenario.at("runs")[1].at("instance"), 2);
  EXPECT_EQ(scenario.at("runs")[1].at("best").at("y"), 0.0);
  // Every improvement, then the last evaluation (25 and 24), raw_y with 10 decimals.
  EXPECT_EQ(read_file(folder / "data_f1_Sphere/IOHprofiler_f1_DIM2.dat"),
            "evaluations raw_y\n1 100.0000000000\n3 50.0000000000\n4 45.0000000000\n"
            "10 0.5000000000\n12 0.4000000000\n25 0.4000000000\n"
            "evaluations raw_y\n1 6.0000000000\n7 0.0000000000\n24 0.0000000000\n");

  // Not BBOB: its own function number (101), the family name, raw_y = f; the last
  // evaluation is an improvement, so no extra line.
  const auto other = nlohmann::json::parse(read_file(folder / "IOHprofiler_f101_sphere.json"));
  EXPECT_EQ(other.at("suite"), "gfobench");
  EXPECT_EQ(other.at("function_name"), "sphere");
  EXPECT_EQ(other.at("scenarios")[0].at("runs")[0].at("best").at("y"), 0.0625);
  EXPECT_EQ(read_file(folder / "data_f101_sphere/IOHprofiler_f101_DIM2.dat"),
            "evaluations raw_y\n1 0.2500000000\n2 0.0625000000\n");
  std::filesystem::remove_all(dir);
}

TEST(Export, RefusesResultSetsWithNothingToWrite) {
  campaign::ResultSet set = hand_set();
  set.trials.erase(set.trials.begin(), set.trials.begin() + 2);  // sphere-2 and no trace
  const auto dir = fresh_folder("nothing");
  try {
    export_coco(set, dir);
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("expected trials on BBOB problems"),
              std::string::npos);
  }
  set.trials.erase(set.trials.begin());  // only the trial without a trace
  EXPECT_THROW(export_iohprofiler(set, dir), std::invalid_argument);
  EXPECT_EQ(folder_name("a/b c"), "a_b_c");
  EXPECT_EQ(folder_name(".."), "_..");
  EXPECT_EQ(ioh_bbob_name(24), "LunacekBiRastrigin");
  EXPECT_THROW(ioh_bbob_name(25), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

// A label with quotes, commas and '=' cannot add fields to a COCO .info header: cocopp would
// read "x', funcId = 99, algId = 'evil" as funcId 99.
TEST(CocoExport, ALabelCannotAddInfoFields) {
  campaign::ResultSet set = hand_set();
  const std::string label = "x', funcId = 99, algId = 'evil";
  set.campaign.solvers[0].label = label;
  for (auto& trial : set.trials)
    trial.label = label;
  const auto dir = fresh_folder("info-label");
  export_coco(set, dir);
  const std::string info = read_file(dir / folder_name(label) / "bbobexp_f1.info");
  EXPECT_EQ(info.find("funcId = 99"), std::string::npos) << info;
  EXPECT_NE(info.find("funcId = 1, DIM = 2"), std::string::npos) << info;
  EXPECT_NE(info.find("algId = 'x__ funcId _ 99_ algId _ _evil'"), std::string::npos) << info;
  std::filesystem::remove_all(dir);
}

// Labels "cma es" and "cma_es" both map to folder cma_es: refused by both exports before
// anything is written, naming both (4 of 8 runs were lost before).
TEST(Export, LabelsThatShareAFolderAreRefused) {
  campaign::ResultSet set = hand_set();
  set.campaign.solvers.push_back({"cma_es", "cmaes", {{"sigma0", "0.3"}}});
  for (std::size_t i = 0; i < 4; ++i) {
    campaign::Trial trial = set.trials[i];
    trial.label = "cma_es";
    set.trials.push_back(trial);
  }
  const auto dir = fresh_folder("collide");
  for (const auto& exporter : {export_coco, export_iohprofiler}) {
    try {
      exporter(set, dir);
      ADD_FAILURE() << "expected a refusal";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what())
                    .find("solver labels 'cma es' and 'cma_es' both export to folder 'cma_es'"),
                std::string::npos)
          << error.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace gfo::data_export
