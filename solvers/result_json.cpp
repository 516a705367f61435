#include <gfo/solvers/result_json.hpp>

#include <cmath>

#include <gfo/common/json_number.hpp>
namespace gfo {

namespace {

double number_or_infinity(const nlohmann::json& value) {
  return value.is_null() ? std::numeric_limits<double>::infinity() : value.get<double>();
}

}  // namespace

nlohmann::json to_json(const RunResult& r) {
  nlohmann::json trace = nlohmann::json::array();
  for (const auto& point : r.trace)
    trace.push_back({point.evaluation, point.best_f});
  nlohmann::json json = {
      {"problem", r.problem},
      {"solver", r.solver_id},
      {"seed", r.seed},
      {"budget", r.budget},
      {"evaluations", r.evaluations},
      {"best_f", number_or_null(r.best_f)},
      {"best_x", r.best_x},
      {"termination", std::string(to_string(r.termination))},
      {"message", r.message},
      {"wall_seconds", r.wall_seconds},
      {"cpu_seconds", r.cpu_seconds},
      {"objective_seconds", r.objective_seconds},
      {"trace", trace},
  };
  if (!r.sampled_points.empty()) json["sampled_points"] = r.sampled_points;
  return json;
}

RunResult run_result_from_json(const nlohmann::json& json) {
  RunResult r;
  r.problem = json.at("problem").get<std::string>();
  r.solver_id = json.at("solver").get<std::string>();
  r.seed = whole_number<std::uint64_t>(json.at("seed"), "seed");
  r.budget = whole_number<std::uint64_t>(json.at("budget"), "budget");
  r.evaluations = whole_number<std::uint64_t>(json.at("evaluations"), "evaluations");
  r.best_f = number_or_infinity(json.at("best_f"));
  r.best_x = json.at("best_x").get<std::vector<double>>();
  r.termination = termination_from_string(json.at("termination").get<std::string>());
  r.message = json.value("message", "");
  r.wall_seconds = json.at("wall_seconds").get<double>();
  r.cpu_seconds = json.at("cpu_seconds").get<double>();
  r.objective_seconds = json.at("objective_seconds").get<double>();
  for (const auto& point : json.at("trace"))
    r.trace.push_back({whole_number<std::uint64_t>(point.at(0), "a trace point's evaluations"),
                       point.at(1).get<double>()});
  if (json.contains("sampled_points"))
    r.sampled_points = json.at("sampled_points").get<std::vector<std::vector<double>>>();
  return r;
}

}  // namespace gfo
