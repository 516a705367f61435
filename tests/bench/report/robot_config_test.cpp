// The robot configuration recovered from a problem id gives the same objective as the registry's
// problem: two independent routes from the id to fav of equation (14).
#include "bench/report/robot_config.hpp"

#include <gtest/gtest.h>

#include "problems/registry.hpp"

namespace gfo::report {
namespace {

TEST(RobotConfig, CaseNumbers) {
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case1"), 1);
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case4:grid=7"), 4);
  EXPECT_EQ(robot_apr20_case_of("robot-apr20-case5"), std::nullopt);
  EXPECT_EQ(robot_apr20_case_of("branin"), std::nullopt);
  EXPECT_THROW(robot_apr20_config_of("branin"), std::invalid_argument);
  EXPECT_THROW(robot_apr20_config_of("robot-apr20-case1:colour=red"), std::invalid_argument);
}

TEST(RobotConfig, SameObjectiveAsTheRegistry) {
  for (const std::string id :
       {"robot-apr20-case1", "robot-apr20-case2:grid=7,arctan=geometric",
        "robot-apr20-case3:grid_x=5,grid_y=9,m7=90,x_max=0.3", "robot-apr20-case4:grid=11"}) {
    const Problem problem = make_problem(id);
    const RobotApr20Model model(robot_apr20_config_of(id));
    const int case_number = *robot_apr20_case_of(id);
    const std::vector<double> design = robot_apr20_table2_design(case_number);
    EXPECT_EQ(model.dimension(), problem.dimension()) << id;
    EXPECT_DOUBLE_EQ(model.average_force(design), problem.objective(design)) << id;
    EXPECT_EQ(model.force_field(design).size(), model.grid_points());
  }
}

}  // namespace
}  // namespace gfo::report
