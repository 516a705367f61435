#include <gfo/campaign/results.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include <gfo/common/files.hpp>
#include <gfo/common/json_number.hpp>
#include <gfo/common/json_parse.hpp>
#include <gfo/solvers/result_json.hpp>

namespace gfo::campaign {

namespace {

std::string describe_json_error(const std::exception& error) {
  // nlohmann's messages start with "[json.exception.type_error.302] "; the rest is the useful part.
  std::string text = error.what();
  if (text.rfind("[json.exception.", 0) == 0) {
    const auto space = text.find("] ");
    if (space != std::string::npos) text = text.substr(space + 2);
  }
  return text;
}

std::string number_text(double value) {
  return nlohmann::json(value).dump();  // shortest round-trip form; inf and NaN as null
}

std::string describe_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+infinity" : "-infinity";
  return number_text(value);
}

// Which trial: its index and key, for messages.
std::string trial_name(std::size_t index, const Trial& trial) {
  return "trial " + std::to_string(index) + " (problem " + trial.problem() + ", solver " +
         trial.label + ", seed " + std::to_string(trial.run.seed) + ", repetition " +
         std::to_string(trial.repetition) + ")";
}

void check_campaign(const CampaignSpec& campaign) {
  if (campaign.name.empty())
    throw std::invalid_argument("campaign: field 'name' is empty; expected the campaign's name");
  for (const auto& [problem, targets] : campaign.targets) {
    if (problem.empty())
      throw std::invalid_argument(
          "campaign: 'targets' has an empty problem id; expected problem ids as keys");
    for (double target : targets)
      if (!std::isfinite(target))
        throw std::invalid_argument("campaign: a target of " + problem + " is " +
                                    describe_number(target) + "; expected finite numbers");
  }
  if (campaign.max_wall_seconds &&
      !(*campaign.max_wall_seconds > 0.0 && std::isfinite(*campaign.max_wall_seconds)))
    throw std::invalid_argument("campaign: max_wall_seconds is " +
                                describe_number(*campaign.max_wall_seconds) +
                                "; expected a positive number of seconds, or null");
}

// The consistency of one trial with itself and its campaign (see load_results's contract).
void check_trial(const Trial& trial, const CampaignSpec& campaign) {
  const RunResult& run = trial.run;
  // A trial of this campaign: its problem, solver label and repetition are the campaign's.
  if (std::find(campaign.problems.begin(), campaign.problems.end(), trial.problem()) ==
      campaign.problems.end())
    throw std::invalid_argument("problem " + trial.problem() +
                                " is not one of the campaign's problems; expected a trial of it");
  if (std::none_of(campaign.solvers.begin(), campaign.solvers.end(),
                   [&](const SolverEntry& entry) { return entry.label == trial.label; }))
    throw std::invalid_argument("solver '" + trial.label +
                                "' is not a label of the campaign's solvers; expected a trial "
                                "of it");
  if (std::find(campaign.repetitions.begin(), campaign.repetitions.end(), trial.repetition) ==
      campaign.repetitions.end())
    throw std::invalid_argument("repetition " + std::to_string(trial.repetition) +
                                " is not one of the campaign's repetitions; expected a trial of "
                                "it");
  if (run.evaluations > run.budget)
    throw std::invalid_argument("evaluations is " + std::to_string(run.evaluations) +
                                ", above the trial's budget " + std::to_string(run.budget) +
                                "; expected evaluations <= budget");
  // With a budget per dimension the trial's budget is that times its problem's dimension.
  if (!campaign.budget_per_dimension && run.budget > campaign.budget)
    throw std::invalid_argument("budget is " + std::to_string(run.budget) +
                                ", above the campaign's budget " + std::to_string(campaign.budget) +
                                "; expected a trial budget <= the campaign's");
  const std::pair<const char*, double> times[] = {{"wall_seconds", run.wall_seconds},
                                                  {"cpu_seconds", run.cpu_seconds},
                                                  {"objective_seconds", run.objective_seconds}};
  for (const auto& [name, seconds] : times)
    if (!std::isfinite(seconds) || seconds < 0.0)
      throw std::invalid_argument(std::string(name) + " is " + describe_number(seconds) +
                                  "; expected a finite time >= 0");
  if (std::isnan(run.best_f))
    throw std::invalid_argument("best_f is NaN; expected a number, or null for no feasible point");
  for (std::size_t i = 0; i < run.trace.size(); ++i) {
    const TracePoint& point = run.trace[i];
    const std::string where = "trace point " + std::to_string(i) + " ([" +
                              std::to_string(point.evaluation) + ", " +
                              describe_number(point.best_f) + "])";
    if (point.evaluation == 0 || point.evaluation > run.evaluations)
      throw std::invalid_argument(where + ": evaluation " + std::to_string(point.evaluation) +
                                  " is outside 1.." + std::to_string(run.evaluations) +
                                  "; expected an evaluation of the trial");
    if (std::isnan(point.best_f))
      throw std::invalid_argument(where + ": best_f is NaN; expected a number");
    if (i == 0) continue;
    const TracePoint& before = run.trace[i - 1];
    if (point.evaluation <= before.evaluation)
      throw std::invalid_argument(where + ": evaluation " + std::to_string(point.evaluation) +
                                  " does not follow " + std::to_string(before.evaluation) +
                                  "; expected evaluations increasing");
    if (point.best_f > before.best_f)
      throw std::invalid_argument(where + ": best_f " + describe_number(point.best_f) +
                                  " is above the previous " + describe_number(before.best_f) +
                                  "; expected best-so-far values non-increasing");
  }
  for (const auto& hit : trial.evaluations_to_target) {
    if (!std::isfinite(hit.target))
      throw std::invalid_argument("evaluations_to_target: a target is " +
                                  describe_number(hit.target) + "; expected finite targets");
    if (hit.evaluations && (*hit.evaluations == 0 || *hit.evaluations > run.evaluations))
      throw std::invalid_argument("evaluations_to_target: target " + number_text(hit.target) +
                                  " reached at evaluation " + std::to_string(*hit.evaluations) +
                                  ", outside 1.." + std::to_string(run.evaluations) +
                                  "; expected an evaluation of the trial or null");
  }
}

}  // namespace

void check_trial_consistency(const Trial& trial, const CampaignSpec& campaign) {
  check_trial(trial, campaign);
}

nlohmann::json to_json(const Trial& trial) {
  nlohmann::json json = gfo::to_json(trial.run);
  json["solver"] = trial.label;
  json["solver_id"] = trial.solver_id;
  json["repetition"] = trial.repetition;
  nlohmann::json hits = nlohmann::json::array();
  for (const auto& hit : trial.evaluations_to_target)
    hits.push_back({{"target", hit.target},
                    {"evaluations", hit.evaluations ? nlohmann::json(*hit.evaluations)
                                                    : nlohmann::json(nullptr)}});
  json["evaluations_to_target"] = hits;
  if (trial.host) json["host"] = *trial.host;
  if (trial.rank) json["rank"] = *trial.rank;
  if (trial.block) json["block"] = *trial.block;
  return json;
}

Trial trial_from_json(const nlohmann::json& json) {
  if (!json.is_object())
    throw std::invalid_argument("a trial must be an object, not " + json.dump());
  Trial trial;
  try {
    trial.run = run_result_from_json(json);
    trial.label = json.at("solver").get<std::string>();
    trial.solver_id = json.at("solver_id").get<std::string>();
    trial.run.solver_id = trial.solver_id;
    trial.repetition = whole_number<std::uint64_t>(json.at("repetition"), "repetition");
    for (const auto& hit : json.at("evaluations_to_target")) {
      TargetHit parsed;
      parsed.target = hit.at("target").get<double>();
      if (!hit.at("evaluations").is_null())
        parsed.evaluations =
            whole_number<std::uint64_t>(hit.at("evaluations"), "a target hit's evaluations");
      trial.evaluations_to_target.push_back(parsed);
    }
    if (json.contains("host")) trial.host = json.at("host").get<std::string>();
    if (json.contains("rank")) trial.rank = whole_number<int>(json.at("rank"), "rank");
    if (json.contains("block")) trial.block = whole_number<std::size_t>(json.at("block"), "block");
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(describe_json_error(error));
  }
  return trial;
}

nlohmann::json to_json(const ResultSet& results) {
  nlohmann::json trials = nlohmann::json::array();
  for (const auto& trial : results.trials)
    trials.push_back(to_json(trial));
  nlohmann::json json = {{"format", std::string(kResultsFormat)},
                         {"machine", results.machine},
                         {"campaign", to_json(results.campaign)},
                         {"trials", trials}};
  if (!results.machines.empty()) json["machines"] = results.machines;
  if (!results.conditions.empty()) json["conditions"] = to_json(results.conditions);
  return json;
}

ResultSet result_set_from_json(const nlohmann::json& json, const std::string& source) {
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(source + ": " + what);
  };
  if (!json.is_object())
    throw fail("expected a JSON object with format, machine, campaign, trials");
  if (!json.contains("format") || !json.at("format").is_string())
    throw fail("no \"format\" field; expected \"" + std::string(kResultsFormat) + "\"");
  if (json.at("format").get<std::string>() != kResultsFormat)
    throw fail("format is \"" + json.at("format").get<std::string>() +
               "\"; this gfobench reads \"" + std::string(kResultsFormat) + "\"");
  ResultSet results;
  results.machine = json.value("machine", nlohmann::json::object());
  if (json.contains("machines")) {
    if (!json.at("machines").is_array())
      throw fail("\"machines\" must be a list of host descriptions");
    for (const auto& machine : json.at("machines"))
      results.machines.push_back(machine);
  }
  if (json.contains("conditions")) {
    try {
      results.conditions = conditions_from_json(json.at("conditions"));
    } catch (const std::exception& error) {
      throw fail("conditions: " + describe_json_error(error));
    }
  }
  if (!json.contains("campaign")) throw fail("no \"campaign\" object");
  try {
    results.campaign = campaign_from_json(json.at("campaign"));
    check_campaign(results.campaign);
  } catch (const std::exception& error) {
    throw fail(describe_json_error(error));
  }
  if (!json.contains("trials") || !json.at("trials").is_array()) throw fail("no \"trials\" list");
  const auto& trials = json.at("trials");
  // A repetition is one trial, whatever its seed: two seeds for one repetition are two runs of
  // it, one of which merge or compare would drop.
  using Key = std::tuple<std::string, std::string, std::uint64_t>;
  std::map<Key, std::size_t> seen;  // trial key -> index of its first trial
  for (std::size_t i = 0; i < trials.size(); ++i) {
    try {
      results.trials.push_back(trial_from_json(trials[i]));
    } catch (const std::exception& error) {
      throw fail("trial " + std::to_string(i) + ": " + describe_json_error(error));
    }
    const Trial& trial = results.trials.back();
    try {
      check_trial(trial, results.campaign);
    } catch (const std::exception& error) {
      throw fail(trial_name(i, trial) + ": " + error.what());
    }
    const auto [first, added] =
        seen.emplace(Key{trial.problem(), trial.label, trial.repetition}, i);
    if (!added)
      throw fail(trial_name(i, trial) + ": a duplicate of trial " + std::to_string(first->second) +
                 " (the same problem, solver and repetition); expected one trial per (problem, "
                 "solver, repetition)");
  }
  return results;
}

ResultSet load_results(const std::filesystem::path& file_or_dir) {
  std::filesystem::path file = file_or_dir;
  if (std::filesystem::is_directory(file)) file /= "results.json";
  std::string text;
  try {
    text = read_file(file);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string(error.what()) +
                             "; expected a results.json written by 'gfobench run' or its folder");
  }
  nlohmann::json json;
  try {
    json = parse_json(text);
  } catch (const JsonParseError& error) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + error.what());
  }
  return result_set_from_json(json, file.string());
}

void save_results_atomically(const ResultSet& results, const std::filesystem::path& file) {
  // Indented at the top, one line per trial: half the size of a fully indented file, and a
  // baseline's diff in git shows which trials changed.
  std::string text = "{\n\"format\": " + nlohmann::json(kResultsFormat).dump() + ",\n";
  text += "\"machine\": " + results.machine.dump(1) + ",\n";
  if (!results.machines.empty())
    text += "\"machines\": " + nlohmann::json(results.machines).dump(1) + ",\n";
  if (!results.conditions.empty())
    text += "\"conditions\": " + to_json(results.conditions).dump(1) + ",\n";
  text += "\"campaign\": " + to_json(results.campaign).dump(1) + ",\n\"trials\": [";
  for (std::size_t i = 0; i < results.trials.size(); ++i)
    text += (i == 0 ? "\n" : ",\n") + to_json(results.trials[i]).dump();
  text += "\n]\n}\n";
  write_file_atomically(file, text);
}

}  // namespace gfo::campaign
