// The APR 20 robot model behind a robot problem id, for the report's force-field plots (the
// paper's Figures 8 and 9).
//
// Contract: robot_apr20_case_of gives 1..4 for ids robot-apr20-case1..4 (with or without
// parameters after ':'), nullopt otherwise. robot_apr20_config_of applies the id's parameters
// to the case's configuration exactly as the problem's factory does (problems/robot_apr20.cpp:
// grid, grid_x, grid_y, arctan and every specified value), so that RobotApr20Model(config)
// evaluates the same objective as make_problem(id); it throws std::invalid_argument for a
// non-robot id or a parameter the factory does not know.
#pragma once

#include <optional>
#include <string_view>

#include "problems/robot_apr20.hpp"

namespace gfo::report {

std::optional<int> robot_apr20_case_of(std::string_view problem_id);
RobotApr20Config robot_apr20_config_of(std::string_view problem_id);

}  // namespace gfo::report
