#include <gfo/campaign/campaign_file.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include <gfo/common/files.hpp>
#include <gfo/common/suggest.hpp>
#include <gfo/problems/bbob.hpp>
#include <gfo/problems/registry.hpp>
#include <gfo/solvers/registry.hpp>

#include "campaign/default_campaign.hpp"
#include "campaign/toml_reader.hpp"

namespace gfo::campaign {

namespace {

// The top level's keys and what each expects; suggestions equally close come in this order.
const std::vector<KnownKey> kTopKeys = {
    {"name", "a string"},
    {"budget", kBudgetSetting.expected},
    {"repetitions", kRepetitionsSetting.expected},
    {"seeds", "a non-empty list of whole numbers"},
    {"seed", kSeedSetting.expected},
    {"problems", "a non-empty list of problem ids"},
    {"solvers", "a non-empty list of solver ids or tables"},
    {"targets", "a non-empty list of numbers (f values)"},
    {"max_wall_seconds", kMaxWallSecondsSetting.expected},
    {"record_points", kRecordPointsSetting.expected},
    {"budget_per_dimension", kBudgetPerDimensionSetting.expected},
    {"suite", "a table [suite] with name = \"bbob\""},
    {"relative_targets", "a non-empty list of numbers > 0 (distances above f_opt)"},
    {"stop_at_final_target", "true or false"},
    {"budget_by_dimension",
     "a table of trial budgets keyed by dimension, such as { 2 = 2000, 5 = 5000 }"},
};

// COCO's defaults for its bbob suite: every function, its six dimensions, instances 1-15.
const std::vector<std::int64_t> kBbobDimensions = {2, 3, 5, 10, 20, 40};
constexpr std::int64_t kBbobDefaultInstances = 15;

const WholeSetting kFunctionSetting{"functions", 1, kBbobFunctions,
                                    "a BBOB function number from 1 to 24"};
static_assert(kBbobMaxDimension == 1000, "the message of kDimensionSetting names it");
const WholeSetting kDimensionSetting{"dimensions", 2, static_cast<std::int64_t>(kBbobMaxDimension),
                                     "a dimension from 2 to 1000"};
const WholeSetting kInstanceSetting{"instances", 1, kBbobMaxInstance,
                                    "an instance number from 1 to 100000"};

std::string distinct_list_of(const WholeSetting& setting) {
  return std::string("a non-empty list of distinct whole numbers, each ") + setting.expected;
}

// The [suite] table's keys.
const std::vector<KnownKey> kSuiteKeys = {
    {"name", "a string"},
    {"functions", distinct_list_of(kFunctionSetting)},
    {"dimensions", distinct_list_of(kDimensionSetting)},
    {"instances", distinct_list_of(kInstanceSetting)},
};

toml::table parse_toml(const Reader& reader, std::string_view toml_text,
                       const std::string& source) {
  try {
    return toml::parse(toml_text, source);
  } catch (const toml::parse_error& error) {
    reader.fail(error.source(), "not valid TOML: " + std::string(error.description()));
  }
}

void read_name(const Section& top, CampaignSpec& spec) {
  const toml::node* name = top.get("name");
  if (name == nullptr) return;
  spec.name = top.reader().name(*name, "name");
  if (spec.name.empty() || spec.name.find('/') != std::string::npos || spec.name == "." ||
      spec.name == "..")
    top.reader().fail(*name, "'name' is \"" + spec.name +
                                 "\"; expected a non-empty name without '/' (it names out/<name>)");
}

// A dimension as a key of budget_by_dimension: a whole number >= 1 in its decimal form, so that
// each dimension has one spelling.
std::optional<std::size_t> dimension_key(std::string_view key) {
  std::size_t dimension = 0;
  const auto [end, error] = std::from_chars(key.data(), key.data() + key.size(), dimension);
  if (error != std::errc() || end != key.data() + key.size() || dimension == 0 ||
      std::to_string(dimension) != key)
    return std::nullopt;
  return dimension;
}

void read_budget_by_dimension(const Section& top, const toml::node& node, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const std::string& expected = top.expected("budget_by_dimension");
  const toml::table* table = node.as_table();
  if (table == nullptr) reader.wrong_type(node, "budget_by_dimension", expected);
  if (table->empty())
    reader.fail(node, "'budget_by_dimension' is an empty table; expected " + expected);
  for (const auto& [key, value] : *table) {
    const auto dimension = dimension_key(key.str());
    if (!dimension)
      reader.fail(key.source(), "'budget_by_dimension' has the key '" +
                                    Reader::printable(key.str()) +
                                    "'; expected dimensions (whole numbers >= 1) as keys");
    spec.budget_by_dimension[*dimension] = static_cast<std::uint64_t>(
        reader.integer(value, "budget_by_dimension." + std::string(key.str()), kBudgetSetting));
  }
}

// One of budget, budget_per_dimension and budget_by_dimension; the last two are resolved to the
// largest trial's budget once the problems are known (resolve_budget).
void read_budget(const Section& top, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const toml::node* budget = top.get("budget");
  const toml::node* per_dimension = top.get("budget_per_dimension");
  const toml::node* by_dimension = top.get("budget_by_dimension");
  if (budget != nullptr && per_dimension != nullptr)
    reader.fail(*per_dimension,
                "both 'budget' and 'budget_per_dimension' are given; expected one of them");
  if (by_dimension != nullptr && (budget != nullptr || per_dimension != nullptr))
    reader.fail(*by_dimension, std::string("both '") +
                                   (budget != nullptr ? "budget" : "budget_per_dimension") +
                                   "' and 'budget_by_dimension' are given; expected one of them");
  if (budget == nullptr && per_dimension == nullptr && by_dimension == nullptr)
    reader.fail_at_start(
        "no 'budget'; expected budget = N (evaluations per trial) or "
        "budget_per_dimension = N (N times the problem's dimension)");
  if (budget != nullptr)
    spec.budget = static_cast<std::uint64_t>(reader.integer(*budget, "budget", kBudgetSetting));
  else if (per_dimension != nullptr)
    spec.budget_per_dimension = static_cast<std::uint64_t>(
        reader.integer(*per_dimension, "budget_per_dimension", kBudgetPerDimensionSetting));
  else
    read_budget_by_dimension(top, *by_dimension, spec);
}

// seeds = [...]: the repetitions' numbers, distinct.
void read_seeds(const Section& top, const toml::node& seeds, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const auto& array = reader.nonempty_array(seeds, "seeds", top.expected("seeds"));
  // The same cap as repetitions = N: a list is as many repetitions as it has seeds.
  if (array.size() > static_cast<std::size_t>(kMaxRepetitions))
    reader.fail(seeds, "'seeds' lists " + std::to_string(array.size()) +
                           " seeds; expected at most " + std::to_string(kMaxRepetitions) +
                           " (the cap of repetitions)");
  std::set<std::uint64_t> seen;
  for (const auto& element : array) {
    const auto value = static_cast<std::uint64_t>(reader.integer(element, "seeds", kSeedSetting));
    if (!seen.insert(value).second)
      reader.fail(element,
                  "'seeds' lists " + std::to_string(value) + " twice; expected distinct values");
    spec.repetitions.push_back(value);
  }
}

// `seeds` or `repetitions`, then the campaign seed.
void read_repetitions(const Section& top, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const toml::node* seeds = top.get("seeds");
  const toml::node* repetitions = top.get("repetitions");
  if (seeds != nullptr && repetitions != nullptr)
    reader.fail(*seeds, "both 'seeds' and 'repetitions' are given; expected one of them");
  if (seeds != nullptr) {
    read_seeds(top, *seeds, spec);
  } else if (repetitions != nullptr) {
    const auto count = reader.integer(*repetitions, "repetitions", kRepetitionsSetting);
    for (std::int64_t r = 1; r <= count; ++r)
      spec.repetitions.push_back(static_cast<std::uint64_t>(r));
  } else {
    reader.fail_at_start(
        "neither 'repetitions' nor 'seeds'; expected repetitions = N or seeds = [...]");
  }
  if (const toml::node* seed = top.get("seed"))
    spec.seed = static_cast<std::uint64_t>(reader.integer(*seed, "seed", kSeedSetting));
}

// A list of distinct whole numbers in [min, max], sorted; `fallback` when the key is absent.
std::vector<std::int64_t> whole_list(const Section& section, const std::string& key,
                                     const WholeSetting& setting,
                                     std::vector<std::int64_t> fallback) {
  const Reader& reader = section.reader();
  const toml::node* node = section.get(key);
  if (node == nullptr) return fallback;
  std::vector<std::int64_t> values;
  for (const auto& element : reader.nonempty_array(*node, key, section.expected(key))) {
    const auto value = element.value_exact<std::int64_t>();
    if (!value) reader.wrong_type(element, key, setting.expected);
    if (!allowed(setting, *value))
      reader.fail(element, "'" + key + "' lists " + std::to_string(*value) + "; expected " +
                               setting.expected);
    if (std::find(values.begin(), values.end(), *value) != values.end())
      reader.fail(element, "'" + key + "' lists " + std::to_string(*value) +
                               " twice; expected distinct values");
    values.push_back(*value);
  }
  std::sort(values.begin(), values.end());
  return values;
}

SuiteSpec read_suite(const Section& top, const toml::node& node) {
  const Reader& reader = top.reader();
  const toml::table* table = node.as_table();
  if (table == nullptr) reader.wrong_type(node, "suite", top.expected("suite"));
  const Section section(reader, *table, kSuiteKeys, "suite.");
  section.refuse_unknown_keys();
  SuiteSpec suite;
  const toml::node* name = section.get("name");
  if (name == nullptr)
    reader.fail(node, "the [suite] table has no 'name'; expected name = \"bbob\"");
  suite.name = reader.name(*name, "suite.name");
  if (suite.name != "bbob")
    reader.fail(*name, "'suite.name' is \"" + suite.name +
                           "\"; expected \"bbob\" (COCO's noiseless suite, the one suite known)");
  std::vector<std::int64_t> all_functions, default_instances;
  for (int f = 1; f <= kBbobFunctions; ++f)
    all_functions.push_back(f);
  for (std::int64_t k = 1; k <= kBbobDefaultInstances; ++k)
    default_instances.push_back(k);
  for (const auto f : whole_list(section, "functions", kFunctionSetting, all_functions))
    suite.functions.push_back(static_cast<int>(f));
  for (const auto d : whole_list(section, "dimensions", kDimensionSetting, kBbobDimensions))
    suite.dimensions.push_back(static_cast<std::size_t>(d));
  for (const auto k : whole_list(section, "instances", kInstanceSetting, default_instances))
    suite.instances.push_back(static_cast<std::uint64_t>(k));
  return suite;
}

// What the later sections need to know of the problems.
struct ProblemFacts {
  std::map<std::string, std::string> given_to_id;  // ids as written -> as the registry names them
  std::map<std::string, std::optional<double>> best_known;  // per problem id
  std::map<std::string, std::size_t> dimension;             // per problem id
  std::size_t largest_dimension = 0;

  void add(const std::string& id, const ProblemOutline& problem) {
    best_known[id] = problem.best_known_value;
    dimension[id] = problem.dimension;
    largest_dimension = std::max(largest_dimension, problem.dimension);
  }
};

// The problems of a [suite]: every (function, dimension, instance) of it.
void read_suite_problems(const Section& top, const toml::node& node, CampaignSpec& spec,
                         ProblemFacts& facts) {
  spec.suite = read_suite(top, node);
  const std::uint64_t count = static_cast<std::uint64_t>(spec.suite->functions.size()) *
                              spec.suite->dimensions.size() * spec.suite->instances.size();
  if (count > kMaxTrials)
    top.reader().fail(node, "the [suite] names " + std::to_string(count) +
                                " problems; expected at most " + std::to_string(kMaxTrials));
  spec.problems = spec.suite->problem_ids();
  for (const auto& id : spec.problems) {
    facts.given_to_id[id] = id;
    facts.add(id, outline_problem(id));
  }
}

// problems = [...]: each id built once, as the registry names it.
void read_listed_problems(const Section& top, const toml::node& node, CampaignSpec& spec,
                          ProblemFacts& facts) {
  const Reader& reader = top.reader();
  // The list by reference: a copy would lose the elements' lines for the messages.
  for (const auto& element : reader.nonempty_array(node, "problems", top.expected("problems"))) {
    const std::string given = reader.name(element, "problems");
    std::string id;
    try {
      const ProblemOutline problem = outline_problem(given);
      id = problem.id;
      facts.add(id, problem);
    } catch (const std::invalid_argument& error) {
      reader.fail(element, error.what());
    }
    if (std::find(spec.problems.begin(), spec.problems.end(), id) != spec.problems.end())
      reader.fail(element, "problem '" + given + "' is listed twice");
    spec.problems.push_back(id);
    facts.given_to_id[given] = id;
    facts.given_to_id[id] = id;
  }
}

// `problems` or a [suite].
ProblemFacts read_problems(const Section& top, CampaignSpec& spec) {
  const toml::node* problems = top.get("problems");
  const toml::node* suite = top.get("suite");
  if (problems != nullptr && suite != nullptr)
    top.reader().fail(*problems,
                      "both 'problems' and a [suite] are given; expected one of them (a suite "
                      "names its problems)");
  if (problems == nullptr && suite == nullptr)
    top.reader().fail_at_start(
        "no 'problems'; expected problems = [\"robot-apr20-case1\", ...] or a [suite] table");
  ProblemFacts facts;
  if (suite != nullptr)
    read_suite_problems(top, *suite, spec, facts);
  else
    read_listed_problems(top, *problems, spec, facts);
  return facts;
}

// Under budgets per dimension, the largest trial's budget stands for the campaign's (plots run
// up to it).
void resolve_budget(const Section& top, const ProblemFacts& facts, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  if (spec.budget_per_dimension) {
    if (*spec.budget_per_dimension >
        static_cast<std::uint64_t>(INT64_MAX) / facts.largest_dimension)
      reader.fail(*top.get("budget_per_dimension"),
                  "'budget_per_dimension' is " + std::to_string(*spec.budget_per_dimension) +
                      "; times the largest dimension, " + std::to_string(facts.largest_dimension) +
                      ", that is above 9223372036854775807 evaluations; expected a smaller "
                      "number");
    spec.budget = *spec.budget_per_dimension * facts.largest_dimension;
  }
  if (spec.budget_by_dimension.empty()) return;
  spec.budget = 0;
  for (const auto& problem : spec.problems) {
    const std::size_t dimension = facts.dimension.at(problem);
    const auto budget = spec.budget_by_dimension.find(dimension);
    if (budget == spec.budget_by_dimension.end())
      reader.fail(*top.get("budget_by_dimension"),
                  "'budget_by_dimension' has no budget for " + std::to_string(dimension) +
                      "-D problems such as '" + problem +
                      "'; expected one for every dimension of the problems");
    spec.budget = std::max(spec.budget, budget->second);
  }
}

SolverEntry read_solver(const Reader& reader, const toml::node& node) {
  SolverEntry entry;
  if (node.is_string()) {
    entry.id = entry.label = reader.name(node, "solvers");
  } else if (const toml::table* table = node.as_table()) {
    const toml::node* id = table->get("id");
    if (id == nullptr)
      reader.fail(node, "a solver table has no 'id'; expected { id = \"ga\", ... }");
    entry.id = reader.name(*id, "id");
    entry.label = entry.id;
    for (const auto& [key, value] : *table) {
      const std::string name(key.str());
      if (name == "id") continue;
      if (name == "label") {
        entry.label = reader.name(value, "label");
        if (entry.label.empty()) reader.fail(value, "'label' is empty; expected a name");
        continue;
      }
      entry.options[name] = reader.option_text(value, name);
    }
  } else {
    reader.wrong_type(node, "solvers",
                      "a solver id or a table { id = \"...\", label = \"...\", option = value }");
  }
  try {
    make_solver(entry.id, entry.options);
  } catch (const std::invalid_argument& error) {
    reader.fail(node, error.what());
  }
  return entry;
}

void read_solvers(const Section& top, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const toml::node* solvers = top.get("solvers");
  if (solvers == nullptr)
    reader.fail_at_start(
        "no 'solvers'; expected solvers = [\"mc\", { id = \"ga\", label = \"...\" }]");
  for (const auto& element : reader.nonempty_array(*solvers, "solvers", top.expected("solvers"))) {
    SolverEntry entry = read_solver(reader, element);
    for (const auto& other : spec.solvers)
      if (other.label == entry.label)
        reader.fail(element,
                    "solver label '" + entry.label +
                        "' is used twice; expected unique labels (give a label = \"...\")");
    spec.solvers.push_back(std::move(entry));
  }
}

// A list of f values, sorted in descending order without repeats.
std::vector<double> read_target_values(const Section& top, const toml::node& node,
                                       const std::string& key) {
  const Reader& reader = top.reader();
  std::vector<double> targets;
  for (const auto& element : reader.nonempty_array(node, key, top.expected("targets")))
    targets.push_back(reader.number(element, key, kTargetSetting.expected));
  std::sort(targets.begin(), targets.end(), std::greater<>());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  return targets;
}

// targets = "bbob" or relative_targets: distances above f_opt, into spec.target_precisions.
void read_target_precisions(const Section& top, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  const toml::node* targets = top.get("targets");
  const toml::node* relative = top.get("relative_targets");
  if (targets != nullptr && relative != nullptr)
    reader.fail(*relative, "both 'targets' and 'relative_targets' are given; expected one of them");
  if (targets != nullptr && targets->is_string()) {
    const std::string named = reader.string(*targets, "targets");
    if (named != "bbob")
      reader.fail(*targets, "'targets' is \"" + Reader::printable(named) +
                                "\"; expected \"bbob\" (COCO's 51 targets f_opt + 10^k, k = 2 "
                                "... -8), a list of numbers or a table of them per problem");
    spec.target_precisions = coco_target_precisions();
  }
  if (relative == nullptr) return;
  for (const auto& element :
       reader.nonempty_array(*relative, "relative_targets", top.expected("relative_targets"))) {
    const double value = reader.number(element, "relative_targets", "a number > 0");
    if (!(value > 0.0))
      reader.fail(element, "'relative_targets' lists " + Reader::describe(element) +
                               "; expected a number > 0 (a distance above f_opt)");
    spec.target_precisions.push_back(value);
  }
  std::sort(spec.target_precisions.begin(), spec.target_precisions.end(), std::greater<>());
  spec.target_precisions.erase(
      std::unique(spec.target_precisions.begin(), spec.target_precisions.end()),
      spec.target_precisions.end());
}

// Each problem's targets: f_opt + each precision, or the f values given for all or per problem.
void read_targets(const Section& top, const ProblemFacts& facts, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  read_target_precisions(top, spec);
  const toml::node* targets = top.get("targets");
  if (!spec.target_precisions.empty()) {
    const toml::node* relative = top.get("relative_targets");
    const toml::node& where = relative != nullptr ? *relative : *targets;
    for (const auto& problem : spec.problems) {
      const auto& known = facts.best_known.at(problem);
      if (!known)
        reader.fail(where, "relative targets need every problem's f_opt, and '" + problem +
                               "' has no best known value; expected absolute targets for it");
      auto& values = spec.targets[problem];
      for (const double precision : spec.target_precisions)
        values.push_back(*known + precision);
    }
    return;
  }
  if (targets == nullptr) return;
  if (const toml::table* table = targets->as_table()) {
    for (const auto& [key, value] : *table) {
      const std::string given(key.str());
      const auto id = facts.given_to_id.find(given);
      if (id == facts.given_to_id.end())
        reader.fail(key.source(), "targets for '" + given +
                                      "', which is not among the problems; expected one of " +
                                      join_alternatives(spec.problems));
      spec.targets[id->second] = read_target_values(top, value, "targets." + given);
    }
    return;
  }
  const auto values = read_target_values(top, *targets, "targets");
  for (const auto& problem : spec.problems)
    spec.targets[problem] = values;
}

// What ends or records a trial besides its budget: stop_at_final_target, max_wall_seconds,
// record_points.
void read_trial_settings(const Section& top, CampaignSpec& spec) {
  const Reader& reader = top.reader();
  // COCO's targets end a trial at the last of them by default, as COCO's experiments do.
  spec.stop_at_final_target = spec.target_precisions == coco_target_precisions();
  if (const toml::node* stop = top.get("stop_at_final_target")) {
    const auto flag = stop->value_exact<bool>();
    if (!flag)
      reader.fail(*stop, "'stop_at_final_target' is " + Reader::describe(*stop) + "; expected " +
                             top.expected("stop_at_final_target"));
    if (*flag && spec.targets.empty())
      reader.fail(*stop,
                  "'stop_at_final_target' is true, but the campaign has no targets; "
                  "expected targets (or relative_targets) to stop at");
    spec.stop_at_final_target = *flag;
  }
  if (const toml::node* seconds = top.get("max_wall_seconds")) {
    spec.max_wall_seconds =
        reader.number(*seconds, "max_wall_seconds", top.expected("max_wall_seconds"));
    if (!allowed(kMaxWallSecondsSetting, *spec.max_wall_seconds))
      reader.fail(*seconds, "'max_wall_seconds' is " + Reader::describe(*seconds) +
                                "; expected a number of seconds > 0");
  }
  if (const toml::node* points = top.get("record_points"))
    spec.record_points =
        static_cast<std::size_t>(reader.integer(*points, "record_points", kRecordPointsSetting));
}

void refuse_too_many_trials(const Reader& reader, const CampaignSpec& spec) {
  if (spec.trial_count() > kMaxTrials)
    reader.fail_at_start("the campaign has " + std::to_string(spec.problems.size()) +
                         " problems x " + std::to_string(spec.solvers.size()) + " solvers x " +
                         std::to_string(spec.repetitions.size()) + " repetitions = " +
                         std::to_string(spec.trial_count()) + " trials; expected at most " +
                         std::to_string(kMaxTrials) + " (split it into several campaigns)");
}

}  // namespace

std::optional<std::string> control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7f) {
      char found[48];
      std::snprintf(found, sizeof found, "U+%04X at position %zu", static_cast<unsigned>(byte),
                    i + 1);
      return found;
    }
  }
  return std::nullopt;
}

// The sections in the order their refusals come: a file with several mistakes is refused for the
// first of them in this order.
CampaignSpec parse_campaign(std::string_view toml_text, const std::string& source,
                            const std::string& default_name) {
  const Reader reader(source);
  const toml::table root = parse_toml(reader, toml_text, source);
  const Section top(reader, root, kTopKeys, "");
  top.refuse_unknown_keys();
  CampaignSpec spec;
  spec.file = source;
  spec.name = default_name;
  read_name(top, spec);
  read_budget(top, spec);
  read_repetitions(top, spec);
  const ProblemFacts problems = read_problems(top, spec);
  resolve_budget(top, problems, spec);
  read_solvers(top, spec);
  read_targets(top, problems, spec);
  read_trial_settings(top, spec);
  refuse_too_many_trials(reader, spec);
  return spec;
}

CampaignSpec read_campaign_file(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const std::runtime_error& error) {
    throw CampaignFileError(std::string(error.what()) + "; expected a campaign file (TOML)");
  }
  return parse_campaign(text, file.string(), file.stem().string());
}

CampaignSpec default_campaign() {
  CampaignSpec spec = parse_campaign(detail::kDefaultCampaignToml, "campaigns/default.toml");
  spec.file = "built-in default";
  return spec;
}

}  // namespace gfo::campaign
