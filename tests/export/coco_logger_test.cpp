// gfobench's COCO export against the files COCO 2.8.2's own bbob logger wrote for the same
// evaluation sequences (tests/data/coco-logger/, README.md there): every file, byte for byte,
// once the x columns COCO writes below 7 variables are cut (a trace keeps no points).
#include <gfo/export/export.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <gfo/common/files.hpp>

namespace gfo::data_export {
namespace {

const std::filesystem::path kFixtures = GFO_COCO_LOGGER_DIR;
const std::string kLabel = "one-plus-one";

// The trials of sequences.txt, each trace made as gfobench's evaluator makes it: a point at
// every evaluation whose f is below the best so far.
campaign::ResultSet fixture_set() {
  campaign::ResultSet set;
  set.campaign.solvers = {{kLabel, "one-plus-one", {{"rule", "1/5th"}, {"seed", "1000+run"}}}};
  std::ifstream in(kFixtures / "sequences.txt");
  if (!in) throw std::runtime_error((kFixtures / "sequences.txt").string() + ": cannot be read");
  std::string line;
  std::uint64_t remaining = 0;
  double best = std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    if (line.starts_with("run ")) {
      if (remaining != 0) throw std::runtime_error("sequences.txt: a run ends early: " + line);
      std::string word, problem;
      fields >> word >> problem >> remaining;
      campaign::Trial trial;
      trial.label = kLabel;
      trial.solver_id = "one-plus-one";
      trial.repetition = 0;
      trial.run.problem = problem;
      trial.run.solver_id = "one-plus-one";
      trial.run.evaluations = remaining;
      trial.run.budget = remaining;
      trial.run.termination = Termination::budget_exhausted;
      set.campaign.problems.push_back(problem);
      set.trials.push_back(std::move(trial));
      best = std::numeric_limits<double>::infinity();
      continue;
    }
    if (set.trials.empty() || remaining == 0)
      throw std::runtime_error("sequences.txt: a value outside a run: " + line);
    double f = 0.0;
    fields >> f;
    RunResult& run = set.trials.back().run;
    const std::uint64_t evaluation = run.evaluations - remaining + 1;
    --remaining;
    if (std::isfinite(f) && f < best) {
      best = f;
      run.trace.push_back({evaluation, f});
      run.best_f = f;
    }
  }
  if (remaining != 0) throw std::runtime_error("sequences.txt: the last run ends early");
  return set;
}

// The dimension D of a data file bbobexp_fF_DIMD.*, 0 for others.
std::size_t dimension_of(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const auto at = name.find("_DIM");
  return at == std::string::npos ? 0 : std::stoul(name.substr(at + 4));
}

// A data file's lines cut after their fifth column (the header lines, starting '%', kept).
std::string without_x(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    if (!line.starts_with("%")) {
      std::size_t end = 0;
      for (int field = 0; field < 5 && end != std::string::npos; ++field)
        end = line.find(' ', end == 0 ? 0 : end + 1);
      if (end != std::string::npos) line.resize(end);
    }
    out += line + "\n";
  }
  if (!text.empty() && text.back() != '\n') out.pop_back();
  return out;
}

// "" when equal, else the first line that differs.
std::string first_difference(const std::string& expected, const std::string& actual) {
  if (expected == actual) return "";
  std::istringstream a(expected), b(actual);
  std::string la, lb;
  for (int number = 1;; ++number) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) break;
    if (la != lb || more_a != more_b)
      return "line " + std::to_string(number) + ":\n  COCO:     " + (more_a ? la : "(none)") +
             "\n  gfobench: " + (more_b ? lb : "(none)");
  }
  return "the same lines, but the file's last newline differs";
}

std::set<std::string> files_under(const std::filesystem::path& root) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file())
      files.insert(std::filesystem::relative(entry.path(), root).generic_string());
  return files;
}

TEST(CocoLoggerFixtures, ExportWritesTheFilesOfCocosBbobLogger) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gfo-coco-logger-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const ExportOutput output = export_coco(fixture_set(), dir);
  EXPECT_EQ(output.runs, 8u);
  EXPECT_TRUE(output.notes.empty());

  const auto expected_root = kFixtures / "coco";
  const auto actual_root = dir / kLabel;
  const std::set<std::string> expected_files = files_under(expected_root);
  ASSERT_EQ(expected_files.size(), 22u);  // 2 .info, 5 x (.dat, .tdat, .rdat, .mdat)
  EXPECT_EQ(files_under(actual_root), expected_files);
  for (const std::string& name : expected_files) {
    if (!std::filesystem::exists(actual_root / name)) continue;  // reported above
    std::string expected = read_file(expected_root / name);
    const std::string actual = read_file(actual_root / name);
    const std::size_t dimension = dimension_of(name);
    if (dimension > 0 && dimension < 7) expected = without_x(expected);
    if (const std::string difference = first_difference(expected, actual); !difference.empty())
      ADD_FAILURE() << name << ", " << difference;
  }
  std::filesystem::remove_all(dir);
}

// The cut leaves the 10-D files alone: they are compared as COCO wrote them.
TEST(CocoLoggerFixtures, TenDimensionalFilesHaveNoXColumns) {
  for (const char* name : {"data_f1/bbobexp_f1_DIM10.dat", "data_f1/bbobexp_f1_DIM10.tdat",
                           "data_f10/bbobexp_f10_DIM10.dat", "data_f10/bbobexp_f10_DIM10.tdat"}) {
    const std::string text = read_file(kFixtures / "coco" / name);
    EXPECT_EQ(without_x(text), text) << name;
  }
  EXPECT_NE(without_x(read_file(kFixtures / "coco/data_f1/bbobexp_f1_DIM2.dat")),
            read_file(kFixtures / "coco/data_f1/bbobexp_f1_DIM2.dat"));
}

}  // namespace
}  // namespace gfo::data_export
