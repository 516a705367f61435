// The APR 20 balancing objective as a direct transcription of the paper's printed equations:
// for every grid point, (12)-(13) for the angles, (5a)-(6d) for the spring moments with their
// trigonometry, and (10)-(11) for the forces exactly as printed (dividing by cos(phi1) and
// cos(phi1 - phi2) and multiplying back). It is the baseline that
// problems/robot_apr20/robot_apr20.cpp is checked against and timed against; it is deliberately not
// optimised.
#pragma once

#include <span>

#include <gfo/problems/robot_apr20.hpp>

namespace gfo::reference {

// fav of (14) for `design` (10 values, or 5 when config.spring2 is false).
double robot_apr20_average_force(const RobotApr20Config& config, std::span<const double> design);

// Fx, Fy of (10), (11) at the position (x, y) of joint C.
GridForce robot_apr20_force(const RobotApr20Config& config, std::span<const double> design,
                            double x_m, double y_m);

}  // namespace gfo::reference
