// The studio's routes (studio/README.md): the catalogue, landscapes and watched runs here, the
// sessions' routes in sessions.cpp, the lessons' under their own route (lesson.hpp).
#include "studio/api_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include <gfo/common/json_parse.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/nlopt_methods.hpp>
#include <gfo/solvers/registry.hpp>
#include <gfo/solvers/result_json.hpp>
#include <gfo/studio/recording.hpp>

#include "studio/direct_rectangles.hpp"
#include "studio/http.hpp"

namespace gfo::studio {

using namespace detail;

namespace {

// A solver's state (solver_state.hpp) for the page: the fields of its kind only.
json state_json(const SolverState& state) {
  json value = {{"evaluations", state.evaluations}, {"kind", state.kind}};
  if (!state.note.empty()) value["note"] = state.note;
  if (!state.mean.empty()) {
    value["mean"] = state.mean;
    value["sigma"] = number_or_null(state.sigma);
  }
  if (!state.covariance.empty()) value["covariance"] = state.covariance;
  if (!state.points.empty()) value["points"] = state.points;
  if (!state.lower.empty()) {
    value["lower"] = state.lower;
    value["upper"] = state.upper;
  }
  return value;
}

// DIRECT's rectangles from the run's own points (direct_rectangles.hpp), each as
// [from, to or null, lower, upper, centre's evaluation].
json direct_json(const Problem& problem, const RecordedRun& run) {
  const std::vector<std::vector<double>> points = run.points();
  const std::vector<double> values = run.values();
  const DirectRectangles found = reconstruct_direct(problem.lower, problem.upper, points, values);
  json list = json::array();
  for (const auto& r : found.rectangles)
    list.push_back({r.from, r.to ? json(r.to) : json(nullptr), r.lower, r.upper, r.centre});
  return {{"rectangles", list}, {"followed", found.followed}, {"note", found.note}};
}

}  // namespace

Reply error_reply(int status, const std::string& message) {
  return json_reply({{"error", message}}, status);
}

Reply Api::State::landscape(const std::multimap<std::string, std::string>& query) {
  const auto problem_it = query.find("problem");
  if (problem_it == query.end()) refuse("query parameter 'problem' is missing; expected an id");
  const Problem problem = build_problem(problem_it->second);
  if (problem.dimension() != 2)
    refuse("problem '" + problem.id + "' has " + std::to_string(problem.dimension()) +
           " variables; the landscape is drawn for 2");
  std::size_t resolution = 101;
  if (const auto r = query.find("resolution"); r != query.end()) {
    json wrapped = {{"resolution", r->second}};
    try {
      wrapped["resolution"] = parse_json(r->second);
    } catch (const JsonParseError&) {
      // not a number: whole_field refuses the text itself
    }
    resolution = whole_field(wrapped, "resolution", 101, 2, limits.max_landscape_resolution);
  }
  std::vector<double> xs(resolution), ys(resolution);
  for (std::size_t i = 0; i < resolution; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(resolution - 1);
    xs[i] = i + 1 == resolution ? problem.upper[0]
                                : problem.lower[0] + t * (problem.upper[0] - problem.lower[0]);
    ys[i] = i + 1 == resolution ? problem.upper[1]
                                : problem.lower[1] + t * (problem.upper[1] - problem.lower[1]);
  }
  // Drawn, not searched: the objective is called directly (no solver is charged for it).
  json z = json::array();
  for (std::size_t j = 0; j < resolution; ++j) {
    json row = json::array();
    for (std::size_t i = 0; i < resolution; ++i) {
      const double point[2] = {xs[i], ys[j]};
      row.push_back(number_or_null(problem.objective(point)));
    }
    z.push_back(std::move(row));
  }
  return json_reply({{"problem", problem.id},
                     {"lower", problem.lower},
                     {"upper", problem.upper},
                     {"x", xs},
                     {"y", ys},
                     {"z", z},
                     {"best_known", problem.best_known ? json{{"value", problem.best_known->value},
                                                              {"x", problem.best_known->x}}
                                                       : json(nullptr)}});
}

Reply Api::State::search_run(const std::shared_ptr<Session>& session,
                             const std::string& body_text) {
  const json body = parse_body(body_text);
  check_fields(body, {"problem", "solver", "options", "budget", "seed", "points_per_step"});
  const RunOptions options = run_options(body, limits.max_search_budget, limits.max_run_seconds);
  const std::size_t per_step = whole_field(body, "points_per_step", 10, 1, 10000);
  auto problem = std::make_shared<Problem>(build_problem(string_field(body, "problem")));
  if (problem->dimension() != 2)
    refuse("problem '" + problem->id + "' has " + std::to_string(problem->dimension()) +
           " variables; the search view shows problems of 2");
  std::shared_ptr<Solver> solver =
      build_solver(string_field(body, "solver"), options_field(body, limits.max_search_budget),
                   problem->dimension());
  return jobs.submit(*session, [problem, solver, options, per_step] {
    const RecordedRun run = solve_recorded(*problem, *solver, options, per_step);
    json steps = json::array();
    for (const auto& step : run.steps) {
      json values = json::array();
      for (double f : step.f)
        values.push_back(number_or_null(f));
      steps.push_back({{"batch", step.batch},
                       {"first_evaluation", step.first_evaluation},
                       {"x", step.x},
                       {"f", values}});
    }
    json states = json::array();
    for (const auto& state : run.states)
      states.push_back(state_json(state));
    json reply = {{"result", to_json(run.result)},
                  {"solver_options", solver->options()},
                  {"points_per_step", run.points_per_step},
                  {"steps", steps},
                  {"states", states}};
    if (solver->id() == NloptDirect::id || solver->id() == NloptDirectL::id)
      reply["direct"] = direct_json(*problem, run);
    return reply;
  });
}

Reply Api::handle(const std::string& method, const std::string& path,
                  const std::multimap<std::string, std::string>& query, const std::string& body) {
  try {
    if (body.size() > state_->limits.max_request_bytes)
      refuse("the request has " + std::to_string(body.size()) + " bytes; the studio takes " +
                 std::to_string(state_->limits.max_request_bytes) + " at most",
             413);
    std::vector<std::string> parts;  // the path's segments after /api/
    for (std::size_t begin = 5; begin <= path.size();) {
      const std::size_t end = std::min(path.find('/', begin), path.size());
      parts.push_back(path.substr(begin, end - begin));
      begin = end + 1;
    }
    const auto is = [&](std::initializer_list<const char*> pattern) {
      if (parts.size() != pattern.size()) return false;
      std::size_t i = 0;
      for (const char* word : pattern) {
        if (std::string_view(word) != "*" && parts[i] != word) return false;
        ++i;
      }
      return true;
    };
    const bool get = method == "GET", post = method == "POST";
    if (get && is({"problems"})) return json_reply(state_->problems);
    if (get && is({"solvers"})) return json_reply(state_->solvers);
    if (get && is({"limits"}))
      return json_reply({{"max_budget", state_->limits.max_budget},
                         {"max_search_budget", state_->limits.max_search_budget},
                         {"max_run_seconds", state_->limits.max_run_seconds},
                         {"max_request_bytes", state_->limits.max_request_bytes},
                         {"max_landscape_resolution", state_->limits.max_landscape_resolution},
                         {"max_robot_rounds", state_->limits.max_robot_rounds},
                         {"max_connections", state_->limits.max_connections},
                         {"request_seconds", state_->limits.request_seconds}});
    if (get && is({"landscape"})) return state_->landscape(query);
    if (post && is({"sessions"})) return state_->sessions.create();
    if (parts.size() >= 3 && parts[0] == "sessions") {
      const auto session = state_->sessions.find(parts[1]);
      if (post && is({"sessions", "*", "runs"})) return state_->search_run(session, body);
      if (get && is({"sessions", "*", "jobs", "*"}))
        return state_->sessions.job(*session, parts[3]);
      if (parts.size() >= 4)
        for (const auto& lesson : state_->lessons)
          if (parts[2] == lesson->route()) {
            const std::vector<std::string> rest(parts.begin() + 3, parts.end());
            if (auto reply = lesson->handle(method, rest, session, body, state_->context))
              return std::move(*reply);
          }
    }
    return error_reply(404, "no API route " + method + " " + quoted_prefix(path) +
                                "; the routes are listed in studio/README.md");
  } catch (const Refusal& refusal) {
    return error_reply(refusal.status, refusal.what());
  }
  // Any other exception is a defect of the studio: answer_request (server.cpp) writes its
  // message, which may name files of this machine, to the studio's output and replies 500
  // without it.
}

}  // namespace gfo::studio
