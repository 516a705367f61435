#include "solvers/registry.hpp"

#include <stdexcept>

#include "problems/suggest.hpp"
#include "solvers/ga.hpp"
#include "solvers/mc.hpp"
#include "solvers/mc_reduce.hpp"
#include "solvers/nlopt_solver.hpp"

namespace gfo {

namespace {

// Reads S::Options (defaults for what is absent) and builds S, which validates them.
template <typename S>
std::unique_ptr<Solver> make(ParameterReader& reader) {
  typename S::Options options;
  options.read(reader);
  return std::make_unique<S>(options);
}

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

}  // namespace

const std::vector<SolverInfo>& solver_infos() {
  static const std::vector<SolverInfo> infos = {
      {"mc", "monte-carlo", "pure Monte Carlo: uniform samples in the box", make<MonteCarlo>},
      {"mc-reduce", "monte-carlo", "GOOD's Monte Carlo with interval reduction around the best",
       make<McReduce>},
      {"ga", "genetic", "GOOD's binary-coded genetic algorithm with restarts in shrunk intervals",
       make<GeneticAlgorithm>},
      {"nlopt-crs2", "nlopt", "GN_CRS2_LM: controlled random search", make<NloptCrs2>},
      {"nlopt-isres", "nlopt", "GN_ISRES: ranking ES, constrained", make<NloptIsres>},
      {"nlopt-direct", "nlopt", "GN_DIRECT: dividing rectangles", make<NloptDirect>},
      {"nlopt-direct-l", "nlopt", "GN_DIRECT_L: locally biased DIRECT", make<NloptDirectL>},
      {"nlopt-esch", "nlopt", "GN_ESCH: evolution strategy", make<NloptEsch>},
  };
  return infos;
}

std::unique_ptr<Solver> make_solver(std::string_view id, const ParameterMap& options) {
  const SolverInfo& info = find(id);
  ParameterReader reader(options, "solver '" + info.id + "'");
  std::unique_ptr<Solver> solver = info.make(reader);
  reader.finish();
  return solver;
}

std::vector<ParameterDoc> solver_option_docs(std::string_view id) {
  const SolverInfo& info = find(id);
  ParameterReader reader({}, "solver '" + info.id + "'");
  info.make(reader);
  return reader.docs();
}

}  // namespace gfo
