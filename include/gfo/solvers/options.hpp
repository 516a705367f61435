// Solver options described once. Each options struct has one OptionTable, a list of lines
//
//   table.option(&GaOptions::population, "population", "designs per generation").at_least(2);
//   table.option(&GaOptions::coding, "coding", kGaCodings, "code of a variable's grid index");
//
// each naming the field it fills, the option's name (in campaign files and `--set name=value`),
// its rule (a range for a number; for an enum the names of its EnumName table) and its meaning.
// The default is the field's initial value in the struct. A rule between fields ("elites below
// population") is a `check`. Everything else comes from the table:
// - read(): text to fields, refusing an unknown name (with the closest known names), text that is
//   not of the field's type and a value that breaks a rule;
// - validate(): the same rules for a struct filled in code;
// - to_map(): every field as text, which read() reads back to the same struct;
// - docs(): name, default, rule and meaning, what `gfobench list options SOLVER` prints.
// A refusal names the solver, the option, the value and the rule:
//   "solver 'ga': parameter 'population' is '1'; expected a whole number >= 2".
// Types: long long ("a whole number"), double (always finite), bool (true or false), enums.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <gfo/common/parameters.hpp>

namespace gfo {

// One entry of an enum's name table; each enum has one table, the only place its names live.
template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

// The name of `value` in `names`; empty for a value the table lacks.
template <typename E>
constexpr std::string_view name_of(std::span<const EnumName<E>> names,
                                   std::type_identity_t<E> value) {
  for (const auto& entry : names)
    if (entry.value == value) return entry.name;
  return {};
}

// The value named `name` in `names`, if any.
template <typename E>
constexpr std::optional<E> value_of(std::span<const EnumName<E>> names, std::string_view name) {
  for (const auto& entry : names)
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

struct OptionDoc {
  std::string name;
  std::string default_value;
  std::string rule;  // "a whole number >= 2", "gray or binary", ...
  std::string description;
};

// Throws std::invalid_argument("solver '<solver>': parameter '<name>' is '<value>'; expected
// <rule>"), the one message of a refused option.
[[noreturn]] void refuse_option(std::string_view solver, std::string_view name,
                                std::string_view value, std::string_view rule);

namespace detail {

// The text of a whole number or a finite number, entirely; nothing for anything else.
std::optional<long long> parse_integer(std::string_view text);
std::optional<double> parse_real(std::string_view text);
std::string format_integer(long long value);

// "a whole number in [0, 52]", "a number in (0, 1]", "a finite number >= 0", ...
std::string number_rule(bool integer, const std::optional<std::string>& min, bool min_open,
                        const std::optional<std::string>& max, bool max_open);
std::string choice_rule(const std::vector<std::string_view>& names);

// The refusal of an option nobody declared, with the closest declared names.
[[noreturn]] void refuse_unknown(std::string_view solver, std::string_view name,
                                 const std::vector<std::string>& known);

}  // namespace detail

template <typename Options>
class OptionTable {
  struct Entry;

 public:
  // A numeric option; its builder methods set the range, both ends optional.
  template <typename T>
  class Number;
  template <typename E>
  class Choice;
  class Flag;

  // `solver` names the owner in messages ("ga" gives "solver 'ga': ...").
  explicit OptionTable(std::string solver) : solver_(std::move(solver)) {}

  // A field may belong to a base of Options: option structs that share fields (a solver
  // family's) inherit them from one struct.
  template <typename T, typename Owner>
  requires(std::is_same_v<T, long long> || std::is_same_v<T, double>) &&
      std::is_base_of_v<Owner, Options> Number<T>& option(T Owner::*field, std::string name,
                                                          std::string description) {
    return add(std::make_unique<Number<T>>(field, std::move(name), std::move(description)));
  }
  template <typename Owner>
  requires std::is_base_of_v<Owner, Options> Flag& option(bool Owner::*field, std::string name,
                                                          std::string description) {
    return add(std::make_unique<Flag>(field, std::move(name), std::move(description)));
  }
  template <typename E, typename Owner, std::size_t N>
  requires std::is_enum_v<E> && std::is_base_of_v<Owner, Options> Choice<E>
  &option(E Owner::*field, std::string name, const EnumName<E> (&names)[N],
          std::string description) {
    return add(std::make_unique<Choice<E>>(field, std::move(name), std::span(names),
                                           std::move(description)));
  }

  // A rule between fields, held by option `name` (declared before): `holds` says whether it is
  // met, `rule` what it asks ("below population"), shown with the option's own rule.
  void check(std::string_view name, std::string rule, std::function<bool(const Options&)> holds) {
    Entry& entry = find_declared(name);
    entry.checks.push_back({std::move(rule), std::move(holds)});
  }
  // A rule on a field that is no option (it throws itself, with refuse_option).
  void check(std::function<void(const Options&)> validate) {
    free_checks_.push_back(std::move(validate));
  }

  const std::string& solver() const { return solver_; }

  // Sets the fields named in `given` from their text, then validates the whole struct.
  void read(const ParameterMap& given, Options& options) const {
    for (const auto& [name, text] : given) {
      const Entry* entry = find(name);
      if (entry == nullptr) detail::refuse_unknown(solver_, name, names());
      if (!entry->parse(text, options) || !entry->in_range(options))
        refuse_option(solver_, name, text, entry->rule_with_checks());
    }
    validate(options);
  }

  // Throws std::invalid_argument, naming option, value and rule, for the first field that
  // breaks its rule or a check.
  void validate(const Options& options) const {
    for (const auto& entry : entries_) {
      if (!entry->in_range(options))
        refuse_option(solver_, entry->name, entry->format(options), entry->rule());
      for (const auto& check : entry->checks)
        if (!check.holds(options))
          refuse_option(solver_, entry->name, entry->format(options), check.rule);
    }
    for (const auto& check : free_checks_)
      check(options);
  }

  // Every option's value as text: integers in decimal, numbers as the shortest text that reads
  // back as the same double, enums by name.
  ParameterMap to_map(const Options& options) const {
    ParameterMap map;
    for (const auto& entry : entries_)
      map.emplace(entry->name, entry->format(options));
    return map;
  }

  // The options in the order declared, `defaults` giving the default column.
  std::vector<OptionDoc> docs(const Options& defaults = Options{}) const {
    std::vector<OptionDoc> docs;
    for (const auto& entry : entries_)
      docs.push_back(
          {entry->name, entry->format(defaults), entry->rule_with_checks(), entry->description});
    return docs;
  }

 private:
  struct Check {
    std::string rule;
    std::function<bool(const Options&)> holds;
  };

  struct Entry {
    Entry(std::string name_, std::string description_)
        : name(std::move(name_)), description(std::move(description_)) {}
    virtual ~Entry() = default;
    // Sets the field from text of its type; false for text of another type.
    virtual bool parse(std::string_view text, Options& options) const = 0;
    virtual bool in_range(const Options& options) const = 0;
    virtual std::string format(const Options& options) const = 0;
    virtual std::string rule() const = 0;
    // "a whole number >= 0, below population": the rule and the rules between fields.
    std::string rule_with_checks() const {
      std::string text = rule();
      for (const auto& check : checks)
        text += ", " + check.rule;
      return text;
    }

    std::string name;
    std::string description;
    std::vector<Check> checks;
  };

  template <typename E>
  E& add(std::unique_ptr<E> entry) {
    if (find(entry->name) != nullptr) throw std::logic_error("option '" + entry->name + "' twice");
    E& added = *entry;
    entries_.push_back(std::move(entry));
    return added;
  }

  const Entry* find(std::string_view name) const {
    for (const auto& entry : entries_)
      if (entry->name == name) return entry.get();
    return nullptr;
  }
  Entry& find_declared(std::string_view name) {
    for (auto& entry : entries_)
      if (entry->name == name) return *entry;
    throw std::logic_error("check on undeclared option '" + std::string(name) + "'");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_)
      names.push_back(entry->name);
    return names;
  }

  std::string solver_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::vector<std::function<void(const Options&)>> free_checks_;
};

template <typename Options>
template <typename T>
class OptionTable<Options>::Number final : public OptionTable<Options>::Entry {
 public:
  Number(T Options::*field, std::string name, std::string description)
      : Entry(std::move(name), std::move(description)), field_(field) {}

  Number& at_least(T min) { return set_min(min, false); }
  Number& above(T min) { return set_min(min, true); }
  Number& at_most(T max) { return set_max(max, false); }
  Number& below(T max) { return set_max(max, true); }
  Number& range(T min, T max) { return at_least(min).at_most(max); }

  bool parse(std::string_view text, Options& options) const override {
    std::optional<T> value;
    if constexpr (kInteger) {
      value = detail::parse_integer(text);
    } else {
      value = detail::parse_real(text);
    }
    if (!value) return false;
    options.*field_ = *value;
    return true;
  }
  bool in_range(const Options& options) const override {
    const T value = options.*field_;
    if constexpr (!kInteger) {
      if (!std::isfinite(value)) return false;
    }
    if (min_ && (min_open_ ? !(value > *min_) : !(value >= *min_))) return false;
    if (max_ && (max_open_ ? !(value < *max_) : !(value <= *max_))) return false;
    return true;
  }
  std::string format(const Options& options) const override { return text(options.*field_); }
  std::string rule() const override {
    const auto bound = [](const std::optional<T>& b) {
      return b ? std::optional<std::string>(text(*b)) : std::nullopt;
    };
    return detail::number_rule(kInteger, bound(min_), min_open_, bound(max_), max_open_);
  }

 private:
  static constexpr bool kInteger = std::is_integral_v<T>;

  static std::string text(T value) {
    if constexpr (kInteger) {
      return detail::format_integer(value);
    } else {
      return format_real(value);
    }
  }
  Number& set_min(T min, bool open) {
    min_ = min;
    min_open_ = open;
    return *this;
  }
  Number& set_max(T max, bool open) {
    max_ = max;
    max_open_ = open;
    return *this;
  }

  T Options::*field_;
  std::optional<T> min_, max_;
  bool min_open_ = false, max_open_ = false;
};

template <typename Options>
template <typename E>
class OptionTable<Options>::Choice final : public OptionTable<Options>::Entry {
 public:
  Choice(E Options::*field, std::string name, std::span<const EnumName<E>> names,
         std::string description)
      : Entry(std::move(name), std::move(description)), field_(field), names_(names) {}

  bool parse(std::string_view text, Options& options) const override {
    const auto value = value_of<E>(names_, text);
    if (!value) return false;
    options.*field_ = *value;
    return true;
  }
  bool in_range(const Options& options) const override {
    return !name_of<E>(names_, options.*field_).empty();
  }
  std::string format(const Options& options) const override {
    const std::string_view name = name_of<E>(names_, options.*field_);
    if (!name.empty()) return std::string(name);
    return "enum value " + detail::format_integer(static_cast<long long>(options.*field_));
  }
  std::string rule() const override {
    std::vector<std::string_view> names;
    for (const auto& entry : names_)
      names.push_back(entry.name);
    return detail::choice_rule(names);
  }

 private:
  E Options::*field_;
  std::span<const EnumName<E>> names_;
};

template <typename Options>
class OptionTable<Options>::Flag final : public OptionTable<Options>::Entry {
 public:
  Flag(bool Options::*field, std::string name, std::string description)
      : Entry(std::move(name), std::move(description)), field_(field) {}

  bool parse(std::string_view text, Options& options) const override {
    if (text != "true" && text != "false") return false;
    options.*field_ = text == "true";
    return true;
  }
  bool in_range(const Options&) const override { return true; }
  std::string format(const Options& options) const override {
    return options.*field_ ? "true" : "false";
  }
  std::string rule() const override { return "true or false"; }

 private:
  bool Options::*field_;
};

// Every option of `options` as text, unchecked.
template <typename Options>
ParameterMap options_map(const Options& options) {
  return Options::table().to_map(options);
}

// Validates `options` by their table (throwing std::invalid_argument for a bad value) and
// returns them as text: what a solver's constructor hands to gfo::Solver.
template <typename Options>
ParameterMap checked_options_map(const Options& options) {
  Options::table().validate(options);
  return options_map(options);
}

// Options from text: the defaults of Options{}, the given values read over them.
template <typename Options>
Options read_options(const ParameterMap& given) {
  Options options;
  Options::table().read(given, options);
  return options;
}

}  // namespace gfo
