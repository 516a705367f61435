// The option tables: reading, checking, writing back and documenting options from one
// description each. The expected rules are the documented ranges of the options (a probability
// lies in [0, 1], GOOD's population needs two parents, ...) and the messages the contract of
// options.hpp states, written out here rather than taken from the tables.
#include <gfo/solvers/options.hpp>

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include <gfo/cli/command_line.hpp>
#include <gfo/solvers/ga.hpp>
#include <gfo/solvers/mc_reduce.hpp>
#include <gfo/solvers/nlopt_solver.hpp>
#include <gfo/solvers/registry.hpp>

namespace gfo {
namespace {

std::string refusal(const std::string& solver, const ParameterMap& options) {
  try {
    make_solver(solver, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "accepted";
}

TEST(OptionTable, AnOutOfRangeValueNamesOptionValueAndRange) {
  EXPECT_EQ(refusal("ga", {{"mutation_probability", "1.5"}}),
            "solver 'ga': parameter 'mutation_probability' is '1.5'; expected a number in [0, 1]");
  EXPECT_EQ(refusal("ga", {{"population", "1"}}),
            "solver 'ga': parameter 'population' is '1'; expected a whole number >= 2");
  EXPECT_EQ(refusal("ga", {{"tolerance", "1"}}),
            "solver 'ga': parameter 'tolerance' is '1'; expected a number in (0, 1)");
  EXPECT_EQ(refusal("mc-reduce", {{"shrink", "0"}}),
            "solver 'mc-reduce': parameter 'shrink' is '0'; expected a number in (0, 1]");
  EXPECT_EQ(refusal("nlopt-crs2", {{"population", "100000001"}}),
            "solver 'nlopt-crs2': parameter 'population' is '100000001'; expected a whole number "
            "in [0, 100000000]");
  // The ends that belong to the range are accepted.
  EXPECT_EQ(
      make_solver("ga", {{"mutation_probability", "1"}})->options().at("mutation_probability"),
      "1");
  EXPECT_EQ(make_solver("mc-reduce", {{"shrink", "1"}})->options().at("shrink"), "1");
}

TEST(OptionTable, AnUnknownChoiceNamesOptionValueAndTheChoices) {
  EXPECT_EQ(refusal("ga", {{"coding", "decimal"}}),
            "solver 'ga': parameter 'coding' is 'decimal'; expected gray or binary");
  EXPECT_EQ(refusal("ga", {{"selection", "best"}}),
            "solver 'ga': parameter 'selection' is 'best'; expected tournament or roulette");
  EXPECT_EQ(refusal("ga", {{"frame", "Box"}}),  // names are case-sensitive
            "solver 'ga': parameter 'frame' is 'Box'; expected principal or box");
  EXPECT_EQ(refusal("ga", {{"restart_rule", "random"}}),
            "solver 'ga': parameter 'restart_rule' is 'random'; expected spread or centred");
}

TEST(OptionTable, AWrongTypeNamesOptionValueAndType) {
  EXPECT_EQ(refusal("ga", {{"population", "2.5"}}),
            "solver 'ga': parameter 'population' is '2.5'; expected a whole number >= 2");
  EXPECT_EQ(
      refusal("ga", {{"elites", "ten"}}),
      "solver 'ga': parameter 'elites' is 'ten'; expected a whole number >= 0, below population");
  EXPECT_EQ(refusal("nlopt-esch", {{"xtol_rel", "1e-3x"}}),
            "solver 'nlopt-esch': parameter 'xtol_rel' is '1e-3x'; expected a finite number >= 0");
  EXPECT_EQ(refusal("ga", {{"frame_margin", "inf"}}),
            "solver 'ga': parameter 'frame_margin' is 'inf'; expected a finite number >= 0");
  EXPECT_EQ(refusal("ga", {{"crossover_probability", "nan"}}),
            "solver 'ga': parameter 'crossover_probability' is 'nan'; expected a number in [0, 1]");
}

TEST(OptionTable, RulesBetweenFieldsNameTheOptionAndTheRule) {
  EXPECT_EQ(refusal("ga", {{"elites", "100"}}),
            "solver 'ga': parameter 'elites' is '100'; expected below population");
  EXPECT_EQ(refusal("ga", {{"population", "20"}, {"tournament_size", "21"}}),
            "solver 'ga': parameter 'tournament_size' is '21'; expected at most population");
  EXPECT_NO_THROW(make_solver("ga", {{"population", "20"}, {"tournament_size", "20"}}));
}

template <typename Options>
constexpr bool kHasPopulation = requires(Options options) {
  options.population;
};

TEST(OptionTable, FieldsSetInCodeAreCheckedByTheSameRules) {
  GaOptions ga;
  ga.frame_share = 0.0;
  try {
    GeneticAlgorithm solver(ga);
    ADD_FAILURE() << "frame_share = 0 accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "solver 'ga': parameter 'frame_share' is '0'; expected a number in (0, 1]");
  }
  ga = {};
  ga.restart_margin = std::numeric_limits<double>::infinity();
  EXPECT_THROW(GeneticAlgorithm{ga}, std::invalid_argument);
  ga = {};
  ga.coding = static_cast<GaCoding>(7);
  try {
    GeneticAlgorithm solver(ga);
    ADD_FAILURE() << "an enum value without a name accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "solver 'ga': parameter 'coding' is 'enum value 7'; expected gray or binary");
  }
  // DIRECT has no population option: neither a field to set in code nor a name to read.
  static_assert(!kHasPopulation<NloptDirect::Options>);
  EXPECT_NE(refusal("nlopt-direct", {{"population", "0"}}).find("unknown parameter 'population'"),
            std::string::npos);
}

TEST(OptionTable, AnUnknownNameGetsTheClosestKnownNames) {
  const std::string message = refusal("ga", {{"popsize", "20"}});
  EXPECT_EQ(message.rfind("solver 'ga': unknown parameter 'popsize'; did you mean ", 0), 0u)
      << message;
  EXPECT_NE(message.find("population"), std::string::npos) << message;
}

// A table of its own, for the parts no solver happens to use.
enum class Colour { red, green };
constexpr EnumName<Colour> kColours[] = {{Colour::red, "red"}, {Colour::green, "green"}};

struct ToyOptions {
  long long count = 3;
  double rate = 0.5;
  double free = -2.0;
  bool verbose = false;
  Colour colour = Colour::green;

  static const OptionTable<ToyOptions>& table() {
    static const OptionTable<ToyOptions> table = [] {
      OptionTable<ToyOptions> t("toy");
      t.option(&ToyOptions::count, "count", "how many").range(1, 9);
      t.option(&ToyOptions::rate, "rate", "how fast").above(0.0).below(1.0);
      t.option(&ToyOptions::free, "free", "anything finite");
      t.option(&ToyOptions::verbose, "verbose", "say more");
      t.option(&ToyOptions::colour, "colour", kColours, "which one");
      return t;
    }();
    return table;
  }
  bool operator==(const ToyOptions&) const = default;
};

TEST(OptionTable, ReadsEveryKindOfField) {
  ToyOptions toy;
  ToyOptions::table().read({{"count", "9"},
                            {"rate", "0.25"},
                            {"free", "-1e300"},
                            {"verbose", "true"},
                            {"colour", "red"}},
                           toy);
  EXPECT_EQ(toy.count, 9);
  EXPECT_EQ(toy.rate, 0.25);
  EXPECT_EQ(toy.free, -1e300);
  EXPECT_TRUE(toy.verbose);
  EXPECT_EQ(toy.colour, Colour::red);
  const auto refused = [](const ParameterMap& given) {
    ToyOptions options;
    try {
      ToyOptions::table().read(given, options);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused({{"count", "10"}}),
            "solver 'toy': parameter 'count' is '10'; expected a whole number in [1, 9]");
  EXPECT_EQ(refused({{"rate", "0"}}),
            "solver 'toy': parameter 'rate' is '0'; expected a number in (0, 1)");
  EXPECT_EQ(refused({{"free", "-inf"}}),
            "solver 'toy': parameter 'free' is '-inf'; expected a finite number");
  EXPECT_EQ(refused({{"verbose", "yes"}}),
            "solver 'toy': parameter 'verbose' is 'yes'; expected true or false");
  EXPECT_EQ(refused({{"colour", "blue"}}),
            "solver 'toy': parameter 'colour' is 'blue'; expected red or green");
}

TEST(OptionTable, DocsListTheOptionsInOrderWithDefaultsAndRules) {
  const std::vector<OptionDoc> docs = ToyOptions::table().docs();
  ASSERT_EQ(docs.size(), 5u);
  const std::vector<std::vector<std::string>> expected = {
      {"count", "3", "a whole number in [1, 9]", "how many"},
      {"rate", "0.5", "a number in (0, 1)", "how fast"},
      {"free", "-2", "a finite number", "anything finite"},
      {"verbose", "false", "true or false", "say more"},
      {"colour", "green", "red or green", "which one"},
  };
  for (std::size_t i = 0; i < docs.size(); ++i)
    EXPECT_EQ((std::vector{docs[i].name, docs[i].default_value, docs[i].rule, docs[i].description}),
              expected[i]);
}

TEST(OptionTable, EnumNamesAndValuesAreInverse) {
  for (const auto& [value, name] : kGaFrames) {
    EXPECT_EQ(name_of<GaFrame>(kGaFrames, value), name);
    EXPECT_EQ(value_of<GaFrame>(kGaFrames, name), value);
  }
  EXPECT_EQ(value_of<GaFrame>(kGaFrames, "rotated"), std::nullopt);
}

// The options map of a struct reads back to the same struct, also away from the defaults and
// for every enum name.
TEST(OptionTable, OptionsMapRoundTripsAStruct) {
  GaOptions ga;
  ga.population = 37;
  ga.crossover_probability = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  ga.mutation_probability = 1.0 / 3.0;
  ga.bits = 17;
  ga.tolerance = 1e-7;
  ga.tournament_size = 5;
  ga.elites = 0;
  ga.frame_interval = 3;
  ga.frame_share = 0.9;
  ga.frame_margin = 2.5;
  ga.stagnation_generations = 4;
  ga.stagnation_tolerance = 0.0;
  ga.archive_size = 1;
  ga.restart_margin = 0.0;
  ga.restart_shrink = 1.0;
  ga.min_width = 0.0;
  for (const auto& coding : kGaCodings)
    for (const auto& selection : kGaSelections)
      for (const auto& frame : kGaFrames)
        for (const auto& rule : kGaRestartRules) {
          ga.coding = coding.value;
          ga.selection = selection.value;
          ga.frame = frame.value;
          ga.restart_rule = rule.value;
          const ParameterMap map = options_map(ga);
          EXPECT_EQ(map.at("coding"), coding.name);
          EXPECT_EQ(read_options<GaOptions>(map), ga);
        }
  McReduceOptions reduce;
  reduce.min_width = 5e-324;  // the least double above 0
  EXPECT_EQ(read_options<McReduceOptions>(options_map(reduce)), reduce);
}

// Every registered solver: its resolved options name exactly the documented options, with their
// defaults, and read back to the same solver options.
TEST(OptionTable, EverySolversOptionsRoundTripThroughItsMap) {
  for (const auto& info : solver_infos()) {
    const auto solver = make_solver(info.id);
    const std::vector<OptionDoc> docs = solver_option_docs(info.id);
    ASSERT_EQ(solver->options().size(), docs.size()) << info.id;
    for (const auto& doc : docs)
      EXPECT_EQ(solver->options().at(doc.name), doc.default_value) << info.id << " " << doc.name;
    EXPECT_EQ(make_solver(info.id, solver->options())->options(), solver->options()) << info.id;
  }
}

// `gfobench list options ga` prints the table's own name, default, rule and meaning of every
// option, one line each.
TEST(OptionTable, ListOptionsPrintsTheTable) {
  std::ostringstream out;
  std::streambuf* saved = std::cout.rdbuf(out.rdbuf());
  char program[] = "gfobench", list[] = "list", options[] = "options", ga[] = "ga";
  char* argv[] = {program, list, options, ga, nullptr};
  const int status = cli::run_command_line(4, argv);
  std::cout.rdbuf(saved);
  ASSERT_EQ(status, 0) << out.str();
  const std::string text = out.str();
  const auto docs = GaOptions::table().docs();
  ASSERT_EQ(docs.size(), 20u);
  for (const auto& doc : docs) {
    const auto line_start = text.find("\n" + doc.name + " ");
    ASSERT_NE(line_start, std::string::npos) << doc.name;
    const std::string line =
        text.substr(line_start + 1, text.find('\n', line_start + 1) - line_start - 1);
    for (const auto& part : {doc.default_value, doc.rule, doc.description})
      EXPECT_NE(line.find(part), std::string::npos) << doc.name << ": " << part << " in " << line;
  }
  EXPECT_NE(text.find("restart_rule            spread      spread or centred"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace gfo
