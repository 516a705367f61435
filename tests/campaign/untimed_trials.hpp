// Trials compared without the fields that measure time: what must be the same, bit for bit,
// between two runs of one campaign (serial and parallel, interrupted and resumed).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/campaign/results.hpp>

namespace gfo::campaign::testing {

inline nlohmann::json untimed(const std::vector<Trial>& trials) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& trial : trials) {
    nlohmann::json json = to_json(trial);
    for (const char* field :
         {"wall_seconds", "cpu_seconds", "objective_seconds", "host", "rank", "block"})
      json.erase(field);
    list.push_back(json);
  }
  return list;
}

}  // namespace gfo::campaign::testing
