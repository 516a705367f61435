// The report's built-in sections (gfo/report/report_section.hpp lists them in page order) and
// what several of them draw with. Each is in a file of its own here, but for the sections of a
// problem family, which live with the family: bbob_section in problems/bbob/report_section.cpp,
// robot_apr20_section in problems/robot_apr20/report_section.cpp.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <gfo/report/report_section.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo::report::detail {

PageSection overview_section();
PageSection bbob_section();
PageSection all_problems_section();
PageSection problems_section();

ProblemSection summary_section();
ProblemSection robot_apr20_section();
ProblemSection landscape_section();

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline std::string html(std::string_view text) {
  return HtmlWriter::escape(text);
}

// <figure> of an image with its caption, as HtmlWriter::figure writes it.
std::string figure_html(std::string_view file, std::string_view caption);

// "set format x '10^%T'" for a log x axis from `low` to `high`, whose tics are then powers of
// ten: short labels that do not run into each other ("100000" beside "1e+06" did). Nothing for
// a range within one decade, whose tics are not all powers of ten.
std::string log_x_labels(double low, double high);

// `text` with every character but letters and digits as '-'.
std::string slug(std::string_view text);

// Evaluation counts from 1 to budget, about `count` of them evenly spaced in log scale.
std::vector<std::uint64_t> log_grid(std::uint64_t budget, int count = 80);

// Best value so far after `evaluation` evaluations, from the trace of improvements.
double best_so_far(const RunResult& run, std::uint64_t evaluation);

// The trial with the lowest best value among those with a best point; nullptr when none has.
const campaign::Trial* best_trial(const Trials& trials);

// Runtime ECDF of every solver over `problems`: the share of (trial, target) pairs solved
// after e evaluations. Returns the image's file, "" when no solver has targets there.
std::string ecdf_plot(ReportContext& context, const std::vector<std::string>& problems,
                      std::uint64_t budget, const std::string& name, const std::string& title);

}  // namespace gfo::report::detail
