// GOOD's interval reduction on the APR 20 robot, a lesson of the studio (lesson.hpp): per
// session and case the rounds run so far, the intervals of the last one and the best designs;
// a round runs robot-apr20-caseC over the intervals it is given (a problem id with
// <variable>_min/_max parameters); the rounds export as a campaign file and as JSON.
#include "studio/lesson.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include <gfo/campaign/campaign_file.hpp>
#include <gfo/common/format.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/problems/robot_apr20.hpp>
#include <gfo/studio/recording.hpp>

#include "studio/api_support.hpp"
#include "studio/http.hpp"

namespace gfo::studio::detail {
namespace {

// A design found in a robot round, for the "best designs so far" of GOOD's interval display.
struct Design {
  std::vector<double> x;
  double fav;
  std::size_t round;
};

constexpr std::size_t kBestDesigns = 10;

struct RobotCase {
  int case_number = 1;
  std::vector<double> lower, upper;  // the intervals of the last round (Table 1's at first)
  std::vector<json> rounds;
  std::vector<Design> best;        // the kBestDesigns lowest fav of all rounds, lowest first
  std::size_t pending_rounds = 0;  // queued or running: counted against the cap when asked for
};

struct RobotState : LessonState {
  std::map<int, RobotCase> cases;
};

// Keeps the kBestDesigns best of `designs` plus `more`, distinct points only.
void merge_best(std::vector<Design>& designs, std::vector<Design> more) {
  designs.insert(designs.end(), std::make_move_iterator(more.begin()),
                 std::make_move_iterator(more.end()));
  std::stable_sort(designs.begin(), designs.end(),
                   [](const Design& a, const Design& b) { return a.fav < b.fav; });
  std::vector<Design> kept;
  for (auto& design : designs) {
    if (kept.size() == kBestDesigns) break;
    const bool seen = std::any_of(kept.begin(), kept.end(),
                                  [&](const Design& other) { return other.x == design.x; });
    if (!seen) kept.push_back(std::move(design));
  }
  designs = std::move(kept);
}

json designs_json(const std::vector<Design>& designs) {
  json list = json::array();
  for (const auto& design : designs)
    list.push_back({{"x", design.x}, {"fav", design.fav}, {"round", design.round}});
  return list;
}

RobotApr20Box table1_box(int case_number) {
  return robot_apr20_table1_box(robot_apr20_case_config(case_number).spring2);
}

// The problem id of a case over the intervals [lower, upper]: a parameter for every end that
// is not Table 1's.
std::string robot_problem_id(int case_number, const std::vector<double>& lower,
                             const std::vector<double>& upper) {
  const RobotApr20Box box = table1_box(case_number);
  ParameterMap parameters;
  for (std::size_t i = 0; i < box.variables.size(); ++i) {
    if (lower[i] != box.lower[i])
      parameters.emplace(box.variables[i].name + "_min", format_real(lower[i]));
    if (upper[i] != box.upper[i])
      parameters.emplace(box.variables[i].name + "_max", format_real(upper[i]));
  }
  const std::string base = "robot-apr20-case" + std::to_string(case_number);
  return parameters.empty() ? base : base + ":" + format_parameter_list(parameters);
}

json robot_case_json(const RobotCase& state) {
  const RobotApr20Box box = table1_box(state.case_number);
  const double table2_fav = robot_apr20_table2_fav(state.case_number);
  return {{"case", state.case_number},
          {"problem", "robot-apr20-case" + std::to_string(state.case_number)},
          {"variables", variables_json(box.variables)},
          {"table1", {{"lower", box.lower}, {"upper", box.upper}}},
          {"table2",
           {{"design", robot_apr20_table2_design(state.case_number)},
            {"fav", number_or_null(table2_fav)}}},
          {"intervals", {{"lower", state.lower}, {"upper", state.upper}}},
          {"rounds", state.rounds},
          {"best_designs", designs_json(state.best)}};
}

std::string robot_campaign_toml(const RobotCase& state) {
  campaign::CampaignSpec spec;
  spec.name = "studio-robot-apr20-case" + std::to_string(state.case_number);
  spec.file = "gfobench studio, the rounds of one session";
  spec.budget = 0;
  std::set<std::uint64_t> seeds;
  std::string commands;
  for (const auto& round : state.rounds) {
    const std::string problem = round["problem"];
    if (std::find(spec.problems.begin(), spec.problems.end(), problem) == spec.problems.end())
      spec.problems.push_back(problem);
    campaign::SolverEntry entry;
    entry.id = round["solver"];
    entry.options = round["options_given"].get<ParameterMap>();
    const auto same = std::find_if(spec.solvers.begin(), spec.solvers.end(), [&](const auto& s) {
      return s.id == entry.id && s.options == entry.options;
    });
    if (same == spec.solvers.end()) {
      const bool id_taken = std::any_of(spec.solvers.begin(), spec.solvers.end(),
                                        [&](const auto& s) { return s.label == entry.id; });
      entry.label =
          id_taken ? entry.id + "-round" + std::to_string(round["round"].get<int>()) : entry.id;
      spec.solvers.push_back(entry);
    }
    spec.budget = std::max<std::uint64_t>(spec.budget, round["budget"].get<std::uint64_t>());
    seeds.insert(round["seed"].get<std::uint64_t>());
    std::string command = "gfobench solve --problem '" + problem + "' --solver " + entry.id +
                          " --budget " + std::to_string(round["budget"].get<std::uint64_t>()) +
                          " --seed " + std::to_string(round["seed"].get<std::uint64_t>());
    for (const auto& [key, value] : entry.options)
      command += " --set " + key + "=" + value;
    const json& fav = round["fav"];
    commands += "#   round " + std::to_string(round["round"].get<int>()) + ": " + command +
                "  (fav " + (fav.is_number() ? format_real(fav.get<double>()) : "none") + " N)\n";
  }
  spec.repetitions.assign(seeds.begin(), seeds.end());
  std::string text =
      "# The rounds of a gfobench studio session on robot-apr20-case" +
      std::to_string(state.case_number) +
      ": each narrowed box is a problem id with <variable>_min/_max parameters.\n"
      "# The campaign runs every box with every solver of the rounds, at the largest budget, "
      "with the rounds' seeds as repetitions\n"
      "# (a campaign derives each trial's seed from them). Each round itself, exactly:\n" +
      commands;
  return text + campaign::to_toml(spec);
}

class RobotLesson : public Lesson {
 public:
  std::string route() const override { return "robot"; }

  json problems() const override {
    json robot = json::array();
    for (int c = 1; c <= 4; ++c) {
      const Problem problem = make_problem("robot-apr20-case" + std::to_string(c));
      robot.push_back({{"id", problem.id},
                       {"case", c},
                       {"dimension", problem.dimension()},
                       {"description", problem.description}});
    }
    return robot;
  }

  std::optional<Reply> handle(const std::string& method, const std::vector<std::string>& rest,
                              const std::shared_ptr<Session>& session, const std::string& body,
                              LessonContext& ctx) override {
    const int case_number = case_of(rest[0]);
    const bool get = method == "GET", post = method == "POST";
    if (get && rest.size() == 1) return robot_state(session, case_number, ctx);
    if (rest.size() != 2) return std::nullopt;
    if (post && rest[1] == "rounds") return robot_round(session, case_number, body, ctx);
    if (get && rest[1] == "export.toml") return robot_export(session, case_number, true, ctx);
    if (get && rest[1] == "export.json") return robot_export(session, case_number, false, ctx);
    return std::nullopt;
  }

 private:
  static int case_of(const std::string& text) {
    if (text.size() == 1 && text[0] >= '1' && text[0] <= '4') return text[0] - '0';
    refuse("robot case '" + quoted_prefix(text) + "' is unknown; expected 1, 2, 3 or 4", 404);
  }

  // The state of a case in a session, made at Table 1's box on first use. Caller holds mutex.
  static RobotCase& robot_case(Session& session, int case_number) {
    auto& slot = session.lessons["robot"];
    if (!slot) slot = std::make_unique<RobotState>();
    auto [it, made] = static_cast<RobotState&>(*slot).cases.try_emplace(case_number);
    if (made) {
      const RobotApr20Box box = table1_box(case_number);
      it->second.case_number = case_number;
      it->second.lower = box.lower;
      it->second.upper = box.upper;
    }
    return it->second;
  }

  Reply robot_round(const std::shared_ptr<Session>& session, int case_number,
                    const std::string& body_text, LessonContext& ctx) {
    const json body = parse_body(body_text);
    check_fields(body, {"solver", "options", "budget", "seed", "lower", "upper"});
    const RunOptions options = run_options(body, ctx.limits.max_budget, ctx.limits.max_run_seconds);
    const RobotApr20Box box = table1_box(case_number);
    const std::size_t n = box.variables.size();
    const std::vector<double> lower = numbers_field(body, "lower", n);
    const std::vector<double> upper = numbers_field(body, "upper", n);
    const std::string id = robot_problem_id(case_number, lower, upper);
    auto problem = std::make_shared<Problem>(build_problem(id));
    const ParameterMap given = options_field(body, ctx.limits.max_budget);
    std::shared_ptr<Solver> solver = build_solver(string_field(body, "solver"), given, n);
    // The place is taken when the round is asked for, so that rounds queued together cannot
    // pass the cap, and given back if the round is not queued or fails.
    {
      std::lock_guard lock(ctx.mutex);
      RobotCase& state = robot_case(*session, case_number);
      if (state.rounds.size() + state.pending_rounds >= ctx.limits.max_robot_rounds)
        refuse("case " + std::to_string(case_number) + " of this session has " +
                   std::to_string(state.rounds.size() + state.pending_rounds) +
                   " rounds (done, queued or running), and the studio keeps " +
                   std::to_string(ctx.limits.max_robot_rounds) +
                   " rounds per case in a session; export them (export.toml, export.json) "
                   "and go on in a new session (POST /api/sessions)",
               409);
      ++state.pending_rounds;
    }
    const auto give_back = [&ctx, session, case_number] {
      std::lock_guard lock(ctx.mutex);
      --robot_case(*session, case_number).pending_rounds;
    };
    try {
      return ctx.jobs.submit(*session, [this, &ctx, session, case_number, problem, solver, options,
                                        given, lower, upper, give_back] {
        json round;
        std::vector<Design> best;
        try {
          round = run_round(*problem, *solver, options, given, lower, upper, best);
        } catch (...) {
          give_back();
          throw;
        }
        return book_round(*session, case_number, std::move(round), std::move(best), ctx);
      });
    } catch (...) {
      give_back();
      throw;
    }
  }

  // A robot round: the run, its best distinct designs in `best`, the force field at its best
  // design; the round's number is given when it is booked.
  static json run_round(const Problem& problem, const Solver& solver, const RunOptions& options,
                        const ParameterMap& given, const std::vector<double>& lower,
                        const std::vector<double>& upper, std::vector<Design>& best) {
    const RecordedRun run = solve_recorded(problem, solver, options, 1000);
    // The round's best distinct designs, for the intervals' display.
    std::vector<Design> designs;
    for (const auto& step : run.steps)
      for (std::size_t i = 0; i < step.f.size(); ++i)
        if (std::isfinite(step.f[i])) designs.push_back({step.x[i], step.f[i], 0});
    std::stable_sort(designs.begin(), designs.end(),
                     [](const Design& a, const Design& b) { return a.fav < b.fav; });
    merge_best(best, std::move(designs));
    json field = nullptr;
    if (!run.result.best_x.empty()) {
      const RobotApr20Model model(robot_apr20_config_of(problem.id));
      json x = json::array(), y = json::array(), fx = json::array(), fy = json::array();
      for (const auto& point : model.force_field(run.result.best_x)) {
        x.push_back(point.x_m);
        y.push_back(point.y_m);
        fx.push_back(number_or_null(point.fx_n));
        fy.push_back(number_or_null(point.fy_n));
      }
      field = {{"x_m", x}, {"y_m", y}, {"fx_n", fx}, {"fy_n", fy}};
    }
    return {{"problem", problem.id},
            {"solver", solver.id()},
            {"options_given", given},
            {"options", solver.options()},
            {"budget", options.budget},
            {"seed", options.seed},
            {"lower", lower},
            {"upper", upper},
            {"evaluations", run.result.evaluations},
            {"fav", number_or_null(run.result.best_f)},
            {"best_x", run.result.best_x},
            {"termination", std::string(to_string(run.result.termination))},
            {"message", run.result.message},
            {"wall_seconds", run.result.wall_seconds},
            {"force_field", field}};
  }

  // Adds a finished round to its case, in the place robot_round took for it.
  json book_round(Session& session, int case_number, json round, std::vector<Design> best,
                  LessonContext& ctx) {
    std::lock_guard lock(ctx.mutex);
    RobotCase& state = robot_case(session, case_number);
    --state.pending_rounds;
    const std::size_t number = state.rounds.size() + 1;
    for (auto& design : best)
      design.round = number;
    round["round"] = number;
    round["best_designs"] = designs_json(best);
    state.lower = round["lower"].get<std::vector<double>>();
    state.upper = round["upper"].get<std::vector<double>>();
    state.rounds.push_back(round);
    merge_best(state.best, std::move(best));
    return round;
  }

  Reply robot_state(const std::shared_ptr<Session>& session, int case_number, LessonContext& ctx) {
    std::lock_guard lock(ctx.mutex);
    return json_reply(robot_case_json(robot_case(*session, case_number)));
  }

  Reply robot_export(const std::shared_ptr<Session>& session, int case_number, bool toml,
                     LessonContext& ctx) {
    std::lock_guard lock(ctx.mutex);
    const RobotCase& state = robot_case(*session, case_number);
    if (state.rounds.empty())
      refuse("case " + std::to_string(case_number) + " has no rounds yet; run one to export");
    const std::string stem = "studio-robot-apr20-case" + std::to_string(case_number);
    const std::string campaign = robot_campaign_toml(state);
    if (toml) return {200, campaign, "application/toml; charset=utf-8", stem + ".toml"};
    json exported = robot_case_json(state);
    exported["format"] = "gfobench-studio-robot-session";
    exported["format_version"] = 1;
    exported["campaign_toml"] = campaign;
    return {200, exported.dump(1), "application/json", stem + ".json"};
  }
};

}  // namespace

std::unique_ptr<Lesson> make_robot_lesson() {
  return std::make_unique<RobotLesson>();
}

}  // namespace gfo::studio::detail
