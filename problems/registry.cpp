#include <gfo/problems/registry.hpp>

#include <charconv>
#include <stdexcept>

#include <gfo/common/suggest.hpp>
#include <gfo/problems/bbob.hpp>
#include <gfo/problems/classic.hpp>
#include <gfo/problems/robot_apr20.hpp>

namespace gfo {

namespace {

ProblemFamily fixed(std::string name, Problem (*make)(ParameterReader&)) {
  return {std::move(name), false, {}, 1, [make](std::size_t, ParameterReader& parameters) {
            return make(parameters);
          }};
}

ProblemFamily scalable(std::string name, std::vector<std::size_t> listed, std::size_t min_dimension,
                       Problem (*make)(std::size_t, ParameterReader&)) {
  return {std::move(name), true, std::move(listed), min_dimension, make};
}

ProblemFamily bbob_family(int function) {
  ProblemFamily family;
  family.name = "bbob-f" + std::to_string(function);
  family.scalable = true;
  family.listed_dimensions = {2, 10};
  family.min_dimension = 2;
  family.max_dimension = kBbobMaxDimension;
  family.make = [function](std::size_t d, ParameterReader& p) { return make_bbob(function, d, p); };
  family.outline = [function](std::size_t d, ParameterReader& p) {
    return outline_bbob(function, d, p);
  };
  family.suite = "bbob";
  family.suite_function = function;
  return family;
}

std::vector<ProblemFamily> build_families() {
  std::vector<ProblemFamily> families = {
      scalable("sphere", {2, 10}, 1, make_sphere),
      scalable("rosenbrock", {2, 10}, 2, make_rosenbrock),
      scalable("rastrigin", {2, 10}, 1, make_rastrigin),
      scalable("ackley", {2, 10}, 1, make_ackley),
      scalable("griewank", {2, 10}, 1, make_griewank),
      scalable("schwefel", {2, 10}, 1, make_schwefel),
      scalable("levy", {2, 10}, 1, make_levy),
      scalable("styblinski-tang", {2, 10}, 1, make_styblinski_tang),
      scalable("michalewicz", {2, 5, 10}, 1, make_michalewicz),
      fixed("branin", make_branin),
      fixed("goldstein-price", make_goldstein_price),
      fixed("six-hump-camel", make_six_hump_camel),
      fixed("hartmann-3", make_hartmann_3),
      fixed("hartmann-6", make_hartmann_6),
      fixed("shekel-5", make_shekel_5),
      fixed("shekel-7", make_shekel_7),
      fixed("shekel-10", make_shekel_10),
      fixed("tension-compression-spring", make_tension_compression_spring),
  };
  for (int robot_case = 1; robot_case <= 4; ++robot_case) {  // Segla et al.'s cases 1-4
    ProblemFamily robot;
    robot.name = "robot-apr20-case" + std::to_string(robot_case);
    robot.make = [robot_case](std::size_t, ParameterReader& p) {
      return make_robot_apr20(robot_case, p);
    };
    robot.suite = "robot-apr20";
    robot.suite_function = robot_case;
    families.push_back(std::move(robot));
  }
  for (int f = 1; f <= kBbobFunctions; ++f)  // COCO's BBOB suite: bbob-f1-N ... bbob-f24-N
    families.push_back(bbob_family(f));
  return families;
}

struct ParsedId {
  const ProblemFamily* family = nullptr;
  std::size_t dimension = 0;
  ParameterMap parameters;
};

[[noreturn]] void unknown_id(std::string_view base) {
  std::vector<std::string> candidates = listed_problem_ids();
  for (const auto& family : problem_families())
    if (family.scalable) candidates.push_back(family.name + "-N");
  throw std::invalid_argument("unknown problem '" + std::string(base) + "'; closest ids: " +
                              join_alternatives(closest_matches(base, candidates)) +
                              " (see 'gfobench list problems')");
}

ParsedId parse_id(std::string_view id) {
  ParsedId parsed;
  const auto colon = id.find(':');
  const std::string_view base = id.substr(0, colon);
  if (colon != std::string_view::npos)
    parsed.parameters = parse_parameter_list(id.substr(colon + 1));
  for (const auto& family : problem_families()) {
    if (!family.scalable && family.name == base) {
      parsed.family = &family;
      return parsed;
    }
  }
  const auto dash = base.rfind('-');
  if (dash != std::string_view::npos) {
    const std::string_view name = base.substr(0, dash);
    const std::string_view digits = base.substr(dash + 1);
    for (const auto& family : problem_families()) {
      if (!family.scalable || family.name != name) continue;
      // Plain decimal digits without leading zeros: one problem has one id ("sphere-02" would
      // be another name for sphere-2).
      std::size_t dimension = 0;
      const auto [end, error] =
          std::from_chars(digits.data(), digits.data() + digits.size(), dimension);
      const bool canonical = !digits.empty() && digits.front() != '0' &&
                             digits.find_first_not_of("0123456789") == std::string_view::npos;
      if (!canonical || error != std::errc() || end != digits.data() + digits.size() ||
          dimension < family.min_dimension || dimension > family.max_dimension)
        throw std::invalid_argument(
            "problem '" + std::string(base) + "': dimension '" + std::string(digits) +
            "' is not valid; expected a whole number >= " + std::to_string(family.min_dimension) +
            ", at most " + std::to_string(family.max_dimension) +
            ", written without leading zeros or sign, as in " + family.name + "-10");
      parsed.family = &family;
      parsed.dimension = dimension;
      return parsed;
    }
  }
  for (const auto& family : problem_families()) {
    if (family.scalable && family.name == base)
      throw std::invalid_argument("problem '" + family.name +
                                  "' is scalable: give its dimension, as in " + family.name +
                                  "-10");
  }
  unknown_id(base);
}

}  // namespace

namespace {

std::vector<ProblemFamily>& registered_families() {
  static std::vector<ProblemFamily> families = build_families();
  return families;
}

}  // namespace

const std::vector<ProblemFamily>& problem_families() {
  return registered_families();
}

void register_problem(ProblemFamily family) {
  if (family.name.empty() || family.name.find_first_of(": ,=\n\t") != std::string::npos)
    throw std::invalid_argument("register_problem: name '" + family.name +
                                "' is not valid; expected a non-empty name without ':', ',', "
                                "'=' or white space");
  if (!family.make)
    throw std::invalid_argument("register_problem: '" + family.name + "' has no factory");
  if (family.scalable &&
      (family.max_dimension > kMaxDimension || family.max_dimension < family.min_dimension))
    throw std::invalid_argument(
        "register_problem: '" + family.name + "' accepts dimensions " +
        std::to_string(family.min_dimension) + " to " + std::to_string(family.max_dimension) +
        "; expected " + "min_dimension <= max_dimension <= " + std::to_string(kMaxDimension));
  for (const auto& known : registered_families())
    if (known.name == family.name)
      throw std::invalid_argument("register_problem: a problem family '" + family.name +
                                  "' is already registered");
  registered_families().push_back(std::move(family));
}

namespace {

// `build` (a family's make or outline) of the problem `id` names, given the id's parameters and
// refusing those it did not read, with the id in canonical form.
template <typename Build>
auto build_from_id(std::string_view id, const ParsedId& parsed, const Build& build) {
  const std::string base(id.substr(0, id.find(':')));
  ParameterReader reader(parsed.parameters, "problem '" + base + "'");
  auto built = build(parsed.dimension, reader);
  reader.finish();
  built.id =
      parsed.parameters.empty() ? base : base + ":" + format_parameter_list(parsed.parameters);
  return built;
}

}  // namespace

ProblemKey problem_key(std::string_view id) {
  const ParsedId parsed = parse_id(id);
  ProblemKey key;
  key.family = parsed.family->name;
  key.dimension = parsed.family->scalable ? parsed.dimension : 0;
  key.parameters = parsed.parameters;
  if (!parsed.family->suite.empty()) {
    SuiteKey suite{parsed.family->suite, parsed.family->suite_function, 1};
    if (const auto given = parsed.parameters.find("instance"); given != parsed.parameters.end()) {
      const std::string& text = given->second;
      const auto [end, error] =
          std::from_chars(text.data(), text.data() + text.size(), suite.instance);
      if (error != std::errc() || end != text.data() + text.size() || suite.instance < 1)
        throw std::invalid_argument("problem '" + std::string(id) + "': instance '" + text +
                                    "' is not valid; expected a whole number >= 1");
    }
    key.suite = std::move(suite);
  }
  return key;
}

std::optional<ProblemKey> known_problem_key(std::string_view id) {
  try {
    return problem_key(id);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::optional<ProblemKey> suite_problem_key(std::string_view id, std::string_view suite) {
  auto key = known_problem_key(id);
  if (!key || !key->suite || key->suite->suite != suite) return std::nullopt;
  return key;
}

Problem make_problem(std::string_view id) {
  const ParsedId parsed = parse_id(id);
  Problem problem = build_from_id(id, parsed, parsed.family->make);
  validate(problem);
  return problem;
}

ProblemOutline outline_problem(std::string_view id) {
  const ParsedId parsed = parse_id(id);
  ProblemOutline outline;
  if (parsed.family->outline) {
    outline = build_from_id(id, parsed, parsed.family->outline);
  } else {
    const Problem problem = make_problem(id);
    outline.id = problem.id;
    outline.dimension = problem.dimension();
    if (problem.best_known) outline.best_known_value = problem.best_known->value;
  }
  outline.key = problem_key(outline.id);
  return outline;
}

std::vector<std::string> listed_problem_ids() {
  std::vector<std::string> ids;
  for (const auto& family : problem_families()) {
    if (!family.scalable) {
      ids.push_back(family.name);
      continue;
    }
    for (std::size_t dimension : family.listed_dimensions)
      ids.push_back(family.name + "-" + std::to_string(dimension));
  }
  return ids;
}

std::vector<ParameterDoc> problem_parameter_docs(std::string_view id) {
  ParsedId parsed = parse_id(id.substr(0, id.find(':')));
  ParameterReader reader({}, std::string(id));
  parsed.family->make(parsed.dimension, reader);
  return reader.docs();
}

}  // namespace gfo
