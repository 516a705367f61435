# Campaigns: campaign files, running trials in parallel with a journal, result sets, statistics.
add_library(gfo_campaign
  campaign_spec.cpp
  campaign_file.cpp
  machine.cpp
  results.cpp
  runner.cpp
  statistics.cpp
  summary.cpp
)
add_library(gfo::campaign ALIAS gfo_campaign)
target_link_libraries(gfo_campaign PUBLIC gfo::problems gfo::solvers nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus Threads::Threads)

# The flags results.json records: CMake's for this build type plus those every gfobench target
# gets from gfo_flags (-march=native among them).
string(TOUPPER "${CMAKE_BUILD_TYPE}" GFO_BUILD_TYPE_UPPER)
get_target_property(GFO_COMMON_OPTIONS gfo_flags INTERFACE_COMPILE_OPTIONS)
list(JOIN GFO_COMMON_OPTIONS " " GFO_COMMON_OPTIONS)
set(GFO_EFFECTIVE_CXX_FLAGS
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GFO_BUILD_TYPE_UPPER}} ${GFO_COMMON_OPTIONS}")
configure_file(build_info.hpp.in ${PROJECT_BINARY_DIR}/generated/bench/campaign/build_info.hpp @ONLY)
target_include_directories(gfo_campaign PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(gfo_campaign PRIVATE Eigen3::Eigen CLI11::CLI11)
