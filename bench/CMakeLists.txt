# The direct transcription of the robot model: baseline for benchmarks and tests.
add_library(gfo_reference robot_apr20_reference.cpp)
add_library(gfo::reference ALIAS gfo_reference)
target_link_libraries(gfo_reference PUBLIC gfo::problems)

# Aligned text tables for the terminal, shared by the commands and the report library.
add_library(gfo_text_table text_table.cpp)
add_library(gfo::text_table ALIAS gfo_text_table)
target_link_libraries(gfo_text_table PUBLIC gfo_flags)

add_subdirectory(campaign)
add_subdirectory(cli)
add_subdirectory(report)
if(GFO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
