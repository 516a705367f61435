#include "problems/registry.hpp"

#include <gtest/gtest.h>

namespace gfo {
namespace {

std::string error_of(const std::string& id) {
  try {
    make_problem(id);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ProblemRegistry, EveryListedProblemIsValidAndKeepsItsId) {
  for (const auto& id : listed_problem_ids()) {
    const Problem problem = make_problem(id);
    EXPECT_EQ(problem.id, id);
    EXPECT_NO_THROW(validate(problem)) << id;
    EXPECT_FALSE(problem.description.empty()) << id;
    EXPECT_FALSE(problem.source.empty()) << id;
  }
}

TEST(ProblemRegistry, UnknownIdsNameTheClosestKnownIds) {
  const std::string message = error_of("robot-apr20-case5");
  EXPECT_NE(message.find("unknown problem 'robot-apr20-case5'"), std::string::npos) << message;
  EXPECT_NE(message.find("robot-apr20-case1"), std::string::npos) << message;
  EXPECT_NE(error_of("robot-apr20-case1:grid").find("name=value"), std::string::npos);
}

TEST(ProblemRegistry, ParametersBecomePartOfTheId) {
  EXPECT_EQ(make_problem("robot-apr20-case2:grid=5,arctan=geometric").id,
            "robot-apr20-case2:arctan=geometric,grid=5");
}

}  // namespace
}  // namespace gfo
