// The one place where solvers are found by id.
//
// Adding a solver (docs/extending.md): a class S deriving from gfo::Solver, with its
// `static constexpr SolverLabel kLabel` (solver.hpp) and a struct S::Options whose static table()
// describes its options (options.hpp), in its own header and source, listed in
// solvers/CMakeLists.txt, and `registered<S>()` in the table in registry.cpp; a method of the
// NLopt or pagmo family is a line of its family's table instead (method_family.hpp). A program
// of its own calls register_solver.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gfo/common/parameters.hpp>
#include <gfo/solvers/solver.hpp>

namespace gfo {

struct SolverInfo {
  std::string id;
  std::string family;   // "genetic", "monte-carlo", "nlopt", ...
  std::string summary;  // one line
  // Builds the solver from option values as text (absent options take their defaults); throws
  // std::invalid_argument for an unknown option or a bad value.
  std::function<std::unique_ptr<Solver>(const ParameterMap& options)> make;
  // The options it takes: name, default, rule, meaning.
  std::function<std::vector<OptionDoc>()> options;
};

// The entry of a solver S whose options are described by S::Options::table() (options.hpp):
// make reads them with that table and builds S, options lists the table.
template <typename S>
SolverInfo registered(std::string id, std::string family, std::string summary) {
  return {std::move(id), std::move(family), std::move(summary),
          [](const ParameterMap& options) -> std::unique_ptr<Solver> {
            return std::make_unique<S>(read_options<typename S::Options>(options));
          },
          [] { return S::Options::table().docs(typename S::Options{}); }};
}

// The entry of one of gfobench's solvers, named by its S::kLabel.
template <typename S>
SolverInfo registered() {
  return registered<S>(std::string(S::kLabel.id), std::string(S::kLabel.family),
                       std::string(S::kLabel.summary));
}

const std::vector<SolverInfo>& solver_infos();

// Adds a solver to the registry, for programs that bring their own: every command (list,
// solve, run...) then knows it. Call it before any lookup, from one thread (at the start of
// main). Throws std::invalid_argument for an id already registered or not a valid id.
void register_solver(SolverInfo info);

// Builds solver `id` with `options` (name -> value as text); absent options take their
// defaults. Throws std::invalid_argument for an unknown id (naming the closest ids), an
// unknown option (naming the closest option names) or a bad value.
std::unique_ptr<Solver> make_solver(std::string_view id, const ParameterMap& options = {});

// The options a solver takes, with defaults, rules and descriptions.
std::vector<OptionDoc> solver_option_docs(std::string_view id);

}  // namespace gfo
