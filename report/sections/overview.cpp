// The page's head: the campaign, its solvers with their options, the machine.
#include "report/sections/sections.hpp"

namespace gfo::report::detail {

PageSection overview_section() {
  return {"overview", [](ReportContext& context, HtmlWriter& page) {
            const campaign::ResultSet& results = context.results();
            const auto& spec = results.campaign;
            std::string body =
                "<h1>gfobench report: " + html(spec.name.empty() ? "campaign" : spec.name) +
                "</h1>\n";
            body += "<p>" + std::to_string(results.trials.size()) +
                    " trials: " + std::to_string(context.problems().size()) + " problems, " +
                    std::to_string(context.solvers().size()) + " solvers, " +
                    std::to_string(spec.repetitions.size()) + " repetitions, budget " +
                    campaign::budget_description(spec) + ". Results: <code>" +
                    html(context.options().source) + "</code>.</p>\n";
            body += "<table><tr><th>solver</th><th>id</th><th>options</th></tr>\n";
            for (const auto& s : spec.solvers) {
              std::string options_text;  // "name=value, name=value": wraps between options
              for (const auto& [name, value] : s.options)
                options_text += (options_text.empty() ? "" : ", ") + name + "=" + value;
              body += "<tr><td class=\"name\">" + html(s.label) + "</td><td class=\"name\">" +
                      html(s.id) + "</td><td class=\"text\">" + html(options_text) + "</td></tr>\n";
            }
            body += "</table>\n<table><tr><th>machine</th><th></th></tr>\n";
            for (const auto& [key, value] : results.machine.items())
              body += "<tr><td>" + html(key) + "</td><td class=\"text\">" +
                      html(value.is_string() ? value.get<std::string>() : value.dump()) +
                      "</td></tr>\n";
            body += "</table>\n";
            page.tables(body);
          }};
}

}  // namespace gfo::report::detail
