# The direct transcription of the robot model: baseline for benchmarks and tests.
add_library(gfo_reference robot_apr20_reference.cpp)
add_library(gfo::reference ALIAS gfo_reference)
target_link_libraries(gfo_reference PUBLIC gfo::problems)

add_subdirectory(campaign)
add_subdirectory(cli)
add_subdirectory(report)
if(GFO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
