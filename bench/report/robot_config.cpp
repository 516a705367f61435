#include "bench/report/robot_config.hpp"

#include <stdexcept>
#include <string>

#include "problems/parameters.hpp"

namespace gfo::report {

std::optional<int> robot_apr20_case_of(std::string_view problem_id) {
  const std::string_view base = problem_id.substr(0, problem_id.find(':'));
  constexpr std::string_view prefix = "robot-apr20-case";
  if (base.size() != prefix.size() + 1 || base.substr(0, prefix.size()) != prefix)
    return std::nullopt;
  const char digit = base.back();
  if (digit < '1' || digit > '4') return std::nullopt;
  return digit - '0';
}

RobotApr20Config robot_apr20_config_of(std::string_view problem_id) {
  const auto case_number = robot_apr20_case_of(problem_id);
  if (!case_number)
    throw std::invalid_argument("'" + std::string(problem_id) +
                                "' is not a robot problem; expected robot-apr20-case1..4");
  RobotApr20Config c = robot_apr20_case_config(*case_number);
  const auto colon = problem_id.find(':');
  ParameterMap given;
  if (colon != std::string_view::npos) given = parse_parameter_list(problem_id.substr(colon + 1));
  ParameterReader p(given, "problem '" + std::string(problem_id.substr(0, colon)) + "'");
  // The names, defaults and order of make_robot_apr20; the ranges are checked there.
  const int grid = static_cast<int>(p.integer("grid", 19, "grid points per side"));
  c.grid_x = static_cast<int>(p.integer("grid_x", grid, "grid points along x"));
  c.grid_y = static_cast<int>(p.integer("grid_y", grid, "grid points along y"));
  c.arctan = p.choice("arctan", "printed", {"printed", "geometric"}, "reading of beta1, beta2") ==
                     "printed"
                 ? ArctanReading::printed
                 : ArctanReading::geometric;
  const std::pair<const char*, double RobotApr20Config::*> reals[] = {
      {"m5", &RobotApr20Config::m5_kg},      {"m6", &RobotApr20Config::m6_kg},
      {"m7", &RobotApr20Config::m7_kg},      {"m8", &RobotApr20Config::m8_kg},
      {"l5", &RobotApr20Config::l5_m},       {"l6", &RobotApr20Config::l6_m},
      {"l8", &RobotApr20Config::l8_m},       {"a", &RobotApr20Config::a_m},
      {"b", &RobotApr20Config::b_m},         {"c", &RobotApr20Config::c_m},
      {"d", &RobotApr20Config::d_m},         {"p", &RobotApr20Config::p_m},
      {"q", &RobotApr20Config::q_m},         {"tm1", &RobotApr20Config::tm1_m},
      {"tm2", &RobotApr20Config::tm2_m},     {"e1", &RobotApr20Config::e1_m},
      {"e2", &RobotApr20Config::e2_m},       {"g", &RobotApr20Config::gravity_m_per_s2},
      {"x_min", &RobotApr20Config::x_min_m}, {"x_max", &RobotApr20Config::x_max_m},
      {"y_min", &RobotApr20Config::y_min_m}, {"y_max", &RobotApr20Config::y_max_m},
  };
  for (const auto& [name, field] : reals)
    c.*field = p.real(name, c.*field, name);
  p.finish();
  return c;
}

}  // namespace gfo::report
