add_library(gfo_problems
  parameters.cpp
  problem.cpp
  registry.cpp
  robot_apr20.cpp
  suggest.cpp
)
add_library(gfo::problems ALIAS gfo_problems)
target_link_libraries(gfo_problems PUBLIC gfo_flags)
