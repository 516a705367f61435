#include <gfo/solvers/registry.hpp>

#include <stdexcept>

#include <gfo/common/suggest.hpp>
#include <gfo/solvers/cmaes.hpp>
#include <gfo/solvers/ga.hpp>
#include <gfo/solvers/mc.hpp>
#include <gfo/solvers/mc_reduce.hpp>
#include <gfo/solvers/nlopt_solver.hpp>
#include <gfo/solvers/pagmo_solver.hpp>

namespace gfo {

namespace {

const SolverInfo& find(std::string_view id) {
  std::vector<std::string> ids;
  for (const auto& info : solver_infos()) {
    if (info.id == id) return info;
    ids.push_back(info.id);
  }
  throw std::invalid_argument("unknown solver '" + std::string(id) +
                              "'; closest ids: " + join_alternatives(closest_matches(id, ids)) +
                              " (see 'gfobench list solvers')");
}

std::vector<SolverInfo>& registered_solvers() {
  static std::vector<SolverInfo> infos = [] {
    std::vector<SolverInfo> made = {registered<MonteCarlo>(), registered<McReduce>(),
                                    registered<GeneticAlgorithm>(), registered<Cmaes>()};
    // NLopt's and pagmo2's methods, each family's in the order of its table
    // (nlopt_methods.hpp, pagmo_methods.hpp). campaigns/default.toml lists which solvers the
    // default campaign runs.
    for (const auto& family : {family_entries<NloptFamily>(), family_entries<PagmoFamily>()})
      made.insert(made.end(), family.begin(), family.end());
    return made;
  }();
  return infos;
}

}  // namespace

const std::vector<SolverInfo>& solver_infos() {
  return registered_solvers();
}

void register_solver(SolverInfo info) {
  if (info.id.empty() || info.id.find_first_of(": ,=\n\t\"") != std::string::npos)
    throw std::invalid_argument("register_solver: id '" + info.id +
                                "' is not valid; expected a non-empty id without ':', ',', "
                                "'=', quotes or white space");
  if (!info.make || !info.options)
    throw std::invalid_argument("register_solver: '" + info.id +
                                "' lacks its factory or its option list");
  for (const auto& known : registered_solvers())
    if (known.id == info.id)
      throw std::invalid_argument("register_solver: a solver '" + info.id +
                                  "' is already registered");
  registered_solvers().push_back(std::move(info));
}

std::unique_ptr<Solver> make_solver(std::string_view id, const ParameterMap& options) {
  return find(id).make(options);
}

std::vector<OptionDoc> solver_option_docs(std::string_view id) {
  return find(id).options();
}

}  // namespace gfo
