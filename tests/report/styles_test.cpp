// Solver styles in plots: every registered solver has its own colour and dash, the same in
// every report, and labels outside the registry get distinct styles that do not move the
// registered ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gfo/report/gnuplot.hpp>
#include <gfo/solvers/registry.hpp>

namespace gfo::report {
namespace {

std::vector<std::string> registered_ids() {
  std::vector<std::string> ids;
  for (const auto& info : solver_infos())
    ids.push_back(info.id);
  return ids;
}

TEST(SolverStyles, EveryRegisteredSolverHasItsOwnStyle) {
  const auto ids = registered_ids();
  ASSERT_LE(ids.size(), kSolverColours * kSolverDashes);
  std::set<std::pair<std::string, int>> seen;
  for (const auto& id : ids) {
    const SeriesStyle style = solver_style(id);
    EXPECT_EQ(style.colour.size(), 7u) << id;
    EXPECT_GE(style.dash, 1);
    EXPECT_LE(style.dash, static_cast<int>(kSolverDashes));
    EXPECT_TRUE(seen.insert({style.colour, style.dash}).second) << id << " shares its style";
  }
}

TEST(SolverStyles, AReportKeepsEachSolversStyleWhateverElseItShows) {
  const auto ids = registered_ids();
  // A report of a few solvers in another order, with labels of their own.
  const std::vector<std::string> labels = {"pagmo-de1220", "ga-box",    "cmaes",
                                           "cmaes-ipop",   "mc",        "pagmo-cmaes-ipop",
                                           "nlopt-bobyqa", "my-solver", "ga"};
  const auto styles = solver_styles(labels);
  ASSERT_EQ(styles.size(), labels.size());
  std::set<std::pair<std::string, int>> seen;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_TRUE(seen.insert({styles[i].colour, styles[i].dash}).second) << labels[i];
    if (std::find(ids.begin(), ids.end(), labels[i]) != ids.end()) {
      EXPECT_EQ(styles[i], solver_style(labels[i])) << labels[i] << " moved";
    }
  }
  // The same labels give the same styles in every report.
  EXPECT_EQ(solver_styles(labels), styles);
  // All registered solvers at once, plus labels: still all distinct.
  auto everything = ids;
  everything.insert(everything.end(), {"ga-box", "cmaes-ipop", "x", "y", "z"});
  const auto all_styles = solver_styles(everything);
  std::set<std::pair<std::string, int>> all_seen;
  for (const auto& style : all_styles)
    EXPECT_TRUE(all_seen.insert({style.colour, style.dash}).second);
}

TEST(SolverStyles, GnuplotOptionsNameColourAndDash) {
  EXPECT_EQ(gnuplot_style({"#0072B2", 3}), " lc rgb '#0072B2' dt 3");
}

}  // namespace
}  // namespace gfo::report
