# Google Benchmark programs: cost of problem evaluations and solver overhead per evaluation.
find_package(benchmark REQUIRED)

add_executable(problem_benchmark problem_benchmark.cpp)
target_link_libraries(problem_benchmark PRIVATE gfo::problems gfo::reference benchmark::benchmark)

add_executable(solver_benchmark solver_benchmark.cpp)
target_link_libraries(solver_benchmark PRIVATE gfo::problems gfo::solvers benchmark::benchmark)

# The smoke runs of both programs are in tests/CMakeLists.txt: ctest only sees tests added after
# the top level's enable_testing(), which comes after add_subdirectory(bench).

add_executable(campaign_benchmark campaign_benchmark.cpp)
target_link_libraries(campaign_benchmark PRIVATE gfo::campaign benchmark::benchmark)
