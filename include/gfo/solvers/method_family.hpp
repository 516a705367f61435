// A family of solvers: the methods of one library, run by one engine, each method a solver of its
// own id with options of its own. NLopt's (nlopt_solver.hpp) and pagmo2's (pagmo_solver.hpp) are
// such families. What every family does alike is written here once: a method's option table,
// checking its options, building its solver, and its entries in the registry.
//
// A method is a struct M:
//   static constexpr std::string_view id = "nlopt-crs2";  // its solver id, written nowhere else
//   static constexpr std::string_view summary = "...";    // its line in `gfobench list solvers`
//   using Options = ...;                                   // its options: fields and defaults
//   static void declare(OptionTable<Options>& table);     // its options, in the order listed
// with whatever the family's engine asks of it besides (NLopt's algorithm, for one).
//
// A family is a struct F:
//   static constexpr std::string_view name = "nlopt";     // the family column of the list
//   using Engine = ...;  // the gfo::Solver running every method, built from the method's id,
//                        // its options as text and the engine's own Engine::Plan
//   template <typename M> static Engine::Plan plan(const typename M::Options&);
//   using Methods = MethodList<M1, M2, ...>;              // in the order of the list
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gfo/solvers/options.hpp>
#include <gfo/solvers/registry.hpp>

namespace gfo {

template <typename... Methods>
struct MethodList {};

// The option table of method M; its refusals name M's id.
template <typename Method>
const OptionTable<typename Method::Options>& method_options() {
  static const OptionTable<typename Method::Options> table = [] {
    OptionTable<typename Method::Options> made{std::string(Method::id)};
    Method::declare(made);
    return made;
  }();
  return table;
}

// The solver of method M of family F, built from M's options (checked by M's table: a refusal
// names M's id, the option, the value and the rule).
template <typename Family, typename Method>
class FamilySolver final : public Family::Engine {
 public:
  using Options = typename Method::Options;

  explicit FamilySolver(const Options& options = {})
      : Family::Engine(std::string(Method::id), checked(options),
                       Family::template plan<Method>(options)) {}

 private:
  static ParameterMap checked(const Options& options) {
    method_options<Method>().validate(options);
    return method_options<Method>().to_map(options);
  }
};

// The registry's entry of method M of family F: read its options from text over M's defaults,
// build its solver; list M's options.
template <typename Family, typename Method>
SolverInfo family_entry() {
  using Options = typename Method::Options;
  return {std::string(Method::id), std::string(Family::name), std::string(Method::summary),
          [](const ParameterMap& given) -> std::unique_ptr<Solver> {
            Options options{};
            method_options<Method>().read(given, options);
            return std::make_unique<FamilySolver<Family, Method>>(options);
          },
          [] { return method_options<Method>().docs(Options{}); }};
}

// The entries of every method of F, in the order of F::Methods.
template <typename Family>
std::vector<SolverInfo> family_entries() {
  return []<typename... Methods>(MethodList<Methods...>) {
    return std::vector<SolverInfo>{family_entry<Family, Methods>()...};
  }(typename Family::Methods{});
}

}  // namespace gfo
