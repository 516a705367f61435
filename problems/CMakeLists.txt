# The problem interface, the registry and the classic test functions. The families that bring
# more than their problems, COCO's BBOB suite (bbob/) and the APR 20 robot (robot_apr20/), add
# their files to this target from their own folders (see their CMakeLists.txt).
gfo_library(problems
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
  problem.cpp
  registry.cpp
)
target_link_libraries(gfo_problems PUBLIC gfo_common)
target_include_directories(gfo_problems PRIVATE ${PROJECT_SOURCE_DIR})
