#include <gfo/report/report_section.hpp>

#include <stdexcept>

#include <gfo/common/files.hpp>

#include "report/sections/sections.hpp"

namespace gfo::report {

std::string HtmlWriter::escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void HtmlWriter::tables(std::string_view html) {
  for (std::size_t at = 0;;) {
    const std::size_t open = html.find("<table", at);
    if (open == std::string_view::npos) {
      text_ += html.substr(at);
      return;
    }
    const std::size_t close = html.find("</table>", open);
    const std::size_t end = close == std::string_view::npos ? html.size() : close + 8;
    text_ += html.substr(at, open - at);
    text_ += "<div class=\"scroll\">";
    text_ += html.substr(open, end - open);
    text_ += "</div>";
    at = end;
  }
}

void HtmlWriter::figure(std::string_view file, std::string_view caption) {
  text_ += detail::figure_html(file, caption);
}

ReportContext::ReportContext(const campaign::ResultSet& results, const ReportOptions& options,
                             ReportOutput& output)
    : results_(results), options_(options), output_(output), analysis_(campaign::analyze(results)) {
  const std::vector<SeriesStyle> styles = solver_styles(analysis_.solvers);
  for (std::size_t i = 0; i < analysis_.solvers.size(); ++i) {
    series_[analysis_.solvers[i]] = styles[i];
    styles_[analysis_.solvers[i]] = gnuplot_style(styles[i]);
  }
  for (const auto& group : analysis_.groups)
    trials_[{group.problem, group.solver_label}] = group.trials;
}

const Trials* ReportContext::trials(const std::string& problem, const std::string& solver) const {
  const auto found = trials_.find({problem, solver});
  return found == trials_.end() ? nullptr : &found->second;
}

SeriesStyle ReportContext::series(const std::string& label) const {
  const auto found = series_.find(label);
  return found != series_.end() ? found->second : solver_style(label);
}

std::string ReportContext::plot(const std::string& name, const std::string& data,
                                const std::string& script, int width, int height) {
  const auto dir = options_.out_dir;
  write_file_atomically(dir / (name + ".dat"), data);
  std::string full =
      "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
      " noenhanced font 'DejaVu Sans,10'\n" + "set output " + gnuplot_string(name + ".png") + "\n" +
      "datafile = " + gnuplot_string(name + ".dat") + "\n" + script + "\nunset output\n";
  write_file_atomically(dir / (name + ".gp"), full);
  run_gnuplot(dir / (name + ".gp"), options_.gnuplot);
  output_.images.push_back(dir / (name + ".png"));
  return name + ".png";
}

void ReportContext::note(std::string text) {
  output_.notes.push_back(std::move(text));
}

std::optional<Problem> ReportContext::problem(const std::string& id) const {
  return options_.problem_lookup ? options_.problem_lookup(id) : lookup_registered_problem(id);
}

namespace {

std::vector<PageSection>& registered_page_sections() {
  static std::vector<PageSection> sections = {detail::overview_section(), detail::bbob_section(),
                                              detail::all_problems_section(),
                                              detail::problems_section()};
  return sections;
}

std::vector<ProblemSection>& registered_problem_sections() {
  static std::vector<ProblemSection> sections = {
      detail::summary_section(), detail::robot_apr20_section(), detail::landscape_section()};
  return sections;
}

template <typename Section>
void add_section(std::vector<Section>& sections, Section section, const char* kind) {
  if (section.name.empty()) throw std::invalid_argument(std::string(kind) + " with no name");
  if (!section.write)
    throw std::invalid_argument(std::string(kind) + " '" + section.name +
                                "' has no write function");
  for (const auto& known : sections)
    if (known.name == section.name)
      throw std::invalid_argument(std::string(kind) + " '" + section.name +
                                  "' is already registered");
  sections.push_back(std::move(section));
}

}  // namespace

const std::vector<PageSection>& page_sections() {
  return registered_page_sections();
}

const std::vector<ProblemSection>& problem_sections() {
  return registered_problem_sections();
}

void register_page_section(PageSection section) {
  add_section(registered_page_sections(), std::move(section), "page section");
}

void register_problem_section(ProblemSection section) {
  add_section(registered_problem_sections(), std::move(section), "problem section");
}

}  // namespace gfo::report
