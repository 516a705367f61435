# Google Benchmark programs: cost of problem evaluations, solver overhead per evaluation, and a
# small campaign on 1 and 2 threads. Their smoke runs are in tests/CMakeLists.txt.
find_package(benchmark REQUIRED)

foreach(name problem_benchmark solver_benchmark campaign_benchmark)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gfobench::gfobench benchmark::benchmark)
  gfo_compile_options(${name})
endforeach()

# Instructions executed per evaluation, counted by valgrind's callgrind (a cost that does not
# vary with the machine's load; scripts/instruction-count.sh, docs/instruction-counts.md). It
# needs only valgrind's header of client requests, which are no-ops outside valgrind.
find_path(GFO_VALGRIND_INCLUDE_DIR valgrind/callgrind.h)
if(GFO_VALGRIND_INCLUDE_DIR)
  add_executable(instruction_count instruction_count.cpp)
  target_include_directories(instruction_count SYSTEM PRIVATE ${GFO_VALGRIND_INCLUDE_DIR})
  target_link_libraries(instruction_count PRIVATE gfobench::problems gfobench::solvers)
  gfo_compile_options(instruction_count)
else()
  message(STATUS "gfobench: valgrind/callgrind.h not found; no instruction_count program")
endif()
