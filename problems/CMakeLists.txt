add_library(gfo_problems
  classic/ackley.cpp
  classic/branin.cpp
  classic/goldstein_price.cpp
  classic/griewank.cpp
  classic/hartmann.cpp
  classic/levy.cpp
  classic/michalewicz.cpp
  classic/rastrigin.cpp
  classic/rosenbrock.cpp
  classic/schwefel.cpp
  classic/shekel.cpp
  classic/six_hump_camel.cpp
  classic/sphere.cpp
  classic/styblinski_tang.cpp
  classic/tension_compression_spring.cpp
  parameters.cpp
  problem.cpp
  registry.cpp
  robot_apr20.cpp
  suggest.cpp
)
add_library(gfo::problems ALIAS gfo_problems)
target_link_libraries(gfo_problems PUBLIC gfo_flags)
